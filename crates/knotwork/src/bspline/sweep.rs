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
//!
//! A sweep over a homogeneous (NURBS) curve also keeps, for each side of the gap, the
//! running maximum of the Cartesian norms `|P_i|` and minimum of the weights of its
//! points from the far end inwards, so that the extremes of the whole curve and of
//! everything outside a window are known in `O(1)` (the rational removal test scales
//! its tolerance by them).

use super::BSpline;
use crate::error::Result;
use crate::knots::KnotVector;

/// The extremes of a run of homogeneous points `(w P, w)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Extremes {
    /// The largest `|P|` (0 for no point), with `P = (w P) / w` as
    /// [`crate::nurbs::Nurbs::from_homogeneous`] divides.
    pub(crate) norm: f64,
    /// The index (in the curve) of a point with that norm, for the points before the
    /// cursor.
    pub(crate) at: usize,
    /// The smallest weight (infinity for no point).
    pub(crate) weight: f64,
    /// How many points have a weight that is not finite and positive, or a non-finite
    /// Cartesian coordinate (the new curve would be refused).
    pub(crate) bad: usize,
}

impl Extremes {
    const NONE: Extremes = Extremes {
        norm: 0.0,
        at: 0,
        weight: f64::INFINITY,
        bad: 0,
    };

    /// The extremes of one homogeneous point, index `at`.
    pub(crate) fn of(h: &[f64], at: usize) -> Extremes {
        let d = h.len() - 1;
        let w = h[d];
        let mut finite = true;
        let norm = h[..d]
            .iter()
            .map(|&x| {
                let c = x / w;
                finite &= c.is_finite();
                c * c
            })
            .sum::<f64>()
            .sqrt();
        let ok = finite && w.is_finite() && w > 0.0;
        Extremes {
            norm,
            at,
            weight: w,
            bad: usize::from(!ok),
        }
    }

    /// Of the union of two runs (the first's point on a tie of norms).
    pub(crate) fn and(self, o: Extremes) -> Extremes {
        Extremes {
            norm: self.norm.max(o.norm),
            at: if o.norm > self.norm { o.at } else { self.at },
            weight: self.weight.min(o.weight),
            bad: self.bad + o.bad,
        }
    }
}

/// A non-periodic B-spline being edited by knot removals (see the module docs).
pub(crate) struct Sweep {
    p: usize,
    d: usize,
    /// Knots `0 .. k` and control points `0 .. k` (`k` the cursor).
    lt: Vec<f64>,
    lc: Vec<f64>,
    /// Knots `k ..` and control points `k ..`, reversed by knot / by point.
    rt: Vec<f64>,
    rc: Vec<f64>,
    /// For a homogeneous curve: the extremes of `lc[..=i]` and of `rc[..=i]` (points).
    tracked: bool,
    le: Vec<Extremes>,
    re: Vec<Extremes>,
    /// The knot and point counts of the window last taken.
    window: (usize, usize),
}

impl Sweep {
    /// The sweep over `curve` (non-periodic), cursor at the start.
    pub(crate) fn new(curve: &BSpline) -> Sweep {
        let d = curve.dim;
        let mut rt = curve.knots.values().to_vec();
        rt.reverse();
        let mut sweep = Sweep {
            p: curve.degree,
            d,
            lt: Vec::with_capacity(rt.len()),
            lc: Vec::with_capacity(curve.control.len()),
            rt,
            rc: Vec::with_capacity(curve.control.len()),
            tracked: false,
            le: Vec::new(),
            re: Vec::new(),
            window: (0, 0),
        };
        sweep.push_right(curve.control.chunks_exact(d).rev());
        sweep
    }

    /// The sweep over the homogeneous curve of a NURBS curve, keeping [`Extremes`].
    pub(crate) fn tracked(homogeneous: &BSpline) -> Sweep {
        let mut sweep = Sweep::new(homogeneous);
        sweep.tracked = true;
        let pts = std::mem::take(&mut sweep.rc);
        sweep.push_right(pts.chunks_exact(sweep.d));
        sweep
    }

    /// The number of knots.
    pub(crate) fn n_knots(&self) -> usize {
        self.lt.len() + self.rt.len()
    }

    /// The degree.
    pub(crate) fn degree(&self) -> usize {
        self.p
    }

    /// Knot `i`.
    pub(crate) fn knot(&self, i: usize) -> f64 {
        let k = self.lt.len();
        if i < k {
            self.lt[i]
        } else {
            self.rt[self.rt.len() - 1 - (i - k)]
        }
    }

    /// The index of the last copy of the knot at index `i`.
    pub(crate) fn last_copy(&self, i: usize) -> usize {
        let (u, m) = (self.knot(i), self.n_knots());
        let mut r = i;
        while r + 1 < m && self.knot(r + 1) == u {
            r += 1;
        }
        r
    }

    /// The index of the first copy of the knot at index `i`.
    pub(crate) fn first_copy(&self, i: usize) -> usize {
        let u = self.knot(i);
        let mut f = i;
        while f > 0 && self.knot(f - 1) == u {
            f -= 1;
        }
        f
    }

