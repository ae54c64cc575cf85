//! Parameters for data points and knot vectors for fitting (The NURBS Book, 2nd ed.,
//! sections 9.2.1 and 9.4.1), with the Schoenberg-Whitney checks that make the fitting
//! systems well posed.

use crate::basis::{nonzero_into, BasisScratch};
use crate::error::{Error, ErrorKind, Result};
use crate::knots::{KnotVector, SpanCursor};

/// How parameters `u_k` are assigned to data points `Q_k` (The NURBS Book, 9.2.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Parametrization {
    /// Equally spaced, `u_k = k / m` (eq. (9.3)).
    Uniform,
    /// Chord length, `u_k - u_{k-1} = |Q_k - Q_{k-1}| / d` with `d` the polygon's
    /// length (eqs. (9.4)-(9.5)): the usual choice, close to arc length.
    #[default]
    Chord,
    /// Centripetal, `u_k - u_{k-1} = sqrt|Q_k - Q_{k-1}| / d` (Lee 1989, eq. (9.6)):
    /// better for sharp turns.
    Centripetal,
}

impl Parametrization {
    /// Parses `"uniform"`, `"chord"` or `"centripetal"`.
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "uniform" => Ok(Parametrization::Uniform),
            "chord" => Ok(Parametrization::Chord),
            "centripetal" => Ok(Parametrization::Centripetal),
            other => Err(Error::UnknownParametrization {
                got: other.to_string(),
            }),
        }
    }

    fn step(self, d: f64) -> f64 {
        match self {
            Parametrization::Uniform => 1.0,
            Parametrization::Chord => d,
            Parametrization::Centripetal => d.sqrt(),
        }
    }
}

/// Distance between points `i` and `j` of a flat buffer, without overflow (points
/// near `1e300` have finite chords).
pub(crate) fn distance(points: &[f64], dim: usize, i: usize, j: usize) -> f64 {
    let (a, b) = (&points[i * dim..][..dim], &points[j * dim..][..dim]);
    crate::geometry::dist(a, b)
}

/// Parameters `u_0 = 0 <= u_1 <= ... <= u_m = 1` of the `m + 1` points (flat,
/// `dim` per point) by `method` (The NURBS Book, eqs. (9.3)-(9.6)).
///
/// Consecutive equal points get equal parameters (interpolation rejects them, least
/// squares accepts them). At least two points are needed, not all equal.
///
/// ```
/// use knotwork::fit::{parameters, Parametrization};
/// let u = parameters(&[0., 0., 3., 4., 3., 5.], 2, Parametrization::Chord).unwrap();
/// assert_eq!(u, vec![0.0, 5.0 / 6.0, 1.0]);
/// ```
pub fn parameters(points: &[f64], dim: usize, method: Parametrization) -> Result<Vec<f64>> {
    let n = super::check_data(points, dim)?;
    if n < 2 {
        return Err(Error::TooFew {
            argument: "points",
            min: 2,
            got: n,
            purpose: "to be parametrised",
            kind: ErrorKind::Degree,
        });
    }
    let mut u = Vec::with_capacity(n);
    u.push(0.0);
    let mut acc = 0.0;
    for k in 1..n {
        acc += method.step(distance(points, dim, k - 1, k));
        u.push(acc);
    }
    if acc.is_infinite() {
        // The polygon is longer than f64 holds: accumulate the steps relative to the
        // largest one (the parameters are ratios, so nothing else changes).
        let big = (1..n)
            .map(|k| method.step(distance(points, dim, k - 1, k)))
            .fold(0.0f64, f64::max);
        acc = 0.0;
        for (k, v) in u.iter_mut().enumerate().skip(1) {
            acc += method.step(distance(points, dim, k - 1, k)) / big;
            *v = acc;
        }
    }
    if acc == 0.0 {
        return Err(Error::CoincidentPoints {
            len: n,
            point: points[..dim].to_vec(),
        });
    }
    for v in u.iter_mut() {
        *v /= acc;
    }
    u[n - 1] = 1.0;
    Ok(u)
}

/// Parameters of a closed polygon `Q_0 .. Q_{N-1}` (back to `Q_0`): `N + 1` values
/// `0 = u_0 < ... < u_N = 1`, the last one being where the curve returns to `Q_0`
/// (the period is 1). The same formulas as [`parameters`], with the closing chord.
pub fn closed_parameters(points: &[f64], dim: usize, method: Parametrization) -> Result<Vec<f64>> {
    let n = super::check_data(points, dim)?;
    let mut u = Vec::with_capacity(n + 1);
    u.push(0.0);
    let mut acc = 0.0;
    for k in 1..=n {
        acc += method.step(distance(points, dim, k - 1, k % n));
        u.push(acc);
    }
    if acc == 0.0 {
        return Err(Error::CoincidentPoints {
            len: n,
            point: points[..dim].to_vec(),
        });
    }
    for v in u.iter_mut() {
        *v /= acc;
    }
    u[n] = 1.0;
    Ok(u)
}

