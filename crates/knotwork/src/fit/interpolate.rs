//! Global interpolation (The NURBS Book, 2nd ed., section 9.2): A9.1 with end
//! derivatives (9.2.2, and A9.2 for the C2 cubic), and closed (periodic) curves.

use super::banded::{BandBuilder, SparseRows};
use super::params::{
    averaged_knots, check_user_knots, closed_parameters, data_knots, distance, not_a_knot_knots,
};
use super::{
    check_data, check_finite_values, check_given_parameters, closest_parameters, ill_conditioned,
    open_parameters, well_conditioned, Parameters,
};
use crate::basis::{derivatives_into, nonzero_into, BasisScratch};
use crate::error::{Error, ErrorKind, Result};
use crate::knots::{find_span, KnotVector, SpanCursor};
use crate::BSpline;

/// A derivative prescribed at one end of an interpolant: `C^(order)(u_end) = value`.
#[derive(Debug, Clone, PartialEq)]
pub struct EndCondition {
    /// The order of the derivative, `1 ..= degree`.
    pub order: usize,
    /// The derivative vector (with respect to the curve's parameter), `dim` values.
    pub value: Vec<f64>,
}

impl EndCondition {
    /// `C^(order) = value` at that end.
    pub fn new(order: usize, value: Vec<f64>) -> Self {
        EndCondition { order, value }
    }

    /// A zero derivative of order `order` in dimension `dim`.
    pub fn zero(order: usize, dim: usize) -> Self {
        EndCondition {
            order,
            value: vec![0.0; dim],
        }
    }
}

/// Which knots an interpolant gets.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Knots {
    /// Averaging (eq. (9.8)); with `p - 1` end conditions in all, split evenly between
    /// the ends (e.g. a cubic's first or second derivatives, one at each end), the
    /// knots at the data of the classic complete / natural / clamped spline (A9.2;
    /// scipy's `make_interp_spline` knots). A closed curve of odd degree gets knots at
    /// the parameters, of even degree at their midpoints; degree 0 knots at the
    /// midpoints between parameters.
    #[default]
    Auto,
    /// Averaging, eq. (9.8), over the parameters with each end repeated once per end
    /// condition (section 9.2.2); for a closed curve the cyclic average of `p`
    /// consecutive parameters.
    Average,
    /// de Boor's not-a-knot knots (no end conditions, open curves only).
    NotAKnot,
    /// These knots (`n_points + n_conditions + degree + 1` values, open curves only).
    Given(Vec<f64>),
}

/// Options of [`interpolate`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Interpolation {
    /// The parameters of the points (default: chord length).
    pub parameters: Parameters,
    /// The knots (default: [`Knots::Auto`]).
    pub knots: Knots,
    /// Derivatives prescribed at the first point.
    pub start: Vec<EndCondition>,
    /// Derivatives prescribed at the last point.
    pub end: Vec<EndCondition>,
    /// A closed curve through the points and back to the first (periodic, C^(p-1)
    /// everywhere, the seam included).
    pub closed: bool,
}

impl Interpolation {
    /// The natural cubic spline ends: zero second derivatives (scipy's `"natural"`).
    pub fn natural(dim: usize) -> Self {
        Interpolation {
            start: vec![EndCondition::zero(2, dim)],
            end: vec![EndCondition::zero(2, dim)],
            ..Default::default()
        }
    }

    /// The clamped cubic spline ends: zero first derivatives (scipy's `"clamped"`).
    pub fn clamped(dim: usize) -> Self {
        Interpolation {
            start: vec![EndCondition::zero(1, dim)],
            end: vec![EndCondition::zero(1, dim)],
            ..Default::default()
        }
    }
}

