//! Penalised least squares: P-splines (Eilers & Marx, *Statistical Science* 11, 1996)
//! and the integrated squared second derivative (Reinsch 1967; de Boor XIV), with the
//! smoothing parameter chosen by generalised cross-validation (Craven & Wahba 1979).

use super::banded::BandQr;
use super::params::{data_knots, uniform_knots};
use super::{check_data, check_weights, ill_conditioned, open_parameters, Parameters};
use crate::basis::{derivatives_into, nonzero_into, BasisScratch};
use crate::error::{Error, ErrorKind, Result};
use crate::knots::{KnotVector, SpanCursor};
use crate::BSpline;

/// The roughness penalty of [`smooth`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Penalty {
    /// `sum_j |Delta^order P_j|^2`: squared `order`-th differences of the control
    /// points (P-splines; `order = 2` is the usual choice), on uniform knots. At the
    /// clamped ends the differences are divided differences over the Greville abscissae
    /// (scaled to agree with plain differences inside), so that, as for Eilers & Marx's
    /// P-splines on extended knots, the penalty vanishes exactly on the curves that are
    /// polynomials of degree `< order` in `u`.
    Difference(usize),
    /// `integral |C''(u)|^2 du` over the domain (the smoothing spline's penalty),
    /// computed exactly by `p - 1` Gauss-Legendre points per knot span.
    SecondDerivative,
}

impl Default for Penalty {
    fn default() -> Self {
        Penalty::Difference(2)
    }
}

/// Options of [`smooth`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Smoothing {
    /// The parameters of the points (default: chord length).
    pub parameters: Parameters,
    /// One non-negative weight per point (default: all 1).
    pub weights: Option<Vec<f64>>,
    /// The number of control points. Default: for [`Penalty::SecondDerivative`] a knot
    /// at every distinct parameter (the classic smoothing spline, `m + p - 1` control
    /// points), for [`Penalty::Difference`] `min(m / 4, 100)` (at least `degree + 1`) on
    /// uniform knots: the penalty, not the knots, sets the smoothness, and far fewer
    /// coefficients than points keep GCV away from its degenerate interpolating limit.
    /// When given, the knots are uniform.
    pub n_control: Option<usize>,
    /// The penalty (default: second differences).
    pub penalty: Penalty,
    /// The smoothing parameter `lam >= 0`; `None` chooses it by generalised
    /// cross-validation.
    pub lam: Option<f64>,
}

/// The result of [`smooth`].
#[derive(Debug, Clone, PartialEq)]
pub struct Smoothed {
    /// The curve.
    pub curve: BSpline,
    /// The smoothing parameter used.
    pub lam: f64,
    /// The generalised cross-validation score `n RSS / (dim (n - dof)^2)` (`n`: points
    /// of positive weight).
    pub gcv: f64,
    /// The effective degrees of freedom: the trace of the hat matrix.
    pub dof: f64,
    /// The weighted residual sum of squares `sum_k w_k |Q_k - C(u_k)|^2`.
    pub rss: f64,
}

