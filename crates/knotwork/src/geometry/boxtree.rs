//! A bounding-box tree over a curve's pieces, so that queries touching few pieces of a
//! long curve cost `O(log n)` each instead of a scan of all `n` pieces.
//!
//! The tree is a bounding volume hierarchy over consecutive runs of pieces (Ericson,
//! *Real-Time Collision Detection*, 6.1-6.2, top-down on the parameter order, which for
//! a curve keeps the boxes tight): each node holds the union of its children's boxes,
//! a leaf one piece's control-point box (which holds the piece, by the convex hull
//! property). Two queries use it:
//!
//! - [`BoxTree::overlapping`]: the pieces whose boxes, grown by `tol`, meet a given box,
//!   in increasing index order (so that callers keep the order of a full scan);
//! - [`BoxTree::nearest_first`]: the pieces in increasing order of the lower bound
//!   "squared distance from a point to the box", best first through a binary heap
//!   (the node's bound is at most its children's, so the order is exact), for as long
//!   as the caller asks.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::piece::Piece;

/// The box tree: node `k` covers pieces `start[k] .. end[k]`, its box is
/// `boxes[2 d k .. 2 d k + d]` (low corner) and the next `d` values (high corner).
pub(crate) struct BoxTree {
    d: usize,
    start: Vec<usize>,
    end: Vec<usize>,
    children: Vec<(usize, usize)>,
    boxes: Vec<f64>,
}

const NONE: usize = usize::MAX;

impl BoxTree {
    /// The tree over `pieces` (at least one).
    pub(crate) fn new(pieces: &[Piece], d: usize) -> BoxTree {
        let mut leaf = vec![0.0; 2 * d * pieces.len()];
        for (p, b) in pieces.iter().zip(leaf.chunks_exact_mut(2 * d)) {
            let (lo, hi) = b.split_at_mut(d);
            p.ctrl_box(lo, hi);
        }
        let cap = 2 * pieces.len();
        let mut tree = BoxTree {
            d,
            start: Vec::with_capacity(cap),
            end: Vec::with_capacity(cap),
            children: Vec::with_capacity(cap),
            boxes: Vec::with_capacity(cap * 2 * d),
        };
        tree.build(&leaf, 0, pieces.len());
        tree
    }

    /// Builds the node over pieces `a .. b` (children first, so recursion depth is
    /// `log2 n`); returns its index.
    fn build(&mut self, leaf: &[f64], a: usize, b: usize) -> usize {
        let d = self.d;
        let (children, bx) = if b - a == 1 {
            ((NONE, NONE), leaf[2 * d * a..2 * d * (a + 1)].to_vec())
        } else {
            let m = a + (b - a) / 2;
            let l = self.build(leaf, a, m);
            let r = self.build(leaf, m, b);
            let mut bx = self.boxes[2 * d * l..2 * d * (l + 1)].to_vec();
            for c in 0..d {
                bx[c] = bx[c].min(self.boxes[2 * d * r + c]);
                bx[d + c] = bx[d + c].max(self.boxes[2 * d * r + d + c]);
            }
            ((l, r), bx)
        };
        self.start.push(a);
        self.end.push(b);
        self.children.push(children);
        self.boxes.extend_from_slice(&bx);
        self.start.len() - 1
    }

    fn root(&self) -> usize {
        self.start.len() - 1
    }

    fn lo(&self, k: usize) -> &[f64] {
        &self.boxes[2 * self.d * k..2 * self.d * k + self.d]
    }

    fn hi(&self, k: usize) -> &[f64] {
        &self.boxes[2 * self.d * k + self.d..2 * self.d * (k + 1)]
    }

    /// Appends to `out`, in increasing order, every piece whose box comes within `tol`
    /// of the box `[lo, hi]` in every coordinate (the test a full scan makes first).
    pub(crate) fn overlapping(&self, lo: &[f64], hi: &[f64], tol: f64, out: &mut Vec<usize>) {
        let mut stack = vec![self.root()];
        while let Some(k) = stack.pop() {
            let (nlo, nhi) = (self.lo(k), self.hi(k));
            if (0..self.d).any(|c| nlo[c] > hi[c] + tol || lo[c] > nhi[c] + tol) {
                continue;
            }
            match self.children[k] {
                (NONE, _) => out.push(self.start[k]),
                // Right pushed first: the left subtree (lower indices) comes out first.
                (l, r) => {
                    stack.push(r);
                    stack.push(l);
                }
            }
        }
    }