/// The B-spline of degree `degree` through `points` (flat, `dim` per point):
/// `C(u_k) = Q_k` at the parameters `u_k`, and the end conditions if any.
///
/// Open curves follow The NURBS Book's A9.1: parameters, knots (averaged, eq. (9.8),
/// by default), then the banded collocation system
/// `sum_j N_{j,p}(u_k) P_j = Q_k`, here with the rows
/// `sum_j N^(r)_{j,p}(u_0) P_j = D^(r)_0` of the end derivatives added next to their
/// end point (section 9.2.2 in general; for the cubic with knots at the data
/// this is A9.2, whose P_1 and P_{n+1} are eqs. (9.14)-(9.15)), solved by banded LU
/// with partial pivoting (`O(n p^2)`). The domain is `[u_0, u_m]` (`[0, 1]` for computed
/// parameters); the curve is clamped, so `P_0 = Q_0`.
///
/// A closed curve interpolates `Q_0 .. Q_{N-1}` and returns to `Q_0` at `u_N` (the
/// closing chord counts in the parameters). Its knots depend only on the cyclic
/// sequence of parameter gaps, so a cyclic shift of the points gives the same curve,
/// shifted in parameter. The cyclic collocation system is banded with `p` dense border
/// columns (the wrap-around), solved by the same pivoting LU.
///
/// Errors: too few points for the degree (`DegreeError`); non-finite data; consecutive
/// equal points with chord or centripetal parameters (duplicate parameters); given knots
/// that violate the Schoenberg-Whitney condition (`KnotError`); a singular or
/// ill-conditioned system, with its condition estimate.
pub fn interpolate(
    points: &[f64],
    dim: usize,
    degree: usize,
    options: &Interpolation,
) -> Result<BSpline> {
    let n = check_data(points, dim)?;
    if degree == 0 && !options.closed {
        return interpolate_constant(points, dim, n, options);
    }
    if degree == 0 {
        return Err(Error::DegreeTooLow {
            argument: "degree",
            degree: 0,
            min: 1,
            purpose: "for closed interpolation",
        });
    }
    if options.closed {
        return interpolate_closed(points, dim, n, degree, options);
    }
    let p = degree;
    let start = check_ends("start", &options.start, p, dim)?;
    let end = check_ends("end", &options.end, p, dim)?;
    let (kl, kr) = (start.len(), end.len());
    super::two_points(n, "for an open interpolant")?;
    let n_control = n + kl + kr;
    if n_control < p + 1 {
        return Err(Error::TooFewConditions {
            degree: p,
            points: n,
            derivatives: kl + kr,
        });
    }
    if matches!(options.knots, Knots::Auto | Knots::Average) && kl.max(kr) + 1 > p {
        return Err(Error::TooManyEndDerivatives {
            degree: p,
            start: kl,
            end: kr,
        });
    }
    let u = open_parameters(points, dim, n, &options.parameters, true)?;
    if let Parameters::Method(m) = options.parameters {
        check_no_repeats(points, dim, n, false, m)?;
    }
    let t = match &options.knots {
        // degree - 1 end conditions in all, split evenly between the ends (any degree):
        // the knots at the data, as scipy's make_interp_spline puts them (_augknt). A
        // lopsided split (all at one end) is better conditioned on averaged knots.
        Knots::Auto if kl + kr > 0 && kl + kr + 1 == p && kl.abs_diff(kr) <= 1 => data_knots(&u, p),
        Knots::Auto | Knots::Average => averaged_knots(&augmented(&u, kl, kr), p),
        Knots::NotAKnot => {
            if kl + kr > 0 {
                return Err(Error::OptionConflict {
                    argument: "knots",
                    reason:
                        "\"not-a-knot\" replaces end conditions and cannot be combined with them",
                    kind: ErrorKind::Knot,
                });
            }
            not_a_knot_knots(&u, p)
        }
        Knots::Given(t) => check_user_knots(t, n_control, p, &u)?.values().to_vec(),
    };
    let knots = KnotVector::new(t)?;
    knots.check_multiplicity(p)?;
    let t = knots.values();
    if matches!(options.knots, Knots::Given(_)) {
        // The automatic knots satisfy Schoenberg-Whitney by construction.
        check_interpolation_sw(t, p, &u, kl, kr)?;
    }

    // The collocation rows: Q_0 and its derivatives (ascending order), the interior
    // points, the last point's derivatives (descending) and Q_m. Row r has its columns
    // in span_r - p ..= span_r, so the band widths are known before any basis value.
    let q = p + 1;
    let hi = n_control - 1;
    let (span_a, span_b) = (find_span(t, p, hi, u[0]), find_span(t, p, hi, u[n - 1]));
    let mut spans = Vec::with_capacity(n_control);
    spans.extend(std::iter::repeat_n(span_a, kl + 1));
    let mut cursor = SpanCursor::new(p, hi);
    spans.extend(u[1..n - 1].iter().map(|&x| cursor.find(t, x)));
    spans.extend(std::iter::repeat_n(span_b, kr + 1));
    let (mut below, mut above) = (0, 0);
    for (r, &sp) in spans.iter().enumerate() {
        below = below.max(r.saturating_sub(sp - p));
        above = above.max(sp.saturating_sub(r));
    }
    let mut a = BandBuilder::new(n_control, 0, below, above);
    let mut rhs = vec![0.0; n_control * dim];
    let mut s = BasisScratch::new(p);
    let mut ders = vec![0.0; q * q];
    // The rows at one end: (row, order, value) with order 0 the point itself.
    let mut end_rows = |a: &mut BandBuilder,
                        rhs: &mut [f64],
                        span: usize,
                        x: f64,
                        rows: &[(usize, usize, &[f64])]| {
        let top = rows.iter().map(|r| r.1).max().unwrap_or(0);
        derivatives_into(t, span, x, p, top, &mut ders, &mut s);
        for &(r, order, value) in rows {
            // Equilibrate: derivative rows grow like span^-order, and unscaled rows
            // would make the condition estimate measure the scaling, not the problem.
            let row = &ders[order * q..(order + 1) * q];
            let big = row.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let sc = if order > 0 && big > 0.0 {
                1.0 / big
            } else {
                1.0
            };
            for (j, &v) in row.iter().enumerate() {
                a.add(r, span - p + j, v * sc);
            }
            for (o, &v) in rhs[r * dim..(r + 1) * dim].iter_mut().zip(value) {
                *o = v * sc;
            }
        }
    };
    let mut left: Vec<(usize, usize, &[f64])> = vec![(0, 0, &points[..dim])];
    left.extend(
        start
            .iter()
            .enumerate()
            .map(|(i, c)| (i + 1, c.order, &c.value[..])),
    );
    end_rows(&mut a, &mut rhs, span_a, u[0], &left);
    let mut vals = vec![0.0; q];
    let mut s2 = BasisScratch::new(p);
    for k in 1..n - 1 {
        let r = k + kl;
        let span = spans[r];
        nonzero_into(t, span, u[k], p, &mut vals, &mut s2);
        for (j, &v) in vals.iter().enumerate() {
            a.add(r, span - p + j, v);
        }
        rhs[r * dim..(r + 1) * dim].copy_from_slice(&points[k * dim..(k + 1) * dim]);
    }
    let base = kl + n - 1;
    let mut right: Vec<(usize, usize, &[f64])> = end
        .iter()
        .rev()
        .enumerate()
        .map(|(i, c)| (base + i, c.order, &c.value[..]))
        .collect();
    right.push((base + kr, 0, &points[(n - 1) * dim..]));
    end_rows(&mut a, &mut rhs, span_b, u[n - 1], &right);
    let given = matches!(options.knots, Knots::Given(_));
    let cause = || {
        let mut c = closest_parameters(&u);
        if given {
            c.push_str(", or the knots nearly violate the Schoenberg-Whitney condition");
        }
        c
    };
    let lu = a
        .factor()
        .map_err(|_| ill_conditioned("interpolation", f64::INFINITY, &cause()))?;
    let cond = lu.condition();
    if !well_conditioned(cond) {
        return Err(ill_conditioned("interpolation", cond, &cause()));
    }
    lu.solve(&mut rhs, dim);
    BSpline::new(knots, rhs, dim, p)
}