/// The B-spline of degree `degree` minimising
/// `sum_k w_k |Q_k - C(u_k)|^2 + lam * penalty(C)`.
///
/// The penalised problem is the least-squares problem of the stacked banded matrix
/// `[W^(1/2) B; lam^(1/2) D]`, with `D` the difference matrix (P-splines) or the
/// Gauss-point rows of `C''` (so that `|D P|^2 = integral |C''|^2`). The data rows are
/// reduced once by Givens QR to `R_0`, `O(m p^2)`; each `lam` then costs a QR of
/// `[R_0; lam^(1/2) D]`, `O(n p^2)`, the residual `|W^(1/2)(Q - B P)|^2 =
/// rss_0 + |Q_0^T W^(1/2) Q - R_0 P|^2` without cancellation, and the trace of the hat
/// matrix `tr((R^T R)^{-1} R_0^T R_0)` from the band of `(R^T R)^{-1}` (Hutchinson & de
/// Hoog 1985). GCV, `V(lam) = n RSS / (n - tr H)^2` (Craven & Wahba 1979; one `lam`
/// for all coordinates), is minimised over `log10 lam` on a grid of half decades
/// around the ratio of the data and penalty scales, then by golden-section search.
///
/// With [`Penalty::SecondDerivative`], knots at the data and weights `w`, this is the
/// cubic smoothing spline of scipy's `make_smoothing_spline` (which takes `lam` for the
/// same functional). `lam` is in the units of the parametrisation (`[0, 1]` for
/// computed parameters).
///
/// ```
/// use knotwork::fit::{smooth, Smoothing};
/// // A line with pseudo-random noise: the smoothing curve is nearly straight.
/// let pts: Vec<f64> = (0..100)
///     .flat_map(|k| {
///         let noise = ((k * 7919) % 101) as f64 / 101.0 - 0.5;
///         [k as f64, 0.5 * k as f64 + 0.3 * noise]
///     })
///     .collect();
/// let s = smooth(&pts, 2, 3, &Smoothing::default()).unwrap();
/// assert!(s.lam > 0.0 && s.dof < 6.0);
/// ```
pub fn smooth(points: &[f64], dim: usize, degree: usize, options: &Smoothing) -> Result<Smoothed> {
    let m = check_data(points, dim)?;
    let p = degree;
    if m < 2 {
        return Err(Error::TooFew {
            argument: "points",
            min: 2,
            got: m,
            purpose: "for smoothing",
            kind: ErrorKind::Degree,
        });
    }
    let order = match options.penalty {
        Penalty::Difference(q) => {
            if q == 0 {
                return Err(Error::OptionConflict {
                    argument: "penalty",
                    reason: "difference order must be at least 1, got 0",
                    kind: ErrorKind::Parameter,
                });
            }
            q
        }
        Penalty::SecondDerivative => {
            if p < 2 {
                return Err(Error::DegreeTooLow {
                    argument: "degree",
                    degree: p,
                    min: 2,
                    purpose: "for the second-derivative penalty (C'' of a lower degree is zero)",
                });
            }
            0
        }
    };
    if p == 0 {
        return Err(Error::DegreeTooLow {
            argument: "degree",
            degree: 0,
            min: 1,
            purpose: "for smoothing",
        });
    }
    let u = open_parameters(points, dim, m, &options.parameters, false)?;
    if let Some(w) = &options.weights {
        check_weights(w, m)?;
    }
    if let Some(lam) = options.lam {
        if !(lam.is_finite() && lam >= 0.0) {
            return Err(Error::NotPositive {
                argument: "lam",
                value: lam,
                zero_allowed: true,
            });
        }
    }
    let (a, b) = (u[0], u[m - 1]);
    let t = match (options.n_control, options.penalty) {
        (Some(n), _) => {
            if n < p + 1 || n < order + 1 {
                return Err(Error::TooSmall {
                    argument: "n_control",
                    min: (p + 1).max(order + 1),
                    got: n,
                    purpose: "for this degree and penalty",
                    kind: ErrorKind::Degree,
                });
            }
            // The banded system holds about n (2p + 2 + dim) values: refuse what cannot fit.
            crate::validate::values_for(
                "n_control",
                n,
                "the number of values",
                &[n, 2 * p + 2 + dim],
            )?;
            uniform_knots(a, b, n, p)
        }
        (None, Penalty::SecondDerivative) => {
            let mut distinct = u.clone();
            distinct.dedup();
            data_knots(&distinct, p)
        }
        (None, Penalty::Difference(_)) => {
            uniform_knots(a, b, (m / 4).min(100).max(p + 1).max(order + 1), p)
        }
    };
    let knots = KnotVector::new(t)?;
    let t = knots.values();
    let n = t.len() - p - 1;
    let weights = options.weights.as_deref();

    // Data rows, reduced once: R_0, Q_0^T W^(1/2) Q and the residual outside the columns.
    let mut r0 = BandQr::new(n, p + 1, dim);
    let mut s = BasisScratch::new(p);
    let mut vals = vec![0.0; p + 1];
    let mut n_eff = 0usize;
    let mut cursor = SpanCursor::new(p, n - 1);
    for k in 0..m {
        let w = weights.map_or(1.0, |w| w[k]);
        if w == 0.0 {
            continue;
        }
        n_eff += 1;
        let span = cursor.find(t, u[k]);
        nonzero_into(t, span, u[k], p, &mut vals, &mut s);
        r0.add_row(span - p, &vals, &points[k * dim..(k + 1) * dim], w.sqrt());
    }
    let penalty = penalty_rows(t, p, options.penalty);
    let width = match options.penalty {
        Penalty::Difference(q) => p.max(q) + 1,
        Penalty::SecondDerivative => p + 1,
    };
    let problem = Problem {
        r0: &r0,
        penalty: &penalty,
        gram: gram_band(&r0, width),
        n,
        p,
        width,
        dim,
        n_eff,
    };
    let lam = match options.lam {
        Some(lam) => lam,
        None => problem.gcv_search(),
    };
    let determined = |f: &Fit| super::well_conditioned(f.qr.condition());
    if lam == 0.0 && p == 3 && !problem.evaluate(0.0).is_some_and(|f| determined(&f)) {
        if let Some(exact) = natural_limit(points, dim, &u, &knots, options)? {
            return Ok(exact);
        }
    }
    let fit = problem.evaluate(lam).ok_or_else(|| {
        ill_conditioned(
            "smoothing",
            f64::INFINITY,
            &format!(
                "with lam = {lam} some basis function has neither data nor penalty; pass a \
                 positive lam or fewer control points"
            ),
        )
    })?;
    let cond = fit.qr.condition();
    if !super::well_conditioned(cond) {
        return Err(ill_conditioned(
            "smoothing",
            cond,
            &format!("lam = {lam} is too small for knots this dense; increase lam"),
        ));
    }
    let curve = BSpline::new(knots.clone(), fit.coef, dim, p)?;
    Ok(Smoothed {
        curve,
        lam,
        gcv: fit.gcv,
        dof: fit.dof,
        rss: fit.rss,
    })
}