/// Knots by averaging (The NURBS Book, eq. (9.8), as in A9.1): for `N = params.len()`
/// control points of degree `p`, both ends repeated `p + 1` times and
/// `u_{j+p} = (1/p) sum_{i=j}^{j+p-1} params_i`, `j = 1 ..= N - p - 1`.
///
/// Each `N_j` is then non-zero at `params_j`
/// (Schoenberg-Whitney), so the collocation matrix is non-singular and totally positive.
/// With end derivatives the end parameters are repeated once per condition before
/// averaging, which gives The NURBS Book's knots of section 9.2.2. Degree 0 takes the
/// midpoints.
///
/// ```
/// use knotwork::fit::averaged_knots;
/// let t = averaged_knots(&[0.0, 0.25, 0.5, 0.75, 1.0], 2);
/// assert_eq!(t, vec![0., 0., 0., 0.375, 0.625, 1., 1., 1.]);
/// ```
pub fn averaged_knots(params: &[f64], degree: usize) -> Vec<f64> {
    let (n, p) = (params.len(), degree);
    let (a, b) = (params[0], params[n - 1]);
    let mut t = Vec::with_capacity(n + p + 1);
    t.extend(std::iter::repeat_n(a, p + 1));
    for j in 1..n.saturating_sub(p) {
        if p == 0 {
            // Degree 0: the midpoints (each parameter alone in its span).
            t.push(0.5 * (params[j - 1] + params[j]));
            continue;
        }
        let s: f64 = params[j..j + p].iter().sum();
        t.push(s / p as f64);
    }
    t.extend(std::iter::repeat_n(b, p + 1));
    t
}

/// Knots at the data: both ends repeated `p + 1` times, the interior parameters as
/// simple knots (the C^(p-1) spline of the classic cubic "complete", "natural" and
/// "clamped" interpolants, The NURBS Book A9.2; scipy's `_augknt`). `N = n + p - 1`
/// control points for `n` parameters.
pub fn data_knots(params: &[f64], degree: usize) -> Vec<f64> {
    let (n, p) = (params.len(), degree);
    let mut t = Vec::with_capacity(n + 2 * p);
    t.extend(std::iter::repeat_n(params[0], p + 1));
    t.extend_from_slice(&params[1..n - 1]);
    t.extend(std::iter::repeat_n(params[n - 1], p + 1));
    t
}

/// The not-a-knot knots (de Boor, *A Practical Guide to Splines*, XIII (12); scipy's
/// `make_interp_spline` default): for odd `p` the interior parameters without the
/// first and last `(p - 1) / 2`; for even `p` the midpoints of consecutive parameters
/// without the first and last `p / 2`. Both ends repeated `p + 1` times.
///
/// ```
/// use knotwork::fit::not_a_knot_knots;
/// let t = not_a_knot_knots(&[0., 1., 2., 3., 4., 5.], 3);
/// assert_eq!(t, vec![0., 0., 0., 0., 2., 3., 5., 5., 5., 5.]);
/// ```
pub fn not_a_knot_knots(params: &[f64], degree: usize) -> Vec<f64> {
    let (n, p) = (params.len(), degree);
    let mut t = Vec::with_capacity(n + p + 1);
    t.extend(std::iter::repeat_n(params[0], p + 1));
    if p % 2 == 1 {
        let k2 = p.div_ceil(2);
        t.extend_from_slice(&params[k2..n - k2]);
    } else {
        let k2 = p / 2;
        for j in k2..n - 1 - k2 {
            t.push(0.5 * (params[j] + params[j + 1]));
        }
    }
    t.extend(std::iter::repeat_n(params[n - 1], p + 1));
    t
}

