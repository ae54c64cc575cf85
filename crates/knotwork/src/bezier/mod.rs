//! Bezier curves: Bernstein form evaluated by de Casteljau's algorithm.
//!
//! `P(u) = sum_i B_{n,i}(u) p_i` with `B_{n,i}(u) = C(n,i) u^i (1-u)^(n-i)` on
//! `[0, 1]` (the notes, section 1). De Casteljau's algorithm divides every segment of
//! the control polygon in the ratio `u : 1 - u` until one point is left; it uses only
//! convex combinations, so it stays accurate and finite at any degree (no `n!`),
//! at `O(n^2)` per point, four points in step ([`fast`]) (Farin, *Curves and Surfaces for CAGD*, 5th ed., 4.1).

mod degree;
mod fast;
pub(crate) mod piece;

pub(crate) use fast::ipow;
pub use piece::BezierPiece;
pub(crate) use piece::Work as PieceWork;

use crate::bspline::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;
use crate::options::Extrapolate;
use crate::points::check_points;

/// A Bezier curve of any degree and dimension on `[0, 1]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Bezier {
    control: Vec<f64>,
    dim: usize,
}

impl Bezier {
    /// A Bezier curve from `n + 1` control points of dimension `dim`, flat row-major.
    ///
    /// ```
    /// use knotwork::Bezier;
    /// let b = Bezier::new(vec![0.0, 0.0, 1.0, 2.0, 2.0, 0.0], 2).unwrap();
    /// assert_eq!(b.degree(), 2);
    /// assert_eq!(b.point(0.5).unwrap(), vec![1.0, 1.0]);
    /// ```
    pub fn new(control: Vec<f64>, dim: usize) -> Result<Self> {
        let n = check_points("control_points", &control, dim)?;
        crate::validate::max_degree("control_points", n, n - 1)?;
        Ok(Bezier { control, dim })
    }

    /// The degree `n` (one less than the number of control points).
    pub fn degree(&self) -> usize {
        self.n_control() - 1
    }

    /// The number of control points.
    pub fn n_control(&self) -> usize {
        self.control.len() / self.dim
    }

    /// The dimension of the points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The control points, flat row-major.
    pub fn control_points(&self) -> &[f64] {
        &self.control
    }