/// Checks and sorts the end conditions of one end.
fn check_ends(
    which: &'static str,
    conds: &[EndCondition],
    degree: usize,
    dim: usize,
) -> Result<Vec<EndCondition>> {
    let mut sorted = conds.to_vec();
    sorted.sort_by_key(|c| c.order);
    for (i, c) in sorted.iter().enumerate() {
        if c.order == 0 || c.order > degree {
            return Err(Error::EndDerivativeOrder {
                which,
                order: c.order,
                degree,
                repeated: false,
            });
        }
        if i > 0 && sorted[i - 1].order == c.order {
            return Err(Error::EndDerivativeOrder {
                which,
                order: c.order,
                degree,
                repeated: true,
            });
        }
        if c.value.len() != dim {
            return Err(Error::EndDerivativeDimension {
                which,
                order: c.order,
                expected: dim,
                got: c.value.len(),
            });
        }
        check_finite_values("end_derivatives", &c.value)?;
    }
    Ok(sorted)
}

/// The parameters with the first repeated `1 + kl` and the last `1 + kr` times.
fn augmented(u: &[f64], kl: usize, kr: usize) -> Vec<f64> {
    let n = u.len();
    let mut tau = Vec::with_capacity(n + kl + kr);
    tau.extend(std::iter::repeat_n(u[0], kl));
    tau.extend_from_slice(u);
    tau.extend(std::iter::repeat_n(u[n - 1], kr));
    tau
}

