//! Operations on closed (periodic) curves by unrolling.
//!
//! A closed curve is one period of a bi-infinite periodic B-spline: knots
//! `T_{i + jN} = t_i + jP` and control points `C_{i + jN} = p_i` (`N` distinct points,
//! period `P`). An operation that is local in the knots (insertion, removal, elevation)
//! is applied to a stretch of that bi-infinite curve several periods long, with the
//! change repeated in every period, and one period is then cut out again in the
//! standard layout (domain start at knot index `degree`). Because the basis functions
//! that reach into the domain are linearly independent there, the cut-out control
//! points wrap up to rounding; the wrap is then made exact.

use super::BSpline;
use crate::error::{ErrorKind, Result};
use crate::knots::KnotVector;

impl BSpline {
    /// The period `P = knots[n_control] - knots[degree]` of a closed curve.
    pub(crate) fn period(&self) -> f64 {
        let (a, b) = self.domain();
        b - a
    }

    /// `u` checked finite and wrapped into `[a, b)`.
    pub(crate) fn wrap_checked(&self, u: f64) -> Result<f64> {
        crate::validate::finite("u", ErrorKind::Parameter, &[u])?;
        let (a, b) = self.domain();
        let w = a + (u - a).rem_euclid(b - a);
        Ok(if w >= b { a } else { w })
    }

    /// Number of distinct control points of a closed curve.
    fn period_points(&self) -> usize {
        self.n_control() - self.degree
    }

    /// `periods` periods of the bi-infinite curve on each side of the stored window, as
    /// an ordinary (non-periodic) B-spline.
    fn unrolled(&self, periods: usize) -> BSpline {
        let (nn, d) = (self.period_points(), self.dim);
        let t = self.knots.values();
        let period = self.period();
        let extra = (periods * nn) as isize;
        let m = t.len() as isize - 1;
        let knot = |k: isize| {
            let (i, j) = (k.rem_euclid(nn as isize), k.div_euclid(nn as isize));
            t[i as usize] + j as f64 * period
        };
        let mut knots: Vec<f64> = (-extra..=m + extra)
            .map(|k| {
                if (0..=m).contains(&k) {
                    t[k as usize]
                } else {
                    knot(k)
                }
            })
            .collect();
        // The stored knots wrap to rounding only (`new_periodic`'s tolerance), so a
        // shifted copy may fall an ulp below its stored neighbour: keep them sorted.
        for i in 1..knots.len() {
            knots[i] = knots[i].max(knots[i - 1]);
        }
        let n = self.n_control() as isize;
        let mut control = Vec::with_capacity((n + 2 * extra) as usize * d);
        for k in -extra..n + extra {
            let i = k.rem_euclid(nn as isize) as usize;
            control.extend_from_slice(&self.control[i * d..][..d]);
        }
        BSpline {
            knots: KnotVector::new(knots).expect("unrolled periodic knots are sorted"),
            control,
            dim: d,
            degree: self.degree,
            periodic: false,
            forms: Default::default(),
        }
    }

    /// Applies `op` to the unrolled curve and cuts one period back out in the standard
    /// layout. `extra_degree` is how much `op` raises the degree (to unroll enough).
    pub(crate) fn periodic_apply(
        &self,
        extra_degree: usize,
        op: impl FnOnce(&BSpline) -> Result<BSpline>,
    ) -> Result<BSpline> {
        let nn = self.period_points();
        let periods = (self.degree + extra_degree + 1) / nn + 2;
        let ext = op(&self.unrolled(periods))?;
        let (a, _) = self.domain();
        cut_period(&ext, a, self.period())
    }
}

/// One period `[a', a' + period]` of the periodic curve `ext`, where `a'` is the first
/// knot at or after `a` (a small tolerance absorbs the rounding of unrolled knots).
fn cut_period(ext: &BSpline, a: f64, period: f64) -> Result<BSpline> {
    let (q, d) = (ext.degree, ext.dim);
    let t = ext.knots.values();
    let tol = 1e-12 * (a.abs() + period);
    let ia = t.partition_point(|&x| x < a - tol);
    let start = t[ia];
    let ib = t.partition_point(|&x| x < start + period - tol);
    let nn = ib - ia;
    let mut knots: Vec<f64> = t[ia - q..=ib + q].to_vec();
    let mut control = ext.control[(ia - q) * d..(ib) * d].to_vec();
    // Exact wrap: the last q points are the first q, the knots repeat with the period.
    for j in 0..q * d {
        control[nn * d + j] = control[j];
    }
    knots[q] = start;
    knots[q + nn] = start + period;
    let kv = KnotVector::new(knots)?;
    BSpline::new_periodic(kv, control, d, q)
}
