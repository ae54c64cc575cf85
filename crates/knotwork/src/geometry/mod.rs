//! Geometric queries on curves (issue 3): differential geometry, arc length, closest
//! point, bounds and hulls, flattening, intersections.
//!
//! Every query is written once, against two small traits:
//!
//! - [`ParamCurve`]: what a curve type must provide: its dimension, its domain,
//!   derivatives at many parameters, its polynomial (or rational) Bezier [`Piece`]s
//!   (the one piece type of the crate, [`crate::BezierPiece`], from each class's
//!   `to_piece`) in parameter order, and its control polygon. [`BSpline`] and
//!   [`Bezier`] implement it here; a NURBS type implements it by handing out rational
//!   pieces ([`Piece::rational`]), and every query below then works for it unchanged.
//! - [`CurveGeometry`]: the queries themselves, as default methods, implemented for
//!   every [`ParamCurve`] (`use knotwork::geometry::CurveGeometry;`).
//!
//! Conventions (see `DESIGN.md`): derivatives are vectors; every approximate
//! operation takes an explicit, absolute tolerance `tol` in the curve's units (or in
//! arc length) and says what it guarantees; every kernel cites its source.
//!
//! ```
//! use knotwork::{Bezier, ParamRange};
//! use knotwork::geometry::CurveGeometry;
//! // The parabola y = x^2 for x in [-1, 1] as a quadratic Bezier curve.
//! let parabola = Bezier::new(vec![-1.0, 1.0, 0.0, -1.0, 1.0, 1.0], 2)?;
//! // Curvature at the vertex of y = a x^2 is 2a.
//! let k = parabola.curvature(&[0.5])?;
//! assert!((k[0] - 2.0).abs() < 1e-14);
//! // Arc length 2 (sqrt(5)/2 + asinh(2)/4), to 1e-12.
//! let exact = 2.0 * (5f64.sqrt() / 2.0 + 2f64.asinh() / 4.0);
//! let length = parabola.length(ParamRange::Domain, 1e-12)?;
//! assert!((length.value - exact).abs() < 1e-12);
//! // The tangent line y = 0 touches it once, at u = 0.5.
//! let hits = parabola.intersect_line(&[-2.0, 0.0], &[1.0, 0.0], 1e-10)?;
//! assert_eq!(hits.len(), 1);
//! assert!((hits[0].u - 0.5).abs() < 1e-8);
//! # Ok::<(), knotwork::Error>(())
//! ```

mod arclength;
mod bounds;
mod boxtree;
mod closest;
mod contact;
mod flatten;
mod frame;
mod hull;
mod intersect;
mod overlap;
mod piece;
mod roots;
mod solve;

use std::ops::Range;

use crate::error::{Error, Result};
use crate::options::ParamRange;
use crate::{BSpline, Bezier};

pub use arclength::ArcLength;
pub use closest::ClosestPoint;
pub use flatten::Polyline;
pub use hull::convex_hull_2d;
pub use intersect::{CurveIntersection, LineIntersection, PlaneIntersection};
pub use overlap::Overlap;
pub use piece::Piece;
pub use solve::Root;

/// What a curve type provides so that every geometric query works on it.
///
/// Implemented for [`BSpline`] and [`Bezier`]; a NURBS type implements it with
/// rational pieces.
pub trait ParamCurve {
    /// The dimension of the points.
    fn dim(&self) -> usize;

    /// The parameter domain `[a, b]`.
    fn domain(&self) -> (f64, f64);

    /// The point and its derivatives up to `nu` at every `u` of the domain, into
    /// `out` laid out `(nu + 1, us.len(), dim)`: `out[k]` holds the `k`-th
    /// derivative vectors.
    fn eval_derivatives(&self, us: &[f64], nu: usize, out: &mut [f64]) -> Result<()>;

    /// The curve as Bezier pieces (polynomial or rational) in parameter order, covering
    /// the domain without gaps: piece `i` is the curve on `[start_i, end_i]` with
    /// `end_i = start_{i+1}`.
    fn pieces(&self) -> Result<Vec<Piece>>;

    /// The control points, flat row-major (`dim` per point).
    fn control_polygon(&self) -> &[f64];

