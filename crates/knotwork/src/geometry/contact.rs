//! The merging of refined intersection points into contacts, in time near-linear in
//! their number.
//!
//! Two refined points `(s0, t0)` and `(s, t)` are one contact when the curves stay
//! within `tol` of each other along the straight path between them in parameter
//! space (checked at three points, see `intersect`). The points are taken in order;
//! each is compared with the contacts kept so far, in the order they were kept, and
//! joins the first one that passes (keeping the smaller gap), else starts a contact.
//! Compared with every contact kept, that is `O(m^2)` tests for `m` points (the
//! intersections of two long curves number in the thousands).
//!
//! Every parameter pair where the curves are within `tol` lies in a leaf cell of the
//! subdivision search: its boxes overlap at every level, so the search reaches a
//! terminal pair holding it, and there the chords are within `tol` plus the two
//! flatness bounds (each piece lies within its flatness of its chord), which is the
//! leaf test. A path along which the curves stay within `tol` therefore runs inside
//! one connected region of the union of the leaf cells (closed rectangles; a union-find
//! over the cells that meet, found by a sweep in `s`, as in Preparata & Shamos,
//! *Computational Geometry*, 8.8). So each point is compared only with the contacts
//! whose current point lies in its own region, in the same order: the first contact
//! that passes in the full scan is the first in its region, unless the three-point
//! check passed across a gap between regions, where the curves separate. A point in
//! no cell (for self-intersections, two points of one monotone piece; rounding at a
//! cell's edge) is compared with every contact, and every point with the contacts in
//! no cell, as in the full scan.

/// A leaf cell of the search: the parameter rectangle `[s0, s1] x [t0, t1]`.
pub(super) type Cell = [f64; 4];

/// A refined point: `(s, t, gap)`.
pub(super) type Point = (f64, f64, f64);

/// The count of tests made by [`merge`], for the tests of its growth.
#[derive(Debug, Default, Clone, Copy)]
pub(super) struct Tally {
    pub(super) tests: usize,
}

/// The region (a representative cell) of each point `(s, t)`: the connected component
/// of the union of `cells` that holds it, or `None` if no cell does.
pub(super) fn regions(cells: &[Cell], points: &[Point]) -> Vec<Option<usize>> {
    let mut sets = UnionFind::new(cells.len());
    let mut by_start: Vec<usize> = (0..cells.len()).collect();
    by_start.sort_by(|&a, &b| cells[a][0].total_cmp(&cells[b][0]));
    let mut by_s: Vec<usize> = (0..points.len()).collect();
    by_s.sort_by(|&a, &b| points[a].0.total_cmp(&points[b].0));
    // The cells whose s-range reaches the sweep line.
    let mut active: Vec<usize> = Vec::new();
    let mut holder = vec![None; points.len()];
    let (mut i, mut j) = (0, 0);
    while i < by_start.len() || j < by_s.len() {
        // A cell starting at a point's s is swept first, so that it can hold it.
        let cell_next =
            i < by_start.len() && (j == by_s.len() || cells[by_start[i]][0] <= points[by_s[j]].0);
        if cell_next {
            let c = by_start[i];
            i += 1;
            let [s0, _, t0, t1] = cells[c];
            active.retain(|&a| cells[a][1] >= s0);
            for &a in &active {
                if cells[a][2] <= t1 && t0 <= cells[a][3] {
                    sets.union(a, c);
                }
            }
            active.push(c);
        } else {
            let p = by_s[j];
            j += 1;
            let (s, t, _) = points[p];
            active.retain(|&a| cells[a][1] >= s);
            holder[p] = active
                .iter()
                .copied()
                .find(|&a| cells[a][2] <= t && t <= cells[a][3]);
        }
    }
    holder
        .into_iter()
        .map(|c| c.map(|c| sets.find(c)))
        .collect()
}