    /// The point at `u`.
    pub fn point(&self, u: f64) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.dim];
        self.evaluate_into(&[u], &mut out, Extrapolate::No)?;
        Ok(out)
    }

    /// Evaluates at every `u` into `out` (`us.len() * dim`, row-major) by de Casteljau's
    /// algorithm, for every degree and batch ([`fast`]: one parameter, one answer). `u`
    /// must lie in `[0, 1]` unless `ex` is [`Extrapolate::Yes`] (the polynomial continues outside).
    pub fn evaluate_into(&self, us: &[f64], out: &mut [f64], ex: Extrapolate) -> Result<()> {
        check_parameters(us, ex).map_err(Error::offering_extrapolation)?;
        crate::basis::check_len("out", out.len(), us.len() * self.dim)?;
        crate::bspline::for_chunks(us, out, self.dim, |u, o| self.de_casteljau_into(u, o));
        Ok(())
    }

    /// Points and derivatives up to `nu` at every `u` into `out`, laid out
    /// `(nu + 1, us.len(), dim)`: derivative `k` is the `k`-th hodograph's value
    /// ([`Self::derivative`]), bit for bit, or `±inf` where it overflows `f64`
    /// (docs/accuracy.md, "Overflow"). `u` must lie in `[0, 1]` unless `extrapolate`.
    /// On error `out` is untouched.
    pub fn derivatives_into(
        &self,
        us: &[f64],
        nu: usize,
        out: &mut [f64],
        extrapolate: Extrapolate,
    ) -> Result<()> {
        check_parameters(us, extrapolate).map_err(Error::offering_extrapolation)?;
        let (m, d) = (us.len(), self.dim);
        crate::basis::check_len("out", out.len(), (nu + 1) * m * d)?;
        if m == 0 {
            return Ok(());
        }
        // Orders past the degree are zero.
        let top = nu.min(self.degree());
        out[(top + 1) * m * d..].fill(0.0);
        let mut hodograph = self.clone();
        for (k, slab) in out.chunks_exact_mut(m * d).take(top + 1).enumerate() {
            let h = &hodograph;
            crate::bspline::for_chunks(us, slab, d, |u, o| self.derivative_chunk(h, k, u, o));
            hodograph = hodograph.hodograph();
        }
        Ok(())
    }

    /// Every level of de Casteljau's construction at `u`: level 0 is the control
    /// polygon, level `n` the single point `P(u)` (the notes draw these at
    /// `u = 0.25, 0.5, 0.75`). `u` must lie in `[0, 1]` unless `extrapolate`.
    pub fn de_casteljau(&self, u: f64, extrapolate: Extrapolate) -> Result<Vec<Vec<f64>>> {
        check_parameters(&[u], extrapolate).map_err(Error::offering_extrapolation)?;
        let d = self.dim;
        let mut levels = vec![self.control.clone()];
        for level in 1..self.n_control() {
            let prev = &levels[level - 1];
            let mut next = vec![0.0; prev.len() - d];
            for (i, o) in next.chunks_exact_mut(d).enumerate() {
                fast::step_into(&prev[i * d..][..d], &prev[(i + 1) * d..][..d], u, o);
            }
            levels.push(next);
        }
        Ok(levels)
    }

    /// Splits at `u` into the curves on `[0, u]` and `[u, 1]`, each reparametrised to
    /// `[0, 1]`: their control points are the first and the last points of the levels
    /// of de Casteljau's construction.
    pub fn split(&self, u: f64) -> Result<(Bezier, Bezier)> {
        check_parameters(&[u], Extrapolate::No)?;
        let levels = self.de_casteljau(u, Extrapolate::No)?;
        let d = self.dim;
        let mut left = Vec::with_capacity(self.control.len());
        let mut right = Vec::with_capacity(self.control.len());
        for level in &levels {
            left.extend_from_slice(&level[..d]);
        }
        for level in levels.iter().rev() {
            right.extend_from_slice(&level[level.len() - d..]);
        }
        Ok((
            Bezier {
                control: left,
                dim: d,
            },
            Bezier {
                control: right,
                dim: d,
            },
        ))
    }

    /// The hodograph: the derivative `P'(u) = n sum_i B_{n-1,i}(u) (p_{i+1} - p_i)`,
    /// a Bezier curve of degree `n - 1` (a degree-0 curve's derivative is the zero
    /// curve of degree 0). `nu` applies it repeatedly.
    ///
    /// Fails ([`Error::Unrepresentable`], a control-point error) where a control point
    /// of the derivative is beyond float64 (coordinates near `±f64::MAX`, whose
    /// differences `p_{i+1} - p_i` overflow): `n (p_{i+1} - p_i)` is then the exact
    /// coefficient's rounding only if it fits, and `|p_{i+1} - p_i| > f64::MAX` means it
    /// does not (`n >= 1`), so no finite curve is right. `derivatives_into` evaluates
    /// such derivatives at parameters without building the curve.
    pub fn derivative(&self, nu: usize) -> Result<Bezier> {
        let curve = self.hodograph_of_order(nu);
        if let Some(&value) = curve.control.iter().find(|v| !v.is_finite()) {
            return Err(Error::Unrepresentable {
                argument: "control_points",
                what: "must give a derivative whose control points fit float64",
                value,
                kind: ErrorKind::ControlPoint,
            });
        }
        Ok(curve)
    }

    /// The `nu`-th hodograph as float64 holds it (`±inf` where it overflows).
    fn hodograph_of_order(&self, nu: usize) -> Bezier {
        let mut curve = self.clone();
        // Past degree + 1 steps the curve is the zero point of degree 0, which stays itself.
        for _ in 0..nu.min(self.degree() + 1) {
            curve = curve.hodograph();
        }
        curve
    }

    fn hodograph(&self) -> Bezier {
        let d = self.dim;
        let n = self.degree();
        if n == 0 {
            return Bezier {
                control: vec![0.0; d],
                dim: d,
            };
        }
        let control = (0..n * d)
            .map(|k| n as f64 * (self.control[k + d] - self.control[k]))
            .collect();
        Bezier { control, dim: d }
    }

    /// The same curve traversed backwards: the control points in reverse order
    /// (the notes: reversing the points gives the same curve).
    pub fn reversed(&self) -> Bezier {
        let control = crate::bspline::reversed_points(&self.control, self.dim);
        Bezier {
            control,
            dim: self.dim,
        }
    }

    /// The curve under the affine map `x -> A x + offset` (`A` is `out_dim x dim`,
    /// row-major), applied to the control points (affine invariance).
    pub fn transformed(&self, matrix: &[f64], out_dim: usize, offset: &[f64]) -> Result<Bezier> {
        let control =
            crate::bspline::affine_points(&self.control, self.dim, matrix, out_dim, offset)?;
        Ok(Bezier {
            control,
            dim: out_dim,
        })
    }

    /// The curve as the one Bezier piece on `[0, 1]` (weights 1).
    pub fn to_piece(&self) -> BezierPiece {
        BezierPiece::polynomial(0.0, 1.0, &self.control, self.dim)
    }

    /// The same curve as a clamped B-spline on knots `0 (n+1 times), 1 (n+1 times)`:
    /// the notes' "Bezier curves are a special case of B-splines".
    pub fn to_bspline(&self) -> BSpline {
        let n = self.n_control();
        let mut knots = vec![0.0; n];
        knots.extend(std::iter::repeat_n(1.0, n));
        let kv = KnotVector::new(knots).expect("0..0, 1..1 is a valid knot vector");
        BSpline::new(kv, self.control.clone(), self.dim, self.degree())
            .expect("a Bezier curve's knots fit its control points")
    }
}