    /// The control points whose convex hull holds the curve's piece at `u` (the notes'
    /// strong convex hull property); all of them by default.
    fn span_control(&self, u: f64) -> Result<Range<usize>> {
        check_in_domain("u", u, ParamCurve::domain(self))?;
        Ok(0..self.control_polygon().len() / ParamCurve::dim(self))
    }

    /// Whether the curve is closed (periodic): its end joins its start.
    fn is_closed(&self) -> bool {
        false
    }
}

impl ParamCurve for BSpline {
    fn dim(&self) -> usize {
        BSpline::dim(self)
    }

    fn domain(&self) -> (f64, f64) {
        BSpline::domain(self)
    }

    fn eval_derivatives(&self, us: &[f64], nu: usize, out: &mut [f64]) -> Result<()> {
        // The geometric queries take no `extrapolate`.
        self.derivatives_into(us, nu, out, crate::Extrapolate::No)
            .map_err(Error::without_extrapolation)
    }

    /// The Bezier segments of [`BSpline::to_beziers`] (The NURBS Book, A5.6).
    fn pieces(&self) -> Result<Vec<Piece>> {
        Ok(self
            .to_beziers()?
            .iter()
            .map(crate::bspline::BezierSegment::to_piece)
            .collect())
    }

    fn control_polygon(&self) -> &[f64] {
        self.control_points()
    }

    /// The span `[t_i, t_{i+1})` holding `u` uses `P_{i-p} ..= P_i` (the notes' strong
    /// convex hull; The NURBS Book, P3.5 p. 83). A closed curve wraps `u`.
    fn span_control(&self, u: f64) -> Result<Range<usize>> {
        let (a, b) = BSpline::domain(self);
        let u = if self.is_periodic() && u.is_finite() {
            let w = a + (u - a).rem_euclid(b - a);
            if w > b {
                b
            } else {
                w
            }
        } else {
            u
        };
        check_in_domain("u", u, (a, b))?;
        let p = self.degree();
        let span = self.knots().span(u, p)?;
        Ok(span - p..span + 1)
    }

    fn is_closed(&self) -> bool {
        self.is_periodic()
    }
}

impl ParamCurve for Bezier {
    fn dim(&self) -> usize {
        Bezier::dim(self)
    }

    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }

    /// The `k`-th derivative is the `k`-th hodograph, evaluated by de Casteljau
    /// (Farin, *Curves and Surfaces for CAGD*, 5th ed., 4.3 and 5.3).
    fn eval_derivatives(&self, us: &[f64], nu: usize, out: &mut [f64]) -> Result<()> {
        self.derivatives_into(us, nu, out, crate::Extrapolate::No)
    }

    fn pieces(&self) -> Result<Vec<Piece>> {
        Ok(vec![self.to_piece()])
    }

    fn control_polygon(&self) -> &[f64] {
        self.control_points()
    }
}

/// The geometric queries, for every [`ParamCurve`].
///
/// Parameters `u` must lie in the domain (a closed curve's too); an out-of-domain
/// `u` is a [`Error::OutOfDomain`]. Where a quantity is undefined (zero speed, zero
/// curvature for the principal normal), the query fails with a
/// [`ErrorKind::Parameter`] error naming `u` and the value, rather than returning NaN.
pub trait CurveGeometry: ParamCurve {
    /// Unit tangents `T = C'(u) / |C'(u)|` at every `u`, `(us.len(), dim)` flat.
    /// Fails where the speed `|C'(u)|` vanishes (the threshold is given at
    /// [`CurveGeometry::curvature`]).
    fn tangent(&self, us: &[f64]) -> Result<Vec<f64>> {
        frame::tangent(self, us)
    }

    /// Unit normals, `(us.len(), dim)` flat. In 2-D the left normal (the tangent turned
    /// by +90 degrees, defined wherever the speed is not zero), so that
    /// `C'' . N = kappa |C'|^2` with the signed curvature of [`CurveGeometry::curvature`].
    /// In 3-D and above the principal normal `N = (C'' - (C'' . T) T) / |...|`,
    /// undefined (an error) where the curvature vanishes. 1-D curves have none.
    fn normal(&self, us: &[f64]) -> Result<Vec<f64>> {
        frame::normal(self, us)
    }

