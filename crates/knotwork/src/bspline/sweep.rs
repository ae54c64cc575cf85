//! Many knot removals in one left-to-right pass, in time linear in the curve.
//!
//! Knot removal (A5.8) is local: removing `u` (last copy at index `r`, multiplicity
//! `s`) reads the knots `t[r-2p-1 ..= r+p+1]` and the control points
//! `P[r-p-s-1 ..= r+1]`, changes only those points and shifts everything after them.
//! A single removal that rebuilds the whole curve costs `O(n)`, so a sequence of them
//! along the curve (degree elevation's rejoining, `simplify`) costs `O(n^2)`. Here the
//! curve is a gap buffer: knots and points before a cursor in order, the rest reversed
//! (the next one last), so that a removal pops a window of `O(p)` knots and points
//! from the cursor, runs A5.8 on that window as a curve of its own, and pushes the
//! result back; moving the cursor moves one knot and one point. Every removal then
//! computes exactly what it computes on the whole curve.

use super::BSpline;
use crate::error::Result;
use crate::knots::KnotVector;

/// A non-periodic B-spline being edited by knot removals (see the module docs).
pub(super) struct Sweep {
    p: usize,
    d: usize,
    /// Knots `0 .. k` and control points `0 .. k` (`k` the cursor).
    lt: Vec<f64>,
    lc: Vec<f64>,
    /// Knots `k ..` and control points `k ..`, reversed by knot / by point.
    rt: Vec<f64>,
    rc: Vec<f64>,
}

impl Sweep {
    /// The sweep over `curve` (non-periodic), cursor at the start.
    pub(super) fn new(curve: &BSpline) -> Sweep {
        let d = curve.dim;
        let mut rt = curve.knots.values().to_vec();
        rt.reverse();
        let mut rc = Vec::with_capacity(curve.control.len());
        for pt in curve.control.chunks_exact(d).rev() {
            rc.extend_from_slice(pt);
        }
        Sweep {
            p: curve.degree,
            d,
            lt: Vec::with_capacity(rt.len()),
            lc: Vec::with_capacity(rc.len()),
            rt,
            rc,
        }
    }

    /// The number of knots.
    pub(super) fn n_knots(&self) -> usize {
        self.lt.len() + self.rt.len()
    }

    /// Knot `i`.
    pub(super) fn knot(&self, i: usize) -> f64 {
        let k = self.lt.len();
        if i < k {
            self.lt[i]
        } else {
            self.rt[self.rt.len() - 1 - (i - k)]
        }
    }

    /// The index of the last copy of the knot at index `i`.
    pub(super) fn last_copy(&self, i: usize) -> usize {
        let (u, m) = (self.knot(i), self.n_knots());
        let mut r = i;
        while r + 1 < m && self.knot(r + 1) == u {
            r += 1;
        }
        r
    }

    /// The index of the first copy of the knot at index `i`.
    pub(super) fn first_copy(&self, i: usize) -> usize {
        let u = self.knot(i);
        let mut f = i;
        while f > 0 && self.knot(f - 1) == u {
            f -= 1;
        }
        f
    }

    /// Moves the cursor to knot `k` (a control point moves with its knot while there is
    /// one: there are `p + 1` fewer points than knots).
    fn seek(&mut self, k: usize) {
        let d = self.d;
        while self.lt.len() < k {
            self.lt.push(self.rt.pop().expect("seek within the knots"));
            if !self.rc.is_empty() {
                let at = self.rc.len() - d;
                self.lc.extend_from_slice(&self.rc[at..]);
                self.rc.truncate(at);
            }
        }
        while self.lt.len() > k {
            self.rt.push(self.lt.pop().expect("seek within the knots"));
            if self.lc.len() / d > self.lt.len() {
                let at = self.lc.len() - d;
                self.rc.extend_from_slice(&self.lc[at..]);
                self.lc.truncate(at);
            }
        }
    }

    /// Removes the knot whose last copy is at index `r` up to `times` times within `tol`
    /// (A5.8, [`BSpline::remove_knot`]'s test); returns how many copies went and the
    /// bound of the removal. The knot must be interior to the domain.
    pub(super) fn remove(&mut self, r: usize, times: usize, tol: f64) -> Result<(usize, f64)> {
        let (p, d) = (self.p, self.d);
        let u = self.knot(r);
        // The window: from 2p + 3 knots before r to 2p + 3 after (or the curve's ends),
        // enough for every index A5.8 touches (see the module docs).
        let start = r.saturating_sub(2 * p + 3);
        self.seek(start);
        let len = (r - start + 2 * p + 4).min(self.rt.len());
        let knots: Vec<f64> = self.rt[self.rt.len() - len..]
            .iter()
            .rev()
            .copied()
            .collect();
        let n_local = len - p - 1;
        let mut control = Vec::with_capacity(n_local * d);
        for pt in self.rc[self.rc.len() - n_local * d..].chunks_exact(d).rev() {
            control.extend_from_slice(pt);
        }
        let local = BSpline::new(KnotVector::new(knots)?, control, d, p)?;
        let removal = local.remove_open(u, times, tol)?;
        self.rt.truncate(self.rt.len() - len);
        self.rc.truncate(self.rc.len() - n_local * d);
        let c = removal.curve;
        self.rt.extend(c.knots.values().iter().rev());
        for pt in c.control.chunks_exact(d).rev() {
            self.rc.extend_from_slice(pt);
        }
        Ok((removal.removed, removal.bound))
    }

    /// The curve.
    pub(super) fn finish(mut self) -> Result<BSpline> {
        let (p, d) = (self.p, self.d);
        self.seek(self.n_knots());
        BSpline::new(KnotVector::new(self.lt)?, self.lc, d, p)
    }
}