/// Knots for a least-squares fit with `n_control` control points to the `m`
/// parameters `params`: the `n_control` parameters resampled at equally spaced index
/// positions, `v_i = params(i (m - 1) / (n_control - 1))` (linear interpolation between
/// neighbours), then averaged by eq. (9.8).
///
/// This departs from The NURBS Book's eqs. (9.68)-(9.69) (kept as
/// [`piegl_tiller_knots`]), which shift every knot by about `(p + 1) / 2` parameters
/// towards the start as `n_control` approaches `m`: on 200 uniform parameters their
/// cubic design matrix has condition `5.8e2` at 150 control points and `5.9e18` at 190,
/// where these knots give `4.4` and `5.5`. Here `n_control = m` gives exactly the
/// interpolation knots of eq. (9.8), and for strictly increasing parameters the
/// Schoenberg-Whitney condition holds by construction: the support of `N_j` contains
/// `(v_{j-1}, v_{j+1})`, which holds the data parameter of index `round(j (m-1)/(n-1))`,
/// and those indices increase with `j`.
///
/// ```
/// use knotwork::fit::{averaged_knots, least_squares_knots};
/// let u: Vec<f64> = (0..=10).map(|k| (k as f64 / 10.0).powi(2)).collect();
/// let t = least_squares_knots(&u, 5, 2).unwrap();
/// assert_eq!(t.len(), 8);
/// assert!(t[3] > 0.0 && t[4] > t[3] && t[4] < 1.0);
/// // With as many control points as parameters: the interpolation knots.
/// assert_eq!(least_squares_knots(&u, 11, 3).unwrap(), averaged_knots(&u, 3));
/// ```
pub fn least_squares_knots(params: &[f64], n_control: usize, degree: usize) -> Result<Vec<f64>> {
    check_least_squares_counts(params.len(), n_control, degree)?;
    let m = params.len();
    if n_control == m {
        return Ok(averaged_knots(params, degree));
    }
    let v: Vec<f64> = (0..n_control)
        .map(|i| {
            if n_control == 1 {
                return params[0];
            }
            let s = i as f64 * (m - 1) as f64 / (n_control - 1) as f64;
            let k = (s.floor() as usize).min(m - 1);
            let f = s - k as f64;
            if k + 1 < m && f > 0.0 {
                (1.0 - f) * params[k] + f * params[k + 1]
            } else {
                params[k]
            }
        })
        .collect();
    let mut t = averaged_knots(&v, degree);
    // Pin the ends (rounding of the resampling cannot move them).
    let (a, b) = (params[0], params[m - 1]);
    let len = t.len();
    t[..=degree].fill(a);
    t[len - degree - 1..].fill(b);
    Ok(t)
}

/// The knots of The NURBS Book, eqs. (9.68)-(9.69), for `n_control` control points and
/// `m + 1` parameters: `d = (m + 1) / (n - p + 1)` with `n + 1 = n_control`, and for
/// `j = 1 ..= n - p`, `i = floor(j d)`, `alpha = j d - i`,
/// `u_{p+j} = (1 - alpha) u_{i-1} + alpha u_i`. Every knot span holds a parameter, but
/// the system's conditioning degrades fast once `n_control > 3 m / 4` (see
/// [`least_squares_knots`], the default of [`super::least_squares`]).
pub fn piegl_tiller_knots(params: &[f64], n_control: usize, degree: usize) -> Result<Vec<f64>> {
    check_least_squares_counts(params.len(), n_control, degree)?;
    let (m1, p) = (params.len(), degree);
    let (a, b) = (params[0], params[m1 - 1]);
    let mut t = Vec::with_capacity(n_control + p + 1);
    t.extend(std::iter::repeat_n(a, p + 1));
    let d = m1 as f64 / (n_control - p) as f64;
    for j in 1..n_control - p {
        let jd = j as f64 * d;
        let i = (jd.floor() as usize).clamp(1, m1 - 1);
        let alpha = jd - i as f64;
        t.push((1.0 - alpha) * params[i - 1] + alpha * params[i]);
    }
    t.extend(std::iter::repeat_n(b, p + 1));
    Ok(t)
}

fn check_least_squares_counts(m: usize, n_control: usize, degree: usize) -> Result<()> {
    if n_control < degree + 1 {
        return Err(Error::DegreeTooHigh { degree, n_control });
    }
    if n_control > m {
        return Err(Error::MoreControlsThanPoints {
            n_control,
            points: m,
        });
    }
    Ok(())
}

/// Uniformly spaced knots on `[a, b]` for `n_control` control points, ends repeated
/// `p + 1` times (the P-spline knots of Eilers & Marx 1996).
pub fn uniform_knots(a: f64, b: f64, n_control: usize, degree: usize) -> Vec<f64> {
    let p = degree;
    let spans = n_control - p;
    let mut t = Vec::with_capacity(n_control + p + 1);
    t.extend(std::iter::repeat_n(a, p + 1));
    for j in 1..spans {
        t.push(a + (b - a) * j as f64 / spans as f64);
    }
    t.extend(std::iter::repeat_n(b, p + 1));
    t
}

