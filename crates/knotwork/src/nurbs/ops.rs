//! The toolbox operations on NURBS curves, applied to the homogeneous curve.
//!
//! Knot insertion (A5.1), refinement (A5.4), decomposition (A5.6), degree elevation
//! (A5.9), split, subcurve, reversal and reparametrisation change the representation of
//! the polynomial curve `C^w` and not the curve itself, so they leave its projection
//! unchanged (The NURBS Book, ch. 5: "apply the algorithm to the `P^w_i`"). Knot removal
//! and degree reduction move `C^w` by a bounded amount; the bound is turned into one on
//! the Cartesian curve as in the book's remark on eq. (5.30), p. 185. Affine maps act on
//! the Cartesian points with the weights unchanged (rational curves are affinely
//! invariant, sec. 4.2).

use super::{homogenize, Nurbs, RationalBezier, RationalBezierSegment};
use crate::bspline::{remove_greedily, BSpline, Removal};
use crate::error::{Error, Result};
use crate::options::Breaks;
use crate::validate;

/// The result of a knot removal (or degree reduction) of a NURBS curve: the fields of
/// [`Removal`], whose `bound` holds for the Cartesian curves.
///
/// If the homogeneous curves differ by at most `e` (the bound of
/// [`BSpline::remove_knot`]), then with `C = A / w`, `C' = A' / w'`:
/// `C - C' = ((A - A') + C' (w' - w)) / w`, and `w(u) >= w_min` (a convex combination
/// of the weights), `|C'(u)| <= |P'|_max` (the convex hull), so
/// `|C - C'| <= e (1 + |P'|_max) / w_min`.
pub type NurbsRemoval = Removal<Nurbs>;

impl Nurbs {
    /// The same curve with `u` inserted `times` times (A5.1 on the homogeneous points).
    pub fn insert_knot(&self, u: f64, times: usize) -> Result<Nurbs> {
        Nurbs::from_homogeneous(self.homog.insert_knot(u, times)?)
    }

    /// The same curve with all of `new_knots` inserted in one pass (A5.4).
    pub fn refine(&self, new_knots: &[f64]) -> Result<Nurbs> {
        Nurbs::from_homogeneous(self.homog.refine(new_knots)?)
    }

    /// Removes the interior knot `u` up to `times` times while the curve moves by at most
    /// `tol` (A5.8 on the homogeneous points).
    ///
    /// The homogeneous test runs with the book's tolerance for rational curves (remark on
    /// eq. (5.30), p. 185): `tol * w_min / (1 + |P|_max)`. The Cartesian bound of the
    /// result (see [`NurbsRemoval::bound`]) uses the new curve's `|P|_max`; should it
    /// exceed `tol`, or a weight turn non-positive, one copy fewer is removed.
    pub fn remove_knot(&self, u: f64, times: usize, tol: f64) -> Result<NurbsRemoval> {
        check_tol(tol)?;
        self.bounded(times, tol, |c, want, tol_h| {
            let r = c.remove_knot(u, want, tol_h)?;
            Ok((r.curve, r.removed, r.bound))
        })
    }

    /// Removes every knot that can go while the curve moves by at most `tol` in all:
    /// again and again the first interior knot that [`Self::remove_knot`] removes with
    /// the tolerance left, as often as it can. An open curve is simplified in one sweep
    /// (`O(n p^2)`; see `simplify`) with the same removals.
    pub fn simplify(&self, tol: f64) -> Result<NurbsRemoval> {
        check_tol(tol)?;
        if !self.is_periodic() {
            if let Some(r) = super::simplify::simplify_open(self, tol)? {
                return Ok(r);
            }
        }
        self.simplify_restarting(tol)
    }

    /// [`Self::simplify`] as the definition reads: after each removal, every knot is
    /// tried again from the first (`O(n)` tests per removal).
    pub(super) fn simplify_restarting(&self, tol: f64) -> Result<NurbsRemoval> {
        let interior = |c: &Nurbs| {
            let (a, b) = c.domain();
            let inside = |u: &f64| {
                if c.is_periodic() {
                    (a..b).contains(u)
                } else {
                    a < *u && *u < b
                }
            };
            c.knots()
                .distinct()
                .into_iter()
                .map(|(u, _)| u)
                .filter(inside)
                .collect()
        };
        remove_greedily(self.clone(), interior, |c, u, bound| {
            c.remove_knot(u, usize::MAX, (tol - bound).max(0.0))
        })
    }