/// The fit at `lam = 0` where the data alone do not determine it: the limit
/// `lam -> 0+` of the penalised fit is the curve of least penalty among those through
/// the data. For the cubic with the second-derivative penalty and knots at distinct
/// parameters, every point weighted, that is the natural cubic spline interpolant
/// (Holladay's theorem; de Boor, *A Practical Guide to Splines*, V: among all
/// interpolants it alone minimises `integral |C''|^2`, and it has exactly these
/// knots), which scipy's `make_smoothing_spline(lam=0)` and
/// `make_interp_spline(bc_type="natural")` return. `None` for the other cases.
fn natural_limit(
    points: &[f64],
    dim: usize,
    u: &[f64],
    knots: &KnotVector,
    options: &Smoothing,
) -> Result<Option<Smoothed>> {
    let distinct = u.windows(2).all(|w| w[0] < w[1]);
    let weighted = options
        .weights
        .as_ref()
        .is_none_or(|w| w.iter().all(|&x| x > 0.0));
    if options.penalty != Penalty::SecondDerivative
        || options.n_control.is_some()
        || knots.len() != u.len() + 6 // the cubic's knots at every parameter
        || !distinct
        || !weighted
    {
        return Ok(None);
    }
    let spline = super::interpolate(
        points,
        dim,
        3,
        &super::Interpolation {
            parameters: Parameters::Given(u.to_vec()),
            knots: super::Knots::Given(knots.values().to_vec()),
            ..super::Interpolation::natural(dim)
        },
    )?;
    let mut at = vec![0.0; u.len() * dim];
    spline.evaluate_into(u, &mut at, crate::Extrapolate::No)?;
    let rss = at
        .iter()
        .zip(points)
        .enumerate()
        .map(|(i, (c, q))| options.weights.as_ref().map_or(1.0, |w| w[i / dim]) * (q - c) * (q - c))
        .sum();
    Ok(Some(Smoothed {
        curve: spline,
        lam: 0.0,
        // n - tr H = 0: GCV's denominator vanishes at the interpolant (as `evaluate`
        // reports a vanishing denominator).
        gcv: f64::INFINITY,
        dof: u.len() as f64,
        rss,
    }))
}

/// The penalty rows `(first column, values)`, sorted by first column, without `lam`.
fn penalty_rows(t: &[f64], p: usize, penalty: Penalty) -> Vec<(usize, Vec<f64>)> {
    let n = t.len() - p - 1;
    match penalty {
        Penalty::Difference(q) => {
            // q! h^q times the q-th divided difference of P_j over the Greville abscissae
            // xi_j = (t_{j+1} + ... + t_{j+p}) / p (h: the mean knot spacing): on uniform
            // interior knots exactly Delta^q P_j = sum_i (-1)^(q-i) C(q, i) P_{j+i}, and
            // zero whenever P_j is a polynomial of degree < q in xi_j, i.e. (linear
            // precision) whenever C(u) is a polynomial of degree < q in u. Plain
            // differences would lose that at clamped ends, where the xi_j crowd.
            let xi: Vec<f64> = (0..n)
                .map(|j| t[j + 1..=j + p].iter().sum::<f64>() / p as f64)
                .collect();
            let h = (t[n] - t[p]) / (n - p) as f64;
            let fact: f64 = (1..=q).map(|i| i as f64).product();
            let scale = fact * h.powi(q as i32);
            (0..n.saturating_sub(q))
                .map(|j| {
                    let c = (0..=q)
                        .map(|i| {
                            let den: f64 = (0..=q)
                                .filter(|&l| l != i)
                                .map(|l| xi[j + i] - xi[j + l])
                                .product();
                            scale / den
                        })
                        .collect();
                    (j, c)
                })
                .collect()
        }
        Penalty::SecondDerivative => {
            let (x, w) = gauss_legendre(p - 1);
            let q = p + 1;
            let mut s = BasisScratch::new(p);
            let mut ders = vec![0.0; 3 * q];
            let mut rows = Vec::new();
            for span in p..n {
                let (lo, hi) = (t[span], t[span + 1]);
                if hi <= lo {
                    continue;
                }
                let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
                for (xi, wi) in x.iter().zip(&w) {
                    let uu = mid + half * xi;
                    derivatives_into(t, span, uu, p, 2, &mut ders, &mut s);
                    let scale = (wi * half).sqrt();
                    rows.push((
                        span - p,
                        ders[2 * q..3 * q].iter().map(|d| d * scale).collect(),
                    ));
                }
            }
            rows
        }
    }
}