/// Consecutive equal points give equal chord (or centripetal) parameters: a singular
/// interpolation system. `closed` also checks the closing pair.
fn check_no_repeats(
    points: &[f64],
    dim: usize,
    n: usize,
    closed: bool,
    method: super::Parametrization,
) -> Result<()> {
    if method == super::Parametrization::Uniform {
        return Ok(());
    }
    if closed && n > 1 && distance(points, dim, 0, n - 1) == 0.0 {
        return Err(Error::RepeatedPoint {
            index: n - 1,
            previous: 0,
            point: points[..dim].to_vec(),
            closed: true,
        });
    }
    for k in 1..n {
        if distance(points, dim, k - 1, k) == 0.0 {
            return Err(Error::RepeatedPoint {
                index: k,
                previous: k - 1,
                point: points[k * dim..(k + 1) * dim].to_vec(),
                closed: false,
            });
        }
    }
    Ok(())
}

/// Schoenberg-Whitney for interpolation: the row of each data point `Q_k` (row index
/// `j = k + kl`) needs `N_j(u_k) != 0`, i.e. `t_j < u_k < t_{j+p+1}` inside (The NURBS
/// Book, section 9.2.1; de Boor XIII). The end rows with derivatives are left to the
/// pivoting and the condition estimate.
fn check_interpolation_sw(t: &[f64], p: usize, u: &[f64], kl: usize, kr: usize) -> Result<()> {
    let n = u.len();
    let n_control = n + kl + kr;
    let mut s = BasisScratch::new(p);
    let mut vals = vec![0.0; p + 1];
    let mut cursor = SpanCursor::new(p, n_control - 1);
    for (k, &uk) in u.iter().enumerate() {
        if (k == 0 && kl > 0) || (k == n - 1 && kr > 0) {
            continue;
        }
        let j = k + kl;
        let span = cursor.find(t, uk);
        let ok = span >= j && span <= j + p && {
            nonzero_into(t, span, uk, p, &mut vals, &mut s);
            vals[j + p - span] > 0.0
        };
        if !ok {
            return Err(Error::NotInSupport {
                point: k,
                u: uk,
                basis: j,
                degree: p,
                start: t[j],
                end: t[j + p + 1],
            });
        }
    }
    Ok(())
}

