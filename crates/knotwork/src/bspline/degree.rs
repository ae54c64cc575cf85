//! Degree elevation and reduction of B-spline curves.
//!
//! Both go through the Bezier segments, as A5.9 and A5.11 of The NURBS Book do span by
//! span: decompose (A5.6), change the degree of each segment, join them with interior
//! knots of full multiplicity, then remove the knots again down to the continuity the
//! curve had (a knot of multiplicity `r` keeps multiplicity `r + t` after elevating by
//! `t`, so the curve keeps its continuity `C^(p-r)`).

use super::sweep::Sweep;
use super::{BSpline, Removal};
use crate::bezier::Bezier;
use crate::error::{Error, Result};

impl BSpline {
    /// The same curve with its degree raised by `times`. A clamped curve stays clamped;
    /// an unclamped one comes back clamped on the same domain (the same curve, with end
    /// knots of full multiplicity); a closed one stays closed.
    pub fn elevate(&self, times: usize) -> Result<BSpline> {
        crate::validate::max_degree("times", times, self.degree.saturating_add(times))?;
        if times == 0 {
            return Ok(self.clone());
        }
        if self.periodic {
            return self.periodic_apply(times, |ext| ext.elevate_open(times));
        }
        self.elevate_open(times)
    }

    fn elevate_open(&self, times: usize) -> Result<BSpline> {
        let segments = self.to_beziers()?;
        let elevated =
            (segments.iter().map(|s| s.curve.elevate(times))).collect::<Result<Vec<Bezier>>>()?;
        self.rejoin(&segments, &elevated, times as isize, 0.0)
            .map(|r| r.curve)
    }

    /// The curve with its degree lowered by one where every segment can be reduced
    /// within `tol` (else an error with the bound reached); interior knots are then
    /// removed, within what is left of `tol`, back to the continuity of the original.
    /// Returns the curve and a bound on how far it moved.
    pub fn reduce(&self, tol: f64) -> Result<Removal> {
        crate::validate::tolerance(tol, crate::validate::Infinite::Refused)?;
        if self.degree == 0 {
            return Err(Error::DegreeTooLow {
                argument: "curve",
                degree: 0,
                min: 1,
                purpose: "to be reduced",
            });
        }
        if self.periodic {
            return Err(Error::ClosedUnsupported {
                operation: "degree reduction",
            });
        }
        let segments = self.to_beziers()?;
        let mut reduced = Vec::with_capacity(segments.len());
        let mut worst: f64 = 0.0;
        for s in &segments {
            let (q, bound) = s.curve.reduce(tol)?;
            worst = worst.max(bound);
            reduced.push(q);
        }
        self.rejoin(&segments, &reduced, -1, tol - worst)
            .map(|r| Removal {
                bound: r.bound + worst,
                ..r
            })
    }

    /// Joins new segments (degree changed by `delta`) on the old breaks and removes each
    /// interior knot down to multiplicity `r + delta` (its old multiplicity `r` shifted),
    /// each removal within `budget` in all.
    fn rejoin(
        &self,
        old: &[super::BezierSegment],
        new: &[Bezier],
        delta: isize,
        budget: f64,
    ) -> Result<Removal> {
        let breaks: Vec<f64> = old
            .iter()
            .map(|s| s.start)
            .chain(old.last().map(|s| s.end))
            .collect();
        let curve = BSpline::from_beziers(new, crate::Breaks::At(&breaks), f64::INFINITY)?;
        let q = curve.degree as isize;
        let slack = exact_slack(&curve);
        // The removals run left to right on one sweep (each is local: see `sweep`), so
        // that rejoining costs O(n) and not a copy of the curve per knot.
        let mut sweep = Sweep::new(&curve);
        let mut bound = 0.0;
        let mut removed = 0;
        // Joint j's last copy sits at index q j + q in the joined curve, less the copies
        // removed before it.
        for (j, &u) in breaks[1..breaks.len() - 1].iter().enumerate() {
            let r = self.knots.multiplicity(u) as isize;
            let target = (r + delta).clamp(0, q);
            let excess = (q - target).max(0) as usize;
            if excess == 0 {
                continue;
            }
            let last = (q as usize) * (j + 1) + q as usize - removed;
            debug_assert_eq!(sweep.knot(last), u);
            let (gone, step) = sweep.remove(last, excess, (budget - bound).max(0.0) + slack)?;
            bound += step;
            removed += gone;
        }
        Ok(Removal {
            curve: sweep.finish()?,
            removed,
            bound,
        })
    }
}

/// Rounding allowance for removals that are exact in real arithmetic (the knots left
/// after elevation are removable by construction): a few ulps of the control points.
fn exact_slack(curve: &BSpline) -> f64 {
    let scale = curve.control.iter().fold(0.0f64, |m, &x| m.max(x.abs()));
    1e-10 * (1.0 + scale)
}
