//! The constructions a rational curve is taught by: the rational basis functions
//! `R_{i,p}` and the rational de Boor net (The NURBS Book, eq. (4.2) and sec. 4.2).

use super::Nurbs;
use crate::basis::{check_len, dense_into};
use crate::error::Result;

/// The rational de Boor net at one parameter: de Boor's algorithm run on the
/// homogeneous control points `(w_i P_i, w_i)` (the polynomial curve `C^w` of
/// The NURBS Book, eq. (4.5)), each level also projected by `H(x, w) = x / w`.
///
/// The projected levels are the rational construction seen in the curve's space: the
/// last one is the point `C(u)`. Each homogeneous point is a convex combination of the
/// level above (positive weights stay positive), so every projection is defined.
#[derive(Debug, Clone, PartialEq)]
pub struct RationalDeBoorNet {
    /// The span `[knots[span], knots[span + 1])` that holds `u`.
    pub span: usize,
    /// The parameter, after wrapping for a closed curve.
    pub u: f64,
    /// Level `r` holds `degree + 1 - r` Cartesian points (`dim` each, flat row-major):
    /// the homogeneous level projected.
    pub levels: Vec<Vec<f64>>,
    /// Level `r` holds `degree + 1 - r` homogeneous points `(w x, w)` (`dim + 1` each,
    /// flat row-major): de Boor's levels of `C^w`.
    pub homogeneous: Vec<Vec<f64>>,
}

impl Nurbs {
    /// Every level of the rational de Boor construction at `u` (in the domain; a closed
    /// curve wraps `u`): [`crate::BSpline::de_boor`] on the homogeneous curve, each
    /// point then projected (The NURBS Book, sec. 4.2: the rational curve is the
    /// projection of the polynomial one, and the projection commutes with de Boor's
    /// convex combinations of homogeneous points).
    ///
    /// ```
    /// use knotwork::nurbs::Nurbs;
    /// use knotwork::KnotVector;
    /// // A quarter of the unit circle (The NURBS Book, Ex. 7.1 style).
    /// let knots = KnotVector::new(vec![0., 0., 0., 1., 1., 1.])?;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let c = Nurbs::new(knots, vec![1., 0., 1., 1., 0., 1.], 2, vec![1., w, 1.], 2)?;
    /// let net = c.de_boor(0.5)?;
    /// assert_eq!(net.levels.len(), 3);
    /// assert_eq!(net.homogeneous[0], vec![1., 0., 1., w, w, w, 0., 1., 1.]);
    /// let p = c.point(0.5)?;
    /// assert!((net.levels[2][0] - p[0]).abs() < 1e-15 && (net.levels[2][1] - p[1]).abs() < 1e-15);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn de_boor(&self, u: f64) -> Result<RationalDeBoorNet> {
        let net = self.homog.de_boor(u)?;
        let d = self.dim();
        let levels = net.levels.iter().map(|level| project(level, d)).collect();
        Ok(RationalDeBoorNet {
            span: net.span,
            u: net.u,
            levels,
            homogeneous: net.levels,
        })
    }

    /// The rational basis functions `R_{i,p}(u) = N_{i,p}(u) w_i / sum_j N_{j,p}(u) w_j`
    /// (The NURBS Book, eq. (4.2)), the dense matrix `(us.len(), n_control)` row-major
    /// into `out`, so that `C(u) = sum_i R_{i,p}(u) P_i`.
    ///
    /// `u` may lie anywhere in the knot range `[t_0, t_m]`, as for
    /// [`crate::basis::dense_into`] (not wrapped for a closed curve: the functions of the
    /// stored control points). In the domain the `R_{i,p}` are non-negative and sum to
    /// one; outside it, where every `N_{j,p}(u)` vanishes (the ends of an unclamped knot
    /// range), the row is zero by the notes' convention `0/0 = 0`. On error `out` is
    /// untouched.
    ///
    /// ```
    /// use knotwork::nurbs::Nurbs;
    /// use knotwork::KnotVector;
    /// let knots = KnotVector::new(vec![0., 0., 0., 1., 1., 1.])?;
    /// let c = Nurbs::new(knots, vec![1., 0., 1., 1., 0., 1.], 2, vec![1., 2., 1.], 2)?;
    /// let mut r = vec![0.0; 3];
    /// c.rational_basis_into(&[0.5], &mut r)?;
    /// // N = (1/4, 1/2, 1/4), w N = (1/4, 1, 1/4), sum 3/2.
    /// assert_eq!(r, vec![1. / 6., 2. / 3., 1. / 6.]);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn rational_basis_into(&self, us: &[f64], out: &mut [f64]) -> Result<()> {
        let n = self.n_control();
        check_len("out", out.len(), us.len() * n)?;
        let mut dense =
            crate::validate::zeros("u", us.len(), "rational basis values", us.len() * n)?;
        dense_into(self.knots(), self.degree(), us, &mut dense)?;
        for (row, o) in dense.chunks_exact_mut(n).zip(out.chunks_exact_mut(n)) {
            weigh_row(row, &self.weights, o);
        }
        Ok(())
    }
}

/// `out_i = N_i w_i / sum_j N_j w_j`, or zeros where every `N_j` vanishes.
fn weigh_row(basis: &mut [f64], weights: &[f64], out: &mut [f64]) {
    let mut total = 0.0;
    for (b, w) in basis.iter_mut().zip(weights) {
        *b *= w;
        total += *b;
    }
    for (o, b) in out.iter_mut().zip(basis.iter()) {
        *o = if total > 0.0 { b / total } else { 0.0 };
    }
}

/// Homogeneous points `(w x, w)` (`dim + 1` each) projected to `x` (`dim` each).
fn project(homogeneous: &[f64], dim: usize) -> Vec<f64> {
    homogeneous
        .chunks_exact(dim + 1)
        .flat_map(|p| p[..dim].iter().map(move |x| x / p[dim]))
        .collect()
}