    /// Binormals `B = T x N` of a 3-D curve, `(us.len(), 3)` flat; undefined where the
    /// curvature vanishes.
    fn binormal(&self, us: &[f64]) -> Result<Vec<f64>> {
        frame::binormal(self, us)
    }

    /// Curvature `kappa = |C' x C''| / |C'|^3` (do Carmo, *Differential Geometry of
    /// Curves and Surfaces*, 1-5, ex. 12), in 2-D signed: `(x' y'' - y' x'') / |C'|^3`,
    /// positive where the curve turns left. In `n`-D `|C''_perp| / |C'|^2`.
    ///
    /// The speed counts as zero (an error) where `|C'(u)| <= 1e-12 L / (b - a)` with `L`
    /// the diagonal of the control points' bounding box and `[a, b]` the domain.
    fn curvature(&self, us: &[f64]) -> Result<Vec<f64>> {
        frame::curvature(self, us)
    }

    /// Torsion `tau = (C' x C'') . C''' / |C' x C''|^2` of a 3-D curve (do Carmo 1-6,
    /// ex. 12), undefined where the curvature vanishes.
    fn torsion(&self, us: &[f64]) -> Result<Vec<f64>> {
        frame::torsion(self, us)
    }

    /// Arc length over `range` ([`ParamRange::Domain`]: the whole domain) with absolute
    /// accuracy `tol`: see [`ArcLength`].
    fn length(&self, range: ParamRange, tol: f64) -> Result<ArcLength> {
        arclength::length(self, range.bounds(), tol)
    }

    /// The parameters at arc lengths `s` from the domain start: `|L(a, u) - s| <= tol`
    /// up to the quadrature's own estimate (see [`CurveGeometry::length`]).
    fn param_at_length(&self, s: &[f64], tol: f64) -> Result<Vec<f64>> {
        arclength::param_at_length(self, s, tol)
    }

    /// `n >= 2` parameters at equal arc-length steps from the start to the end.
    fn sample_equal_length(&self, n: usize, tol: f64) -> Result<Vec<f64>> {
        arclength::sample_equal_length(self, n, tol)
    }

    /// The closest point of the curve to every query point (flat, `dim` per point),
    /// the Newton iteration stopping once the point moves by at most `tol`: see
    /// [`ClosestPoint`].
    fn closest_points(&self, points: &[f64], tol: f64) -> Result<ClosestPoint> {
        closest::closest_points(self, points, tol)
    }

    /// The tight axis-aligned bounding box `(min, max)` of the curve (not of its
    /// control points).
    fn bounding_box(&self) -> Result<(Vec<f64>, Vec<f64>)> {
        bounds::bounding_box(self)
    }

    /// The convex hull of the control points of a 2-D curve: indices into the control
    /// points, counter-clockwise from the lowest-leftmost.
    fn control_hull(&self) -> Result<Vec<usize>> {
        hull::control_hull(self)
    }

    /// The convex hull of the control points of the span holding `u` (the notes' strong
    /// convex hull: on `[t_i, t_{i+1})` the curve lies in the hull of `P_{i-p} .. P_i`),
    /// as indices into the control points, counter-clockwise (2-D).
    fn span_hull(&self, u: f64) -> Result<Vec<usize>> {
        hull::span_hull(self, u)
    }

    /// A polyline whose every chord deviates from its stretch of the curve by at most
    /// `tol`: see [`Polyline`].
    fn flatten(&self, tol: f64) -> Result<Polyline> {
        flatten::flatten(self, tol)
    }

    /// The intersections with `other` (same dimension, 2 or more): see
    /// [`CurveIntersection`].
    fn intersect<O: ParamCurve + ?Sized>(
        &self,
        other: &O,
        tol: f64,
    ) -> Result<Vec<CurveIntersection>>
    where
        Self: Sized,
    {
        intersect::intersect(self, other, tol)
    }

    /// The intersections with another curve of the same dimension: the isolated
    /// points, and the stretches along which the curves coincide within `tol`, each
    /// by its ends on both curves (no point lies on a stretch). [`intersect`] is the
    /// points alone, and refuses curves that share a stretch.
    ///
    /// [`intersect`]: CurveGeometry::intersect
    fn intersections<O: ParamCurve + ?Sized>(
        &self,
        other: &O,
        tol: f64,
    ) -> Result<(Vec<CurveIntersection>, Vec<Overlap>)>
    where
        Self: Sized,
    {
        intersect::intersections(self, other, tol)
    }

