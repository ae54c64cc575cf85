//! B-spline curves `P(u) = sum_i N_{i,p}(u) p_i` (the notes' section 2).
//!
//! - `eval`: points and derivatives at many parameters (de Boor by basis functions);
//! - `derivative`: the derivative curve and the reversed curve;
//! - `insert`, `remove`: knot insertion, refinement and removal; `insert_periodic`:
//!   FITPACK's insertion on a curve with periodic knots that is not closed;
//! - `decompose`: Bezier segments and back; `degree`: elevation and reduction;
//! - `edit`: split, subcurve, join, reparametrisation, affine maps;
//! - `periodic`: how closed curves take part in all of these; `close`: an open curve
//!   whose ends meet, closed;
//! - `integrate`: antiderivatives and definite integrals.

mod close;
mod decompose;
mod degree;
mod derivative;
mod edit;
mod eval;
mod fast;
mod insert;
mod insert_periodic;
mod integrate;
mod periodic;
mod remove;
mod segments;
pub(crate) mod sweep;

use crate::error::{Error, Result};
use crate::knots::KnotVector;
use crate::options::KnotDomain;
use crate::points::check_points;

pub(crate) use decompose::distance;
pub use decompose::BezierSegment;
pub(crate) use derivative::reversed_points;
pub(crate) use edit::affine_points;
pub(crate) use eval::for_chunks;
pub use eval::{DeBoorNet, PARALLEL_MIN};
pub(crate) use remove::remove_greedily;
pub use remove::Removal;

/// A B-spline curve of degree `degree` in dimension `dim`: validated knots, control
/// points (flat, row-major) and, for closed curves, a periodic flag.
#[derive(Debug, Clone, PartialEq)]
pub struct BSpline {
    knots: KnotVector,
    control: Vec<f64>,
    dim: usize,
    degree: usize,
    periodic: bool,
    /// Kept forms for evaluation (derived data, built on first use: `eval::Forms`).
    forms: eval::Forms,
}

impl BSpline {
    /// A B-spline from knots, control points (flat, row-major, `dim` per point) and a
    /// degree. The knots must number `n_control + degree + 1`, repeat at most
    /// `degree + 1` times and give a non-empty domain `[knots[degree], knots[n_control]]`.
    ///
    /// ```
    /// use knotwork::{BSpline, KnotVector};
    /// // The notes' degree-1 exercise: knots (0,0,1,2,3,3), four points.
    /// let knots = KnotVector::new(vec![0., 0., 1., 2., 3., 3.]).unwrap();
    /// let c = BSpline::new(knots, vec![0., 0., 1., 1., 2., 0., 3., 1.], 2, 1).unwrap();
    /// assert_eq!(c.point(1.5).unwrap(), vec![1.5, 0.5]);
    /// ```
    pub fn new(knots: KnotVector, control: Vec<f64>, dim: usize, degree: usize) -> Result<Self> {
        let n_control = check_points("control_points", &control, dim)?;
        knots.check_for(degree, n_control)?;
        Ok(BSpline {
            knots,
            control,
            dim,
            degree,
            periodic: false,
            forms: Default::default(),
        })
    }

    /// A closed (periodic) B-spline from its full knots and control points. The control
    /// points must wrap, `p_j = p_{j + N}` for `j < degree` with `N = n_control - degree`
    /// distinct points, and the knot
    /// spacing must repeat with period `knots[n_control] - knots[degree]`. Evaluation
    /// wraps any `u` into the domain.
    pub fn new_periodic(
        knots: KnotVector,
        control: Vec<f64>,
        dim: usize,
        degree: usize,
    ) -> Result<Self> {
        let mut curve = BSpline::new(knots, control, dim, degree)?;
        curve.check_periodic()?;
        curve.periodic = true;
        Ok(curve)
    }

    fn check_periodic(&self) -> Result<()> {
        let (p, d) = (self.degree, self.dim);
        let n = self.n_control();
        let period_points = n - p;
        for j in 0..p {
            let (a, b) = (
                &self.control[j * d..][..d],
                &self.control[(j + period_points) * d..][..d],
            );
            if a != b {
                return Err(Error::PointsDoNotWrap {
                    index: j,
                    period: period_points,
                    degree: p,
                    first: a.to_vec(),
                    second: b.to_vec(),
                });
            }
        }
        self.check_knots_wrap()
    }