    /// Pushes points onto the right side (the first given ends deepest).
    fn push_right<'a>(&mut self, pts: impl Iterator<Item = &'a [f64]>) {
        // Points on the right count from the curve's end: no index kept.
        let at = self.tracked.then_some(usize::MAX);
        for pt in pts {
            push_point(&mut self.rc, &mut self.re, pt, at);
        }
    }

    fn pop_right(&mut self) -> Vec<f64> {
        pop_point(&mut self.rc, &mut self.re, self.d)
    }

    fn push_left(&mut self, pt: &[f64]) {
        let at = self.tracked.then_some(self.lc.len() / self.d);
        push_point(&mut self.lc, &mut self.le, pt, at);
    }

    fn pop_left(&mut self) -> Vec<f64> {
        pop_point(&mut self.lc, &mut self.le, self.d)
    }

    /// Moves the cursor to knot `k` (a control point moves with its knot while there is
    /// one: there are `p + 1` fewer points than knots).
    fn seek(&mut self, k: usize) {
        let d = self.d;
        while self.lt.len() < k {
            self.lt.push(self.rt.pop().expect("seek within the knots"));
            if !self.rc.is_empty() {
                let pt = self.pop_right();
                self.push_left(&pt);
            }
        }
        while self.lt.len() > k {
            self.rt.push(self.lt.pop().expect("seek within the knots"));
            if self.lc.len() / d > self.lt.len() {
                let pt = self.pop_left();
                self.push_right(std::iter::once(&pt[..]));
            }
        }
    }

    /// The window around the knot whose last copy is at index `r` as a curve of its
    /// own: from `2p + 3` knots before `r` to `2p + 3` after (or the curve's ends),
    /// enough for every index A5.8 touches (see the module docs). The cursor moves to
    /// its start.
    pub(crate) fn take_window(&mut self, r: usize) -> Result<BSpline> {
        let (p, d) = (self.p, self.d);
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
        self.window = (len, n_local);
        BSpline::new(KnotVector::new(knots)?, control, d, p)
    }

    /// Puts the knots and points of the window last taken, edited, in its place.
    pub(crate) fn put_window(&mut self, knots: &[f64], points: &[f64]) {
        let (len, n_local) = self.window;
        self.rt.truncate(self.rt.len() - len);
        for _ in 0..n_local {
            self.pop_right();
        }
        self.rt.extend(knots.iter().rev());
        self.push_right(points.chunks_exact(self.d).rev());
        self.window = (knots.len(), points.len() / self.d);
    }

    /// The index in the curve of the window's first point.
    pub(crate) fn window_start(&self) -> usize {
        self.lc.len() / self.d
    }

    /// The extremes of the whole curve (a tracked sweep).
    pub(crate) fn extremes(&self) -> Extremes {
        self.before_window().and(self.after_window(0))
    }

    /// The extremes of the points before the window (its cursor).
    pub(crate) fn before_window(&self) -> Extremes {
        self.le.last().copied().unwrap_or(Extremes::NONE)
    }

    /// The extremes of the points after the first `window_points` at the cursor (`at`
    /// is not set for them).
    pub(crate) fn after_window(&self, window_points: usize) -> Extremes {
        let below = self.re.len().saturating_sub(window_points);
        below.checked_sub(1).map_or(Extremes::NONE, |i| self.re[i])
    }

    /// The largest norm of the points outside the `count` points from index `start`
    /// (a scan of the whole curve).
    pub(crate) fn norm_outside(&self, start: usize, count: usize) -> f64 {
        let d = self.d;
        let n_left = self.lc.len() / d;
        let n = n_left + self.rc.len() / d;
        let point = |i: usize| {
            if i < n_left {
                &self.lc[i * d..(i + 1) * d]
            } else {
                let k = n - 1 - i;
                &self.rc[k * d..(k + 1) * d]
            }
        };
        (0..n)
            .filter(|&i| i < start || i >= start + count)
            .map(|i| Extremes::of(point(i), i).norm)
            .fold(0.0, f64::max)
    }

    /// The extremes of the points outside the window last taken.
    pub(crate) fn outside_window(&self) -> Extremes {
        self.before_window().and(self.after_window(self.window.1))
    }

    /// Removes the knot whose last copy is at index `r` up to `times` times within `tol`
    /// (A5.8, [`BSpline::remove_knot`]'s test); returns how many copies went and the
    /// bound of the removal. The knot must be interior to the domain.
    pub(crate) fn remove(&mut self, r: usize, times: usize, tol: f64) -> Result<(usize, f64)> {
        let u = self.knot(r);
        let local = self.take_window(r)?;
        let removal = local.remove_open(u, times, tol)?;
        if removal.removed > 0 {
            let c = &removal.curve;
            self.put_window(c.knots.values(), &c.control);
        }
        Ok((removal.removed, removal.bound))
    }

    /// The curve.
    pub(crate) fn finish(mut self) -> Result<BSpline> {
        let (p, d) = (self.p, self.d);
        self.seek(self.n_knots());
        BSpline::new(KnotVector::new(self.lt)?, self.lc, d, p)
    }
}

/// Pushes `pt` onto one side, and its running extremes if tracked (`at` its index).
fn push_point(points: &mut Vec<f64>, runs: &mut Vec<Extremes>, pt: &[f64], at: Option<usize>) {
    points.extend_from_slice(pt);
    if let Some(at) = at {
        let e = Extremes::of(pt, at);
        runs.push(runs.last().map_or(e, |r| r.and(e)));
    }
}

/// Pops the last point of one side (and its running extremes, if tracked).
fn pop_point(points: &mut Vec<f64>, runs: &mut Vec<Extremes>, d: usize) -> Vec<f64> {
    runs.pop();
    points.split_off(points.len() - d)
}