/// Gauss-Legendre nodes and weights on `[-1, 1]` (Newton's method on `P_g`, as in
/// Numerical Recipes' `gauleg`): exact for polynomials of degree `2 g - 1`.
fn gauss_legendre(g: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; g];
    let mut w = vec![0.0; g];
    for i in 0..g.div_ceil(2) {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (g as f64 + 0.5)).cos();
        let mut pp = 1.0;
        for _ in 0..100 {
            let (mut p1, mut p2) = (1.0, 0.0);
            for j in 1..=g {
                let p3 = p2;
                p2 = p1;
                p1 = ((2 * j - 1) as f64 * z * p2 - (j - 1) as f64 * p3) / j as f64;
            }
            pp = g as f64 * (z * p1 - p2) / (z * z - 1.0);
            let z1 = z;
            z = z1 - p1 / pp;
            if (z - z1).abs() < 1e-15 {
                break;
            }
        }
        x[i] = -z;
        x[g - 1 - i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * pp * pp);
        w[g - 1 - i] = w[i];
    }
    (x, w)
}

/// The band of `G = R_0^T R_0`: `G[i][k] = G_{i, i+k}` for `k < width`.
fn gram_band(r0: &BandQr, width: usize) -> Vec<f64> {
    let n = r0.size();
    let mut g = vec![0.0; n * width];
    for k in 0..n {
        let row = r0.r_row(k);
        let len = row.len().min(n - k);
        for a1 in 0..len {
            for a2 in a1..len {
                g[(k + a1) * width + a2 - a1] += row[a1] * row[a2];
            }
        }
    }
    g
}

struct Problem<'a> {
    r0: &'a BandQr,
    penalty: &'a [(usize, Vec<f64>)],
    gram: Vec<f64>,
    n: usize,
    p: usize,
    width: usize,
    dim: usize,
    n_eff: usize,
}

struct Fit {
    qr: BandQr,
    coef: Vec<f64>,
    rss: f64,
    dof: f64,
    gcv: f64,
}