    /// The knots repeat with the period `knots[n_control] - knots[degree]`:
    /// `t_{i + N} = t_i + P` for `N = n_control - degree` (to rounding).
    pub(crate) fn check_knots_wrap(&self) -> Result<()> {
        let (p, n) = (self.degree, self.n_control());
        let period_points = n - p;
        let t = self.knots.values();
        let (start, end) = (t[p], t[n]);
        let period = end - start;
        let tol = 1e-12 * (t[0].abs() + t[t.len() - 1].abs() + period);
        for i in 0..t.len() - period_points {
            let shift = t[i + period_points] - t[i];
            if (shift - period).abs() > tol {
                return Err(Error::KnotsDoNotWrap {
                    index: i,
                    period_points,
                    degree: p,
                    n_control: n,
                    period,
                    shift,
                });
            }
        }
        Ok(())
    }

    /// The notes' clamped ("open") curve: knots of equation (1.3), on `domain`. It
    /// passes through the first and the last control point.
    ///
    /// ```
    /// use knotwork::{BSpline, KnotDomain};
    /// let c = BSpline::clamped(vec![0., 1., 3., 2.], 1, 2, KnotDomain::Interval(0., 1.))?;
    /// assert_eq!(c.knots().values(), &[0., 0., 0., 0.5, 1., 1., 1.]);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn clamped(
        control: Vec<f64>,
        dim: usize,
        degree: usize,
        domain: KnotDomain,
    ) -> Result<Self> {
        let n = check_points("control_points", &control, dim)?;
        let knots = map_domain(KnotVector::clamped(n, degree)?, degree, domain)?;
        BSpline::new(knots, control, dim, degree)
    }

    /// The notes' periodic uniform ("non-open") curve on knots `0, 1, ..., n + degree`,
    /// on `domain`. It does not pass through its end points.
    pub fn unclamped(
        control: Vec<f64>,
        dim: usize,
        degree: usize,
        domain: KnotDomain,
    ) -> Result<Self> {
        let n = check_points("control_points", &control, dim)?;
        let knots = map_domain(KnotVector::unclamped(n, degree)?, degree, domain)?;
        BSpline::new(knots, control, dim, degree)
    }

    /// The notes' closed periodic curve `P(u) = sum_i N_{0,k}((u - i) mod (n+1)) p_i` on
    /// `[0, n + 1]`, for `n + 1 = points.len() / dim >= degree + 1` points.
    ///
    /// It is stored as an ordinary B-spline on the integer knots `-degree ..= n + 1 + degree`
    /// whose control points are the last `degree` points followed by all of them
    /// (so that `N_{0,k}(u - i)` shifted by whole periods lands on integer knots), and
    /// evaluation wraps `u` modulo `n + 1`.
    pub fn closed(points: Vec<f64>, dim: usize, degree: usize) -> Result<Self> {
        let n_points = check_points("control_points", &points, dim)?;
        let knots = KnotVector::closed(n_points, degree)?;
        let mut control = Vec::with_capacity(points.len() + degree * dim);
        control.extend_from_slice(&points[(n_points - degree) * dim..]);
        control.extend_from_slice(&points);
        BSpline::new_periodic(knots, control, dim, degree)
    }

    /// The knots.
    pub fn knots(&self) -> &KnotVector {
        &self.knots
    }

    /// The control points, flat row-major.
    pub fn control_points(&self) -> &[f64] {
        &self.control
    }

    /// The dimension of the points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The degree `p` (the notes' order `k = p + 1`).
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The number of control points `n + 1`.
    pub fn n_control(&self) -> usize {
        self.control.len() / self.dim
    }

    /// Whether the curve is closed (periodic): evaluation then wraps `u`.
    pub fn is_periodic(&self) -> bool {
        self.periodic
    }

    /// The domain `[knots[degree], knots[n_control]]`.
    pub fn domain(&self) -> (f64, f64) {
        let t = self.knots.values();
        (t[self.degree], t[self.n_control()])
    }
}

fn map_domain(knots: KnotVector, degree: usize, domain: KnotDomain) -> Result<KnotVector> {
    match domain {
        KnotDomain::Interval(a, b) => knots.mapped_to(degree, a, b),
        KnotDomain::Standard => Ok(knots),
    }
}