    /// The squared distance from `q` to the box of node `k`: a lower bound of the
    /// squared distance to every piece below it.
    fn lower_bound(&self, k: usize, q: &[f64]) -> f64 {
        let mut lb = 0.0;
        for ((&x, &lo), &hi) in q.iter().zip(self.lo(k)).zip(self.hi(k)) {
            let e = (lo - x).max(x - hi).max(0.0);
            lb += e * e;
        }
        lb
    }

    /// The pieces in increasing order of the squared distance from `q` to their boxes
    /// (ties by index), lazily.
    pub(crate) fn nearest_first<'a>(&'a self, q: &'a [f64]) -> Nearest<'a> {
        let root = self.root();
        let mut heap = BinaryHeap::new();
        heap.push(Entry {
            bound: self.lower_bound(root, q),
            start: self.start[root],
            node: root,
        });
        Nearest {
            tree: self,
            q,
            heap,
        }
    }
}

/// A heap entry: smallest bound first, then smallest piece index.
struct Entry {
    bound: f64,
    start: usize,
    node: usize,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        // Reversed: BinaryHeap pops its largest.
        other
            .bound
            .total_cmp(&self.bound)
            .then(other.start.cmp(&self.start))
            .then(other.node.cmp(&self.node))
    }
}

/// The iterator of [`BoxTree::nearest_first`]: `(squared distance bound, piece)`.
pub(crate) struct Nearest<'a> {
    tree: &'a BoxTree,
    q: &'a [f64],
    heap: BinaryHeap<Entry>,
}

impl Iterator for Nearest<'_> {
    type Item = (f64, usize);

    fn next(&mut self) -> Option<(f64, usize)> {
        while let Some(e) = self.heap.pop() {
            match self.tree.children[e.node] {
                (NONE, _) => return Some((e.bound, e.start)),
                (l, r) => {
                    for c in [l, r] {
                        self.heap.push(Entry {
                            bound: self.tree.lower_bound(c, self.q),
                            start: self.tree.start[c],
                            node: c,
                        });
                    }
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pieces() -> Vec<Piece> {
        // A zig-zag of 37 quadratic pieces along x.
        (0..37)
            .map(|i| {
                let x = i as f64;
                let y = if i % 2 == 0 { 1.0 } else { -1.0 };
                Piece::polynomial(x, x + 1.0, &[x, 0.0, x + 0.5, y, x + 1.0, 0.0], 2)
            })
            .collect()
    }

    #[test]
    fn overlapping_matches_a_scan_in_order() {
        let ps = pieces();
        let tree = BoxTree::new(&ps, 2);
        for (lo, hi, tol) in [
            ([3.2, -0.1], [7.9, 0.1], 0.0),
            ([-5.0, 0.5], [0.1, 0.6], 0.2),
            ([36.5, -3.0], [40.0, -1.5], 0.6),
            ([10.0, 5.0], [11.0, 6.0], 0.0),
        ] {
            let mut got = Vec::new();
            tree.overlapping(&lo, &hi, tol, &mut got);
            let want: Vec<usize> = (0..ps.len())
                .filter(|&i| {
                    let (mut plo, mut phi) = ([0.0; 2], [0.0; 2]);
                    ps[i].ctrl_box(&mut plo, &mut phi);
                    !(0..2).any(|c| plo[c] > hi[c] + tol || lo[c] > phi[c] + tol)
                })
                .collect();
            assert_eq!(got, want);
        }
    }

    #[test]
    fn nearest_first_is_sorted_by_bound_then_index() {
        let ps = pieces();
        let tree = BoxTree::new(&ps, 2);
        let q = [12.3, 2.5];
        let got: Vec<(f64, usize)> = tree.nearest_first(&q).collect();
        let mut want: Vec<(f64, usize)> = (0..ps.len())
            .map(|i| {
                let (mut lo, mut hi) = ([0.0; 2], [0.0; 2]);
                ps[i].ctrl_box(&mut lo, &mut hi);
                let lb: f64 = (0..2)
                    .map(|c| {
                        let e = (lo[c] - q[c]).max(q[c] - hi[c]).max(0.0);
                        e * e
                    })
                    .sum();
                (lb, i)
            })
            .collect();
        want.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        assert_eq!(got, want);
    }
}