/// A closed interpolant: see [`interpolate`].
fn interpolate_closed(
    points: &[f64],
    dim: usize,
    n: usize,
    p: usize,
    options: &Interpolation,
) -> Result<BSpline> {
    if !options.start.is_empty() || !options.end.is_empty() {
        return Err(Error::OptionConflict {
            argument: "end_derivatives",
            reason: "do not apply to a closed curve (it has no ends)",
            kind: ErrorKind::Parameter,
        });
    }
    if matches!(options.knots, Knots::NotAKnot | Knots::Given(_)) {
        return Err(Error::OptionConflict { argument: "knots", reason: "of a closed interpolant must be automatic or \"average\" (they follow the cyclic parameters)", kind: ErrorKind::Knot });
    }
    if n < 2 {
        return Err(Error::TooFewForDegree {
            degree: p,
            min: 2,
            got: n,
            what: "a closed curve",
            noun: "distinct points",
        });
    }
    let u = match &options.parameters {
        Parameters::Method(m) => {
            check_no_repeats(points, dim, n, true, *m)?;
            closed_parameters(points, dim, *m)?
        }
        Parameters::Given(u) => {
            check_given_parameters(u, n + 1, true)?;
            u.clone()
        }
    };
    let period = u[n] - u[0];
    // Cyclic parameters: ut(i) = u[i mod n] + floor(i / n) * period.
    let ut = |i: isize| -> f64 {
        let (r, q) = (i.rem_euclid(n as isize), i.div_euclid(n as isize));
        u[r as usize] + q as f64 * period
    };
    let average = matches!(options.knots, Knots::Average) || p.is_multiple_of(2);
    let c = (p / 2) as isize;
    let mut one: Vec<f64> = (0..n as isize)
        .map(|k| {
            if average {
                (0..p as isize).map(|i| ut(k - c + i)).sum::<f64>() / p as f64
            } else {
                u[k as usize]
            }
        })
        .collect();
    one.push(one[0] + period);
    // The full knot vector T_i = one~(i - p), n_control = n + p.
    let tt = |k: isize| -> f64 {
        let (r, q) = (k.rem_euclid(n as isize), k.div_euclid(n as isize));
        one[r as usize] + q as f64 * period
    };
    let mut t: Vec<f64> = (0..(n + 2 * p + 1) as isize)
        .map(|i| tt(i - p as isize))
        .collect();
    t[p] = one[0];
    t[p + n] = one[n];
    let knots = KnotVector::new(t)?;
    let t = knots.values();
    let (a, b) = (t[p], t[p + n]);

    // Rows sorted by span; columns (unrolled c, reduced mod n) renumbered
    // new = (c - p) mod n so that the wrap-around columns 0 .. p - 1 are the border.
    let mut s = BasisScratch::new(p);
    let mut vals = vec![0.0; p + 1];
    let mut order: Vec<(usize, f64, usize)> = (0..n)
        .map(|k| {
            let mut w = a + (u[k] - a).rem_euclid(period);
            if w >= b {
                w = a;
            }
            (find_span(t, p, p + n - 1, w), w, k)
        })
        .collect();
    order.sort_by(|x, y| x.0.cmp(&y.0).then(x.1.total_cmp(&y.1)));
    // Column of basis function span - p + j: (unrolled c, reduced mod n) renumbered.
    let column = |span: usize, j: usize| ((span - p + j) % n + n - p % n) % n;
    let mut rhs = Vec::with_capacity(n * dim);
    let factored = if n > p {
        let mut rows = SparseRows::new(n, p);
        for &(span, w, k) in &order {
            nonzero_into(t, span, w, p, &mut vals, &mut s);
            rows.push((0..=p).map(|j| (column(span, j), vals[j])));
            rhs.extend_from_slice(&points[k * dim..(k + 1) * dim]);
        }
        rows.factor()
    } else {
        // degree >= n: a basis function wraps around the period more than once, so
        // several of its pieces meet a row in the same column (their values add); the
        // system is n x n and dense.
        let mut dense = BandBuilder::new(n, 0, n - 1, n - 1);
        for (r, &(span, w, k)) in order.iter().enumerate() {
            nonzero_into(t, span, w, p, &mut vals, &mut s);
            for (j, &v) in vals.iter().enumerate() {
                dense.add(r, column(span, j), v);
            }
            rhs.extend_from_slice(&points[k * dim..(k + 1) * dim]);
        }
        dense.factor()
    };
    let cause = || {
        let mut sorted = u.clone();
        sorted.sort_by(f64::total_cmp);
        closest_parameters(&sorted)
    };
    let lu =
        factored.map_err(|_| ill_conditioned("closed interpolation", f64::INFINITY, &cause()))?;
    let cond = lu.condition();
    if !well_conditioned(cond) {
        return Err(ill_conditioned("closed interpolation", cond, &cause()));
    }
    lu.solve(&mut rhs, dim);
    let mut control = Vec::with_capacity((n + p) * dim);
    for j in 0..n + p {
        let new = (j % n + n - p % n) % n;
        control.extend_from_slice(&rhs[new * dim..(new + 1) * dim]);
    }
    BSpline::new_periodic(knots, control, dim, p)
}