impl Problem<'_> {
    /// The penalised fit at `lam`; `None` if its system is singular.
    fn evaluate(&self, lam: f64) -> Option<Fit> {
        let (n, d, w) = (self.n, self.dim, self.width);
        let mut qr = BandQr::new(n, w, d);
        let zeros = vec![0.0; d];
        let sl = lam.sqrt();
        let mut pi = 0;
        for i in 0..n {
            while pi < self.penalty.len() && self.penalty[pi].0 <= i {
                let (f, v) = &self.penalty[pi];
                if sl > 0.0 {
                    qr.add_row(*f, v, &zeros, sl);
                }
                pi += 1;
            }
            let row = self.r0.r_row(i);
            let len = row.len().min(n - i);
            qr.add_row(i, &row[..len], self.r0.qtb_row(i), 1.0);
        }
        if sl > 0.0 {
            for (f, v) in &self.penalty[pi..] {
                qr.add_row(*f, v, &zeros, sl);
            }
        }
        let coef = qr.solve().ok()?;
        // RSS = rss_0 + |z_0 - R_0 c|^2.
        let mut rss = self.r0.residual_sum_of_squares();
        for i in 0..n {
            let row = self.r0.r_row(i);
            let z = self.r0.qtb_row(i);
            for c in 0..d {
                let mut rc = 0.0;
                for (k, &r) in row.iter().enumerate().take(self.p + 1) {
                    if i + k < n {
                        rc += r * coef[(i + k) * d + c];
                    }
                }
                rss += (z[c] - rc) * (z[c] - rc);
            }
        }
        let sband = qr.inverse_band();
        let mut dof = 0.0;
        for i in 0..n {
            dof += sband[i * w] * self.gram[i * w];
            for k in 1..w.min(n - i) {
                dof += 2.0 * sband[i * w + k] * self.gram[i * w + k];
            }
        }
        let ne = self.n_eff as f64;
        let denom = ne - dof;
        let gcv = if denom > 1e-9 * ne {
            ne * rss / (d as f64 * denom * denom)
        } else {
            f64::INFINITY
        };
        Some(Fit {
            qr,
            coef,
            rss,
            dof,
            gcv,
        })
    }

    /// `(GCV, dof)` at `lam = scale 10^r` (infinite GCV if the system is singular).
    fn score(&self, r: f64, scale: f64) -> (f64, f64) {
        self.evaluate(scale * 10f64.powf(r))
            .map_or((f64::INFINITY, f64::NAN), |f| {
                if f.gcv.is_nan() {
                    (f64::INFINITY, f.dof)
                } else {
                    (f.gcv, f.dof)
                }
            })
    }

    /// `lam` minimising GCV: half-decade grid of `log10(lam / scale)` over `[-10, 10]`,
    /// `scale = tr(R_0^T R_0) / tr(D^T D)`, then golden-section search between the
    /// best grid point's neighbours.
    ///
    /// As `lam -> 0` with about as many coefficients as points, GCV's numerator and
    /// denominator vanish together and their ratio can undercut the true minimum
    /// (Wahba, *Spline Models for Observational Data*, 1990, section 4.9): an
    /// interpolating "fit", and rounding makes that region noisy. So where the grid has
    /// a local minimum with `dof <= 0.9 n`, only such minima and the grid's ends with
    /// `dof <= 0.9 n` compete; otherwise (e.g. noise-free data) the whole grid does.
    fn gcv_search(&self) -> f64 {
        let n = self.n;
        let tr_g: f64 = (0..n).map(|i| self.gram[i * self.width]).sum();
        let tr_p: f64 = self
            .penalty
            .iter()
            .map(|(_, v)| v.iter().map(|x| x * x).sum::<f64>())
            .sum();
        let scale = if tr_p > 0.0 && tr_g > 0.0 {
            tr_g / tr_p
        } else {
            1.0
        };
        let grid: Vec<f64> = (0..=40).map(|k| -10.0 + 0.5 * k as f64).collect();
        let evals: Vec<(f64, f64)> = grid.iter().map(|&r| self.score(r, scale)).collect();
        let scores: Vec<f64> = evals.iter().map(|e| e.0).collect();
        let last = grid.len() - 1;
        let cap = 0.9 * self.n_eff as f64;
        let sound = |i: usize| evals[i].1 <= cap;
        let interior: Vec<usize> = (1..last)
            .filter(|&i| scores[i] <= scores[i - 1] && scores[i] <= scores[i + 1])
            .filter(|&i| scores[i].is_finite() && sound(i))
            .collect();
        let lowest = |c: &[usize]| {
            c.iter().copied().fold(None, |b: Option<usize>, i| match b {
                Some(j) if scores[j] <= scores[i] => Some(j),
                _ => Some(i),
            })
        };
        let candidates: Vec<usize> = if interior.is_empty() {
            (0..=last).collect()
        } else {
            let mut c = interior;
            c.push(last);
            if sound(0) {
                c.push(0);
            }
            c
        };
        let best = lowest(&candidates).unwrap_or(0);
        let (mut lo, mut hi) = (
            grid[best.saturating_sub(1)],
            grid[(best + 1).min(grid.len() - 1)],
        );
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        let (mut f1, mut f2) = (self.score(x1, scale).0, self.score(x2, scale).0);
        while hi - lo > 1e-7 {
            if f1 <= f2 {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - g * (hi - lo);
                f1 = self.score(x1, scale).0;
            } else {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + g * (hi - lo);
                f2 = self.score(x2, scale).0;
            }
        }
        let r = if f1 <= f2 { x1 } else { x2 };
        let r = if scores[best] < f1.min(f2) {
            grid[best]
        } else {
            r
        };
        scale * 10f64.powf(r)
    }
}

#[cfg(test)]
mod tests {
    use super::gauss_legendre;

    #[test]
    fn gauss_legendre_is_exact() {
        for g in 1..8 {
            let (x, w) = gauss_legendre(g);
            for deg in 0..2 * g {
                let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg as i32)).sum();
                let exact = if deg % 2 == 1 {
                    0.0
                } else {
                    2.0 / (deg as f64 + 1.0)
                };
                assert!((q - exact).abs() < 1e-14, "g = {g}, deg = {deg}: {q}");
            }
        }
    }
}