    /// The degree lowered by one where the homogeneous curve allows it within the
    /// scaled tolerance (as [`Nurbs::remove_knot`] scales it), else an error.
    pub fn reduce(&self, tol: f64) -> Result<NurbsRemoval> {
        check_tol(tol)?;
        let scale = self.min_weight() / (1.0 + self.max_norm());
        let r = self.homog.reduce(tol * scale)?;
        let curve = Nurbs::from_homogeneous(r.curve)?;
        let bound = r.bound * (1.0 + curve.max_norm()) / self.min_weight();
        if bound > tol {
            return Err(Error::ReductionExceedsTol {
                degree: None,
                bound,
                tol,
            });
        }
        Ok(NurbsRemoval {
            curve,
            removed: r.removed,
            bound,
        })
    }

    /// Runs a removal `op(homogeneous, times, homogeneous_tol)` and converts its bound,
    /// retrying with one copy fewer while the Cartesian bound exceeds `tol`.
    fn bounded(
        &self,
        times: usize,
        tol: f64,
        op: impl Fn(&BSpline, usize, f64) -> Result<(BSpline, usize, f64)>,
    ) -> Result<NurbsRemoval> {
        let w_min = self.min_weight();
        let tol_h = tol * w_min / (1.0 + self.max_norm());
        let mut want = times;
        while want > 0 {
            let (h, removed, bound_h) = op(&self.homog, want, tol_h)?;
            if removed == 0 {
                break;
            }
            if let Ok(curve) = Nurbs::from_homogeneous(h) {
                let bound = bound_h * (1.0 + curve.max_norm()) / w_min;
                if bound <= tol {
                    return Ok(NurbsRemoval {
                        curve,
                        removed,
                        bound,
                    });
                }
            }
            want = removed - 1;
        }
        Ok(NurbsRemoval {
            curve: self.clone(),
            removed: 0,
            bound: 0.0,
        })
    }

    /// The rational Bezier segments, one per non-empty knot span of the domain (A5.6 on
    /// the homogeneous curve).
    pub fn to_beziers(&self) -> Result<Vec<RationalBezierSegment>> {
        self.homog
            .to_beziers()?
            .into_iter()
            .map(|s| {
                Ok(RationalBezierSegment {
                    start: s.start,
                    end: s.end,
                    curve: RationalBezier::from_homogeneous(&s.curve)?,
                })
            })
            .collect()
    }

    /// Joins rational Bezier curves of one degree end to start into a clamped NURBS
    /// curve with interior knots `breaks[1..-1]` of multiplicity `degree`
    /// (see [`BSpline::from_beziers`]). Each curve's weights are first scaled (which
    /// leaves it unchanged) so that its first weight equals the previous curve's last;
    /// consecutive curves must meet within `tol`, and the joint takes the first curve's
    /// end point.
    pub fn from_beziers(curves: &[RationalBezier], breaks: Breaks, tol: f64) -> Result<Nurbs> {
        crate::validate::tolerance(tol, crate::validate::Infinite::Allowed)?;
        let mut scaled: Vec<RationalBezier> = Vec::with_capacity(curves.len());
        for (i, c) in curves.iter().enumerate() {
            let Some(prev) = scaled.last() else {
                scaled.push(c.clone());
                continue;
            };
            if c.dim() != prev.dim() || c.degree() != prev.degree() {
                break; // BSpline::from_beziers reports the mismatch
            }
            let d = c.dim();
            let end = &prev.control_points()[prev.control_points().len() - d..];
            let start = &c.control_points()[..d];
            validate::meet("curves", Some(i), end, start, tol)?;
            let factor = prev.weights()[prev.n_control() - 1] / c.weights()[0];
            scaled.push(c.scaled_weights(factor)?);
        }
        if scaled.len() < curves.len() {
            scaled.extend_from_slice(&curves[scaled.len()..]);
        }
        let homog = scaled
            .iter()
            .map(RationalBezier::homogeneous)
            .collect::<Result<Vec<_>>>()?;
        Nurbs::from_homogeneous(BSpline::from_beziers(&homog, breaks, f64::INFINITY)?)
    }