/// Checks the Schoenberg-Whitney condition of a least-squares problem on the unknowns
/// `lo .. hi` (the others fixed): there must be parameters `u_{k_lo} < ... <
/// u_{k_{hi-1}}` (strictly increasing indices among those with `active[k]`) with
/// `N_j(u_{k_j}) != 0` for each unknown `j`. Then (and only then) the design matrix of
/// the unknowns has full rank (Schoenberg & Whitney 1953; de Boor, *A Practical Guide
/// to Splines*, XIII). Sorted parameters allow the greedy match used here, `O(m p)`.
///
/// Returns the first basis function that no parameter can be matched to.
pub(crate) fn schoenberg_whitney(
    knots: &[f64],
    degree: usize,
    params: &[f64],
    active: impl Fn(usize) -> bool,
    lo: usize,
    hi: usize,
) -> std::result::Result<(), usize> {
    let p = degree;
    let n = knots.len() - p - 1;
    let mut s = BasisScratch::new(p);
    let mut vals = vec![0.0; p + 1];
    let mut j = lo;
    let mut cursor = SpanCursor::new(p, n - 1);
    for (k, &u) in params.iter().enumerate() {
        if j >= hi {
            break;
        }
        if !active(k) {
            continue;
        }
        let span = cursor.find(knots, u);
        if span < j {
            continue;
        }
        if span > j + p {
            // u is already past the support of N_j: nothing later can match it.
            return Err(j);
        }
        nonzero_into(knots, span, u, p, &mut vals, &mut s);
        if vals[j + p - span] > 0.0 {
            j += 1;
        }
    }
    if j < hi {
        Err(j)
    } else {
        Ok(())
    }
}

/// A Schoenberg-Whitney error for basis function `j` (`N_j` on `[t_j, t_{j+p+1}]`).
pub(crate) fn schoenberg_whitney_error(
    knots: &[f64],
    degree: usize,
    j: usize,
    what: &str,
) -> Error {
    let (a, b) = (knots[j], knots[j + degree + 1]);
    Error::EmptySupport {
        basis: j,
        degree,
        start: a,
        end: b,
        what: what.to_string(),
    }
}

/// Validates user knots for fitting: a [`KnotVector`] of `n_control + degree + 1` knots,
/// multiplicity at most `degree + 1`, whose domain holds every parameter.
pub(crate) fn check_user_knots(
    knots: &[f64],
    n_control: usize,
    degree: usize,
    params: &[f64],
) -> Result<KnotVector> {
    let kv = KnotVector::new(knots.to_vec())?;
    kv.check_for(degree, n_control)?;
    let (a, b) = kv.domain(degree)?;
    let (u0, u1) = (params[0], params[params.len() - 1]);
    if u0 < a || u1 > b {
        return Err(Error::ParametersOffDomain {
            start: a,
            end: b,
            first: u0,
            last: u1,
            ends: false,
            degree,
            n_control,
        });
    }
    Ok(kv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centripetal_and_uniform() {
        let pts = [0., 0., 4., 0., 4., 1.];
        let u = parameters(&pts, 2, Parametrization::Centripetal).unwrap();
        assert_eq!(u, vec![0.0, 2.0 / 3.0, 1.0]);
        let u = parameters(&pts, 2, Parametrization::Uniform).unwrap();
        assert_eq!(u, vec![0.0, 0.5, 1.0]);
    }

    #[test]
    fn closed_parameters_include_the_closing_chord() {
        let square = [0., 0., 1., 0., 1., 1., 0., 1.];
        let u = closed_parameters(&square, 2, Parametrization::Chord).unwrap();
        assert_eq!(u, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    }

    #[test]
    fn not_a_knot_even_degree_uses_midpoints() {
        // scipy: t = (x[1:] + x[:-1]) / 2, then t[1:-1] for k = 2.
        let t = not_a_knot_knots(&[0., 1., 2., 3., 4.], 2);
        assert_eq!(t, vec![0., 0., 0., 1.5, 2.5, 4., 4., 4.]);
    }

    #[test]
    fn greedy_schoenberg_whitney() {
        let t = [0., 0., 0., 0.5, 1., 1., 1.];
        // Two parameters for four functions: fails at the third.
        assert_eq!(
            schoenberg_whitney(&t, 2, &[0.0, 0.2], |_| true, 0, 4),
            Err(2)
        );
        let u = [0.0, 0.2, 0.7, 1.0];
        assert_eq!(schoenberg_whitney(&t, 2, &u, |_| true, 0, 4), Ok(()));
        // All data left of 0.5: N_3 (support (0.5, 1]) gets nothing.
        let u = [0.0, 0.1, 0.2, 0.3, 0.4];
        assert_eq!(schoenberg_whitney(&t, 2, &u, |_| true, 0, 4), Err(3));
    }
}