/// Degree 0: the piecewise constant curve through the points, each point's value on
/// the span around its parameter, the knots at the midpoints between parameters (the
/// nearest-neighbour interpolant; the averaged knots of eq. (9.8) for `p = 0`).
fn interpolate_constant(
    points: &[f64],
    dim: usize,
    n: usize,
    options: &Interpolation,
) -> Result<BSpline> {
    if !options.start.is_empty() || !options.end.is_empty() {
        return Err(Error::DegreeTooLow {
            argument: "degree",
            degree: 0,
            min: 1,
            purpose: "for end derivatives",
        });
    }
    super::two_points(n, "for an open interpolant")?;
    let u = open_parameters(points, dim, n, &options.parameters, true)?;
    if let Parameters::Method(m) = options.parameters {
        check_no_repeats(points, dim, n, false, m)?;
    }
    let t: Vec<f64> = match &options.knots {
        Knots::Given(t) => check_user_knots(t, n, 0, &u)?.values().to_vec(),
        Knots::NotAKnot => {
            return Err(Error::DegreeTooLow {
                argument: "degree",
                degree: 0,
                min: 1,
                purpose: "for not-a-knot knots",
            })
        }
        Knots::Auto | Knots::Average => {
            let mut t = Vec::with_capacity(n + 1);
            t.push(u[0]);
            t.extend(u.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            t.push(u[n - 1]);
            t
        }
    };
    let knots = KnotVector::new(t)?;
    if matches!(options.knots, Knots::Given(_)) {
        check_interpolation_sw(knots.values(), 0, &u, 0, 0)?;
    }
    BSpline::new(knots, points.to_vec(), dim, 0)
}

#[cfg(test)]
mod tests {
    use super::{interpolate, EndCondition, Interpolation};
    use crate::fit::Parameters;
    use crate::Extrapolate;

    #[test]
    fn degree_zero_takes_each_value_around_its_parameter() {
        let opts = Interpolation {
            parameters: Parameters::Given(vec![0.0, 1.0, 3.0]),
            ..Default::default()
        };
        let c = interpolate(&[5.0, 7.0, 2.0], 1, 0, &opts).unwrap();
        assert_eq!(c.knots().values(), &[0.0, 0.5, 2.0, 3.0]);
        for (u, v) in [(0.0, 5.0), (0.49, 5.0), (1.0, 7.0), (1.99, 7.0), (3.0, 2.0)] {
            assert_eq!(c.point(u).unwrap(), vec![v]);
        }
    }

    #[test]
    fn closed_with_degree_above_the_point_count() {
        // Two points, degree 3: the closed curve through both, C^2 across the seam.
        let opts = Interpolation {
            parameters: Parameters::Given(vec![0.0, 0.4, 1.0]),
            closed: true,
            ..Default::default()
        };
        let c = interpolate(&[0.0, 0.0, 1.0, 2.0], 2, 3, &opts).unwrap();
        assert!(c.is_periodic());
        for (u, q) in [(0.0, [0.0, 0.0]), (0.4, [1.0, 2.0]), (1.0, [0.0, 0.0])] {
            let p = c.point(u).unwrap();
            assert!(
                (p[0] - q[0]).abs() < 1e-12 && (p[1] - q[1]).abs() < 1e-12,
                "{u}: {p:?}"
            );
        }
    }

    #[test]
    fn mixed_end_conditions_hold() {
        // Quadratic, one second-derivative condition at the start: knots at the data.
        let opts = Interpolation {
            parameters: Parameters::Given(vec![0.0, 0.5, 1.0, 2.0]),
            start: vec![EndCondition::new(2, vec![3.0])],
            ..Default::default()
        };
        let c = interpolate(&[0.0, 1.0, 0.0, 2.0], 1, 2, &opts).unwrap();
        assert_eq!(c.knots().values(), &[0., 0., 0., 0.5, 1., 2., 2., 2.]);
        let mut d = vec![0.0; 3];
        c.derivatives_into(&[0.0], 2, &mut d, Extrapolate::No)
            .unwrap();
        assert!((d[2] - 3.0).abs() < 1e-12, "{d:?}");
    }
}