    /// The self-intersections of a 2-D curve, `u < v`.
    fn self_intersections(&self, tol: f64) -> Result<Vec<CurveIntersection>> {
        intersect::self_intersections(self, tol)
    }

    /// The intersections of a 2-D curve with the line `point + t direction`.
    fn intersect_line(
        &self,
        point: &[f64],
        direction: &[f64],
        tol: f64,
    ) -> Result<Vec<LineIntersection>> {
        intersect::intersect_line(self, point, direction, tol)
    }

    /// The intersections of a 3-D curve with the plane through `point` normal to
    /// `normal`.
    fn intersect_plane(
        &self,
        point: &[f64],
        normal: &[f64],
        tol: f64,
    ) -> Result<Vec<PlaneIntersection>> {
        intersect::intersect_plane(self, point, normal, tol)
    }
}

impl<C: ParamCurve + ?Sized> CurveGeometry for C {}

/// Checks an accuracy argument: positive and finite.
pub(crate) fn check_tol(argument: &'static str, tol: f64) -> Result<()> {
    if tol.is_finite() && tol > 0.0 {
        Ok(())
    } else {
        Err(Error::NotPositive {
            argument,
            value: tol,
            zero_allowed: false,
        })
    }
}

/// Checks that `u` is finite and lies in `[a, b]`.
pub(crate) fn check_in_domain(argument: &'static str, u: f64, (a, b): (f64, f64)) -> Result<()> {
    crate::knots::check_in(argument, u, a, b)
}

/// Checks that a curve has the dimension an operation needs.
pub(crate) fn check_dim(
    operation: &'static str,
    dim: usize,
    allowed: &'static [usize],
) -> Result<()> {
    if allowed.contains(&dim) {
        Ok(())
    } else {
        Err(Error::DimensionNot {
            argument: "curve",
            allowed,
            got: dim,
            purpose: operation,
        })
    }
}

/// The diagonal of the bounding box of flat points: the curve's length scale
/// (without overflow, see [`norm`]).
pub(crate) fn extent(points: &[f64], dim: usize) -> f64 {
    let mut side = vec![0.0; dim];
    for (c, s) in side.iter_mut().enumerate() {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in points.chunks_exact(dim) {
            lo = lo.min(p[c]);
            hi = hi.max(p[c]);
        }
        *s = hi - lo;
    }
    norm(&side)
}

/// The largest magnitude of a coordinate: what the rounding of points on the curve
/// is proportional to.
pub(crate) fn magnitude(points: &[f64]) -> f64 {
    points.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The Euclidean norm, without overflow or underflow: the plain sum of squares where
/// it is a normal number (every ordinary input, bit for bit as before), else the sum
/// of squares of the components divided by the largest one, times that one (as
/// LAPACK's `dnrm2` scales), so that coordinates near `1e300` or `1e-300` give their
/// true length instead of `inf` or `0`. NaN stays NaN.
#[inline]
pub(crate) fn norm(a: &[f64]) -> f64 {
    let s = dot(a, a);
    if s.is_finite() && s >= f64::MIN_POSITIVE {
        return s.sqrt();
    }
    scaled_norm(a.iter().copied())
}

/// `|a - b|`, without overflow or underflow (see [`norm`]).
#[inline]
pub(crate) fn dist(a: &[f64], b: &[f64]) -> f64 {
    let s: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    if s.is_finite() && s >= f64::MIN_POSITIVE {
        return s.sqrt();
    }
    scaled_norm(a.iter().zip(b).map(|(x, y)| x - y))
}

/// The norm of the components by scaling with the largest (see [`norm`]).
fn scaled_norm(v: impl Iterator<Item = f64> + Clone) -> f64 {
    let m = v.clone().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || m.is_infinite() {
        // All zero, or a component already infinite; NaN components propagate below.
        return if v.clone().any(f64::is_nan) {
            f64::NAN
        } else {
            m
        };
    }
    m * v.map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}