/// Merges `points` (in order) into contacts: each joins the first contact kept for
/// which `same(contact, point)` holds among those of its region and those in no
/// region (all of them if it is in none), replacing the contact's point when its gap
/// is smaller; else it starts a contact. `region` is [`regions`]' answer, `n_regions`
/// bounds its values.
pub(super) fn merge(
    points: &[Point],
    region: &[Option<usize>],
    n_regions: usize,
    tally: &mut Tally,
    mut same: impl FnMut(Point, Point) -> bool,
) -> Vec<Point> {
    let mut kept: Vec<Point> = Vec::new();
    // The region of each contact's current point, and the contacts of each region and
    // of none, in the order they were kept.
    let mut home: Vec<Option<usize>> = Vec::new();
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); n_regions];
    let mut loose: Vec<usize> = Vec::new();
    for (&x, &r) in points.iter().zip(region) {
        let mut test = |k: usize| {
            tally.tests += 1;
            same(kept[k], x)
        };
        let hit = match r {
            None => (0..kept.len()).find(|&k| test(k)),
            Some(r) => first_in_order(&members[r], &loose, test),
        };
        match hit {
            Some(k) => {
                if x.2 < kept[k].2 {
                    kept[k] = x;
                    if home[k] != r {
                        let from = home[k].map_or(&mut loose, |h| &mut members[h]);
                        if let Ok(at) = from.binary_search(&k) {
                            from.remove(at);
                        }
                        let to = r.map_or(&mut loose, |h| &mut members[h]);
                        let at = to.binary_search(&k).unwrap_or_else(|at| at);
                        to.insert(at, k);
                        home[k] = r;
                    }
                }
            }
            None => {
                kept.push(x);
                home.push(r);
                r.map_or(&mut loose, |h| &mut members[h])
                    .push(kept.len() - 1);
            }
        }
    }
    kept
}

/// The first index of the two increasing lists `a` and `b`, in increasing order, for
/// which `test` holds.
fn first_in_order(a: &[usize], b: &[usize], mut test: impl FnMut(usize) -> bool) -> Option<usize> {
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        let k = if j == b.len() || (i < a.len() && a[i] < b[j]) {
            i += 1;
            a[i - 1]
        } else {
            j += 1;
            b[j - 1]
        };
        if test(k) {
            return Some(k);
        }
    }
    None
}

/// Disjoint sets with path halving and union by size (Tarjan, "Efficiency of a good
/// but not linear set union algorithm", JACM 22 (1975)).
struct UnionFind {
    parent: Vec<usize>,
    size: Vec<usize>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind {
            parent: (0..n).collect(),
            size: vec![1; n],
        }
    }

    fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] != x {
            self.parent[x] = self.parent[self.parent[x]];
            x = self.parent[x];
        }
        x
    }

    fn union(&mut self, a: usize, b: usize) {
        let (mut a, mut b) = (self.find(a), self.find(b));
        if a == b {
            return;
        }
        if self.size[a] < self.size[b] {
            std::mem::swap(&mut a, &mut b);
        }
        self.parent[b] = a;
        self.size[a] += self.size[b];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_are_the_components_of_the_cells() {
        // Two chains of touching cells and a lone one; points inside, on an edge and
        // outside every cell.
        let cells = [
            [0.0, 1.0, 0.0, 1.0],
            [1.0, 2.0, 0.5, 1.5],
            [5.0, 6.0, 5.0, 6.0],
            [0.5, 0.8, 3.0, 4.0],
            [5.5, 7.0, 6.0, 6.5],
        ];
        let points = [
            (0.5, 0.5, 0.0),
            (1.9, 1.4, 0.0),
            (6.5, 6.2, 0.0),
            (0.6, 3.5, 0.0),
            (3.0, 3.0, 0.0),
            (1.0, 0.5, 0.0),
        ];
        let r = regions(&cells, &points);
        assert_eq!(r[0], r[1]);
        assert_eq!(r[0], r[5]);
        assert!(r[2].is_some());
        assert_ne!(r[2], r[0]);
        assert_ne!(r[3], r[0]);
        assert_ne!(r[3], r[2]);
        assert_eq!(r[4], None);
    }

    #[test]
    fn merge_keeps_the_first_passing_contact_of_the_region() {
        // `same` holds for every pair: each point joins contact 0 of its region.
        let points = [
            (0.0, 0.0, 3.0),
            (1.0, 1.0, 2.0),
            (2.0, 2.0, 5.0),
            (3.0, 3.0, 1.0),
        ];
        let region = [Some(0), Some(1), Some(0), None];
        let mut tally = Tally::default();
        let kept = merge(&points, &region, 2, &mut tally, |_, _| true);
        // The loose point is compared with every contact and joins the first (the
        // smaller gap wins).
        assert_eq!(kept, vec![(3.0, 3.0, 1.0), (1.0, 1.0, 2.0)]);
        assert_eq!(tally.tests, 2);
    }
}
