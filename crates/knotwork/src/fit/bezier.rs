//! Least-squares Bezier curves.

use super::lsq::{solve_least_squares, Ends};
use super::{check_data, check_weights, open_parameters, Parameters};
use crate::error::{Error, Result};
use crate::knots::KnotVector;
use crate::Bezier;

/// Options of [`fit_bezier`].
#[derive(Debug, Clone, PartialEq)]
pub struct BezierFit {
    /// The parameters of the points (default: chord length), mapped affinely onto the
    /// Bezier domain `[0, 1]`.
    pub parameters: Parameters,
    /// One non-negative weight per point (default: all 1).
    pub weights: Option<Vec<f64>>,
    /// Interpolate the first and the last point (default: `true`).
    pub fix_ends: bool,
}

impl Default for BezierFit {
    fn default() -> Self {
        BezierFit {
            parameters: Parameters::default(),
            weights: None,
            fix_ends: true,
        }
    }
}

/// The Bezier curve of degree `degree` minimising `sum_k w_k |Q_k - P(u_k)|^2`.
///
/// A Bezier curve is a B-spline on the knots `0 (n+1 times), 1 (n+1 times)`, so this is
/// [`super::least_squares`] with a single span: the design matrix holds the Bernstein
/// polynomials `B_{n,i}(u_k)` (computed by A2.2 on those knots) and is reduced by Givens
/// QR, `O(m n^2)` for `m` points, without forming the notoriously ill-conditioned
/// normal equations of the Bernstein basis.
///
/// ```
/// use knotwork::fit::{fit_bezier, BezierFit};
/// use knotwork::Extrapolate;
/// // Points on a quadratic Bezier curve are fitted exactly by degree 2.
/// let b = knotwork::Bezier::new(vec![0., 0., 1., 2., 3., 0.], 2).unwrap();
/// let u: Vec<f64> = (0..20).map(|k| k as f64 / 19.0).collect();
/// let mut pts = vec![0.0; 40];
/// b.evaluate_into(&u, &mut pts, Extrapolate::No).unwrap();
/// let opts = BezierFit { parameters: knotwork::fit::Parameters::Given(u), ..Default::default() };
/// let f = fit_bezier(&pts, 2, 2, &opts).unwrap();
/// assert!((f.control_points()[3] - 2.0).abs() < 1e-13);
/// ```
pub fn fit_bezier(
    points: &[f64],
    dim: usize,
    degree: usize,
    options: &BezierFit,
) -> Result<Bezier> {
    let m = check_data(points, dim)?;
    let p = degree;
    if m < p + 1 {
        return Err(Error::TooFewForDegree {
            degree: p,
            min: p + 1,
            got: m,
            what: "a Bezier curve",
            noun: "points",
        });
    }
    if options.fix_ends && p == 0 {
        return Err(Error::DegreeTooLow {
            argument: "degree",
            degree: 0,
            min: 1,
            purpose: "to fix the ends (a degree-0 curve is one point)",
        });
    }
    if let Some(w) = &options.weights {
        check_weights(w, m)?;
    }
    let mut u = if m == 1 {
        vec![0.0]
    } else {
        open_parameters(points, dim, m, &options.parameters, false)?
    };
    if m > 1 {
        let (a, b) = (u[0], u[m - 1]);
        for v in u.iter_mut() {
            *v = (*v - a) / (b - a);
        }
        u[0] = 0.0;
        u[m - 1] = 1.0;
    }
    let mut t = vec![0.0; p + 1];
    t.extend(std::iter::repeat_n(1.0, p + 1));
    let kv = KnotVector::new(t)?;
    let ends = Ends {
        fix: options.fix_ends,
        ..Default::default()
    };
    let curve = solve_least_squares(points, dim, &u, options.weights.as_deref(), &kv, p, &ends)?;
    Bezier::new(curve.control_points().to_vec(), dim)
}
