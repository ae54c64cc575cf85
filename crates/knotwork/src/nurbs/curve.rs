//! NURBS curves take part in every geometric query ([`crate::geometry::CurveGeometry`])
//! through [`ParamCurve`], with rational Bezier pieces.

use std::ops::Range;

use super::{Nurbs, RationalBezierSegment};
use crate::error::Result;
use crate::geometry::{check_in_domain, ParamCurve, Piece};

impl ParamCurve for Nurbs {
    fn dim(&self) -> usize {
        Nurbs::dim(self)
    }

    fn domain(&self) -> (f64, f64) {
        Nurbs::domain(self)
    }

    /// Rational derivatives by A4.2 ([`Nurbs::derivatives_into`]).
    fn eval_derivatives(&self, us: &[f64], nu: usize, out: &mut [f64]) -> Result<()> {
        // The geometric queries take no `extrapolate`.
        self.derivatives_into(us, nu, out, crate::Extrapolate::No)
            .map_err(crate::Error::without_extrapolation)
    }

    /// The rational Bezier segments of [`Nurbs::to_beziers`] (A5.6 on the homogeneous
    /// curve), with their positive weights.
    fn pieces(&self) -> Result<Vec<Piece>> {
        Ok(self
            .to_beziers()?
            .iter()
            .map(RationalBezierSegment::to_piece)
            .collect())
    }

    fn control_polygon(&self) -> &[f64] {
        self.control_points()
    }

    /// With positive weights the strong convex hull property holds as for B-splines
    /// (The NURBS Book, sec. 4.2): on `[t_i, t_{i+1})` the curve lies in the hull of
    /// `P_{i-p} ..= P_i`. A closed curve wraps `u`.
    fn span_control(&self, u: f64) -> Result<Range<usize>> {
        let h = self.homogeneous();
        let (a, b) = h.domain();
        let u = if h.is_periodic() && u.is_finite() {
            (a + (u - a).rem_euclid(b - a)).min(b)
        } else {
            u
        };
        check_in_domain("u", u, (a, b))?;
        let p = h.degree();
        let span = h.knots().span(u, p)?;
        Ok(span - p..span + 1)
    }

    fn is_closed(&self) -> bool {
        self.is_periodic()
    }
}