    /// The same curve with its degree raised by `times` (A5.9 on the homogeneous curve).
    pub fn elevate(&self, times: usize) -> Result<Nurbs> {
        Nurbs::from_homogeneous(self.homog.elevate(times)?)
    }

    /// The same curve with clamped ends on the same domain (see [`BSpline::clamped_form`]).
    pub fn clamped_form(&self) -> Result<Nurbs> {
        Nurbs::from_homogeneous(self.homog.clamped_form()?)
    }

    /// The curves on `[a, u]` and `[u, b]`, each clamped, for `u` inside the domain.
    pub fn split(&self, u: f64) -> Result<(Nurbs, Nurbs)> {
        let (l, r) = self.homog.split(u)?;
        Ok((Nurbs::from_homogeneous(l)?, Nurbs::from_homogeneous(r)?))
    }

    /// The piece of the curve on `[u0, u1]`, clamped.
    pub fn subcurve(&self, u0: f64, u1: f64) -> Result<Nurbs> {
        Nurbs::from_homogeneous(self.homog.subcurve(u0, u1)?)
    }

    /// The same curve traversed backwards on the same domain: `Q(u) = C(a + b - u)`.
    ///
    /// Fails where [`BSpline::reversed`] does (knots that rounding would merge).
    pub fn reversed(&self) -> Result<Nurbs> {
        Nurbs::from_homogeneous(self.homog.reversed()?)
    }

    /// The same curve on the domain `[start, end]` (an affine change of parameter; the
    /// weights are unchanged).
    pub fn reparametrized(&self, start: f64, end: f64) -> Result<Nurbs> {
        Nurbs::from_homogeneous(self.homog.reparametrized(start, end)?)
    }

    /// The curve under the affine map `x -> A x + offset` (`A` is `out_dim x dim`,
    /// row-major): the map applied to the Cartesian control points, the weights
    /// unchanged (affine invariance of rational curves, The NURBS Book, sec. 4.2).
    pub fn transformed(&self, matrix: &[f64], out_dim: usize, offset: &[f64]) -> Result<Nurbs> {
        let control =
            crate::bspline::affine_points(&self.control, self.dim(), matrix, out_dim, offset)?;
        let ctor = if self.is_periodic() {
            Nurbs::new_periodic
        } else {
            Nurbs::new
        };
        ctor(
            self.knots().clone(),
            control,
            out_dim,
            self.weights.clone(),
            self.degree(),
        )
    }

    /// This curve followed by `other`, whose start must meet this curve's end within
    /// `tol` (Cartesian distance). Both are clamped, `other`'s weights are scaled so that
    /// its first weight equals this curve's last (which leaves it unchanged), and it is
    /// shifted to continue the domain; the joint is a knot of multiplicity `degree`.
    pub fn join(&self, other: &Nurbs, tol: f64) -> Result<Nurbs> {
        crate::validate::tolerance(tol, crate::validate::Infinite::Allowed)?;
        if other.degree() != self.degree() || other.dim() != self.dim() {
            return Err(Error::Incompatible {
                argument: "other",
                index: None,
                degree: self.degree(),
                dim: self.dim(),
                got_degree: other.degree(),
                got_dim: other.dim(),
            });
        }
        let d = self.dim();
        let left = self.clamped_form()?;
        let right = other.clamped_form()?;
        let end = &left.control[left.control.len() - d..];
        let start = &right.control[..d];
        validate::meet("other", None, end, start, tol)?;
        let factor = left.weights[left.n_control() - 1] / right.weights[0];
        let weights: Vec<f64> = right.weights.iter().map(|w| w * factor).collect();
        let right_h = BSpline::new(
            right.knots().clone(),
            homogenize(&right.control, d, &weights),
            d + 1,
            right.degree(),
        )?;
        Nurbs::from_homogeneous(left.homog.join(&right_h, f64::INFINITY)?)
    }
}

fn check_tol(tol: f64) -> Result<()> {
    crate::validate::tolerance(tol, crate::validate::Infinite::Refused)
}