/// Checks that every parameter is finite, and in `[0, 1]` unless extrapolating.
fn check_parameters(us: &[f64], extrapolate: Extrapolate) -> Result<()> {
    if extrapolate.is_yes() {
        crate::basis::check_finite(us)
    } else {
        crate::basis::check_params(us, 0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_closed_form() {
        // P(u) = (1-u)^2 p0 + 2u(1-u) p1 + u^2 p2 (the notes' explicit quadratic).
        let b = Bezier::new(vec![0.0, 0.0, 1.0, 2.0, 3.0, 0.0], 2).unwrap();
        let u = 0.25;
        let expect_x = 2.0 * u * (1.0 - u) * 1.0 + u * u * 3.0;
        let expect_y = 2.0 * u * (1.0 - u) * 2.0;
        let p = b.point(u).unwrap();
        assert!((p[0] - expect_x).abs() < 1e-15 && (p[1] - expect_y).abs() < 1e-15);
    }

    #[test]
    fn split_halves_meet() {
        let b = Bezier::new(vec![0.0, 1.0, 3.0, 2.0], 1).unwrap();
        let (l, r) = b.split(0.25).unwrap();
        assert_eq!(l.point(1.0).unwrap(), r.point(0.0).unwrap());
        assert_eq!(l.point(1.0).unwrap(), b.point(0.25).unwrap());
    }

    #[test]
    fn hodograph_of_cubic() {
        // End tangent n (P1 - P0) (the notes print P1 - P0: erratum of length).
        let b = Bezier::new(vec![0.0, 0.0, 1.0, 1.0, 2.0, 1.0, 3.0, 0.0], 2).unwrap();
        assert_eq!(b.derivative(1).unwrap().point(0.0).unwrap(), vec![3.0, 3.0]);
        assert_eq!(b.derivative(4).unwrap().control_points(), &[0.0, 0.0]);
    }
}
