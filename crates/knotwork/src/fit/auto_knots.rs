//! Smoothing with automatic knots: the spline with as few knots as it takes for its
//! residual to reach `s` (Dierckx, *Curve and Surface Fitting with Splines*, Oxford
//! 1993, ch. 5: the algorithm of FITPACK's `curfit` / `parcur`, scipy's `splrep` /
//! `splprep` with `s > 0`), written anew on knotwork's banded QR.
//!
//! 1. Knots: start from none inside the domain (the least-squares polynomial). While
//!    the least-squares spline's residual `fp` exceeds `s`, add knots at data points
//!    in the middle of the knot intervals with the largest residual sums, as many as
//!    the residual's decrease so far predicts (section 5.2.2; FITPACK's `fpknot`).
//!    With as many knots as points it interpolates (the knots of section 5.1).
//! 2. Smoothing: on the knots reached (where `fp < s`), minimise the discontinuity
//!    jumps of the `degree`-th derivative at the interior knots (`fpdisc`) subject to
//!    the residual `s`: the stacked system `[W^(1/2) B; D / p]` for a parameter `p`,
//!    with `F(p) = s` found by rational interpolation (section 5.2.4, `fprati`).
//!
//! The residual is knotwork's `sum_k w_k |Q_k - C(u_k)|^2`: FITPACK's weight `w_k` is
//! the square root of knotwork's.

use super::banded::BandQr;
use super::params::schoenberg_whitney_error;
use super::{check_data, check_weights, ill_conditioned, open_parameters, Parameters};
use crate::basis::{derivatives_into, nonzero_into, BasisScratch};
use crate::error::{Error, ErrorKind, Result};
use crate::knots::{KnotVector, SpanCursor};
use crate::BSpline;

/// FITPACK's relative tolerance on the residual: `|fp - s| <= 0.001 s` is reached.
const TOL: f64 = 0.001;
/// The most rational-interpolation steps for `p` (FITPACK's `maxit`).
const MAX_ITER: usize = 20;

/// Options of [`smooth_to_residual`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AutoKnots {
    /// The parameters of the points (default: chord length).
    pub parameters: Parameters,
    /// One non-negative weight per point (default: all 1).
    pub weights: Option<Vec<f64>>,
    /// The residual sum of squares to reach, `s >= 0` (`0`: interpolation).
    pub s: f64,
    /// The most knots allowed (FITPACK's `nest`; default `n_points + degree + 1`, the
    /// interpolant's).
    pub max_knots: Option<usize>,
}

/// How [`smooth_to_residual`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reached {
    /// The residual is `s` within `0.001 s` (FITPACK's `ier = 0`).
    Residual,
    /// The least-squares polynomial (no interior knot) already has a residual at most
    /// `s` (`ier = -2`).
    Polynomial,
    /// Every point is a knot: the interpolant (`ier = -1`; also `s = 0`).
    Interpolant,
}

/// The result of [`smooth_to_residual`].
#[derive(Debug, Clone, PartialEq)]
pub struct AutoSmoothed {
    /// The curve.
    pub curve: BSpline,
    /// Its residual `sum_k w_k |Q_k - C(u_k)|^2`.
    pub rss: f64,
    /// The smoothing parameter `p` of the last step (infinite for a least-squares
    /// spline: the polynomial or the interpolant).
    pub p: f64,
    /// How it ended.
    pub reached: Reached,
}

/// The checked data of a fit.
struct Data<'a> {
    q: &'a [f64],
    s: f64,
    dim: usize,
    u: &'a [f64],
    w: Option<&'a [f64]>,
    k: usize,
}

/// A least-squares fit on given knots: the triangular factor, the coefficients and
/// each point's weighted squared residual.
struct Lsq {
    qr: BandQr,
    coef: Vec<f64>,
    residuals: Vec<f64>,
}

impl Lsq {
    fn fp(&self) -> f64 {
        self.residuals.iter().sum()
    }
}

/// The B-spline of degree `degree` with automatically placed knots whose residual
/// `sum_k w_k |Q_k - C(u_k)|^2` is `s` (within `0.001 s`), the smoothest such spline
/// on its knots in Dierckx's sense (least discontinuity of the `degree`-th derivative),
/// with no more knots than the residual needs. See the module documentation.
///
/// Errors: `s` negative or not finite; `degree < 1`; fewer than `degree + 1` points;
/// `max_knots` below `2 degree + 2`, or too few to reach `s`
/// ([`Error::ResidualNotReached`]); parameters or knots for which the least-squares
/// system is singular (a basis function without data: duplicate parameters) or
/// ill-conditioned, with the cause, as [`super::least_squares`] reports it.
///
/// ```
/// use knotwork::fit::{smooth_to_residual, AutoKnots, Parameters};
/// // y = x^2 sampled at 11 points: a quadratic with no interior knot fits exactly.
/// let x: Vec<f64> = (0..11).map(|i| i as f64 / 10.0).collect();
/// let y: Vec<f64> = x.iter().map(|v| v * v).collect();
/// let opts = AutoKnots { parameters: Parameters::Given(x), s: 1e-6, ..Default::default() };
/// let fit = smooth_to_residual(&y, 1, 2, &opts).unwrap();
/// assert_eq!(fit.curve.knots().len(), 6);
/// assert!(fit.rss < 1e-20);
/// ```
pub fn smooth_to_residual(
    points: &[f64],
    dim: usize,
    degree: usize,
    options: &AutoKnots,
) -> Result<AutoSmoothed> {
    let m = check_data(points, dim)?;
    let k = degree;
    if k == 0 {
        return Err(Error::DegreeTooLow {
            argument: "degree",
            degree: 0,
            min: 1,
            purpose: "for smoothing with automatic knots",
        });
    }
    if m < k + 1 {
        return Err(Error::TooFewForDegree {
            degree: k,
            min: k + 1,
            got: m,
            what: "smoothing with automatic knots",
            noun: "points",
        });
    }
    let s = options.s;
    if !(s.is_finite() && s >= 0.0) {
        return Err(Error::NotPositive {
            argument: "s",
            value: s,
            zero_allowed: true,
        });
    }
    let u = open_parameters(points, dim, m, &options.parameters, false)?;
    if let Some(w) = &options.weights {
        check_weights(w, m)?;
    }
    let nmin = 2 * k + 2;
    let nmax = m + k + 1;
    let nest = options.max_knots.unwrap_or(nmax).min(nmax);
    if nest < nmin {
        return Err(Error::TooSmall {
            argument: "max_knots",
            min: nmin,
            got: nest,
            purpose: "(the knots of a polynomial: degree + 1 at each end)",
            kind: ErrorKind::Parameter,
        });
    }
    let data = Data {
        q: points,
        s,
        dim,
        u: &u,
        w: options.weights.as_deref(),
        k,
    };
    let found = data.place_knots(nest)?;
    data.finish(found)
}

/// What the knot placement ends with.
enum Found {
    /// A least-squares spline that is the answer (polynomial or interpolant).
    Final(Vec<f64>, Lsq, Reached),
    /// Knots whose least-squares residual is below `s`, and the polynomial's residual.
    Smooth(Vec<f64>, Lsq, f64),
}

impl Data<'_> {
    fn m(&self) -> usize {
        self.u.len()
    }

    /// `k + 1` copies of each end around `interior`.
    fn knots(&self, interior: &[f64]) -> Vec<f64> {
        let (a, b) = (self.u[0], self.u[self.m() - 1]);
        let mut t = vec![a; self.k + 1];
        t.extend_from_slice(interior);
        t.extend(std::iter::repeat_n(b, self.k + 1));
        t
    }

    /// The interior knots of the interpolant (Dierckx, section 5.1; `fpcurf` for
    /// `s = 0`): at the points for odd degree, between them for even.
    fn interpolation_knots(&self) -> Vec<f64> {
        let (k, x) = (self.k, self.u);
        let half = k / 2;
        (0..self.m() - k - 1)
            .map(|l| {
                let j = half + 1 + l;
                if k % 2 == 1 {
                    x[j]
                } else {
                    0.5 * (x[j] + x[j - 1])
                }
            })
            .collect()
    }

    /// Phase 1: knots added until the least-squares residual is below `s`.
    fn place_knots(&self, nest: usize) -> Result<Found> {
        let (k, m, s) = (self.k, self.m(), self.s);
        let nmax = m + k + 1;
        let acc = TOL * s;
        if s == 0.0 && nest == nmax {
            let interior = self.interpolation_knots();
            let fit = self.least_squares(&self.knots(&interior))?;
            return Ok(Found::Final(interior, fit, Reached::Interpolant));
        }
        let mut interior: Vec<f64> = Vec::new();
        let mut nrdata = vec![m.saturating_sub(2)];
        let (mut fp0, mut fpold, mut nplus) = (0.0, 0.0, 0usize);
        loop {
            let t = self.knots(&interior);
            let n = t.len();
            let fit = self.least_squares(&t)?;
            let fp = fit.fp();
            if interior.is_empty() {
                fp0 = fp;
            }
            let fpms = fp - s;
            if fpms.abs() < acc || fpms < 0.0 {
                return Ok(if interior.is_empty() {
                    Found::Final(interior, fit, Reached::Polynomial)
                } else if fpms.abs() < acc {
                    Found::Final(interior, fit, Reached::Residual)
                } else {
                    Found::Smooth(interior, fit, fp0)
                });
            }
            if n == nmax {
                return Ok(Found::Final(interior, fit, Reached::Interpolant));
            }
            if n >= nest {
                return Err(Error::ResidualNotReached {
                    s,
                    rss: fp,
                    knots: n,
                });
            }
            // How many knots to add (fpcurf): one at first, then as many as the
            // residual's last decrease predicts, at most twice as many as last time.
            nplus = if interior.is_empty() {
                1
            } else {
                let mut npl1 = nplus * 2;
                if fpold - fp > acc {
                    npl1 = (nplus as f64 * fpms / (fpold - fp)) as usize;
                }
                (nplus * 2).min(npl1.max(nplus / 2).max(1))
            };
            fpold = fp;
            let mut fpint = self.interval_sums(&interior, &fit.residuals);
            for _ in 0..nplus {
                if !self.add_knot(&mut interior, &mut fpint, &mut nrdata) {
                    break;
                }
                let n = interior.len() + 2 * k + 2;
                if n == nmax {
                    let interior = self.interpolation_knots();
                    let fit = self.least_squares(&self.knots(&interior))?;
                    return Ok(Found::Final(interior, fit, Reached::Interpolant));
                }
                if n >= nest {
                    break;
                }
            }
        }
    }

    /// The residual sum of each knot interval; a point at a knot counts half in each
    /// of its two intervals (fpcurf).
    fn interval_sums(&self, interior: &[f64], residuals: &[f64]) -> Vec<f64> {
        let mut fpint = vec![0.0; interior.len() + 1];
        let (mut j, mut part) = (0, 0.0);
        for (i, &term) in residuals.iter().enumerate() {
            let new = j < interior.len() && self.u[i] >= interior[j];
            part += term;
            if new {
                fpint[j] = part - 0.5 * term;
                part = 0.5 * term;
                j += 1;
            }
        }
        fpint[j] = part;
        fpint
    }

    /// One knot at the data point in the middle of the interval with the largest
    /// residual sum among those with points inside (FITPACK's `fpknot`); the sums and
    /// counts of the two halves follow in proportion. `false` if no interval has a
    /// point inside.
    fn add_knot(
        &self,
        interior: &mut Vec<f64>,
        fpint: &mut Vec<f64>,
        nrdata: &mut Vec<usize>,
    ) -> bool {
        let mut best: Option<(usize, usize)> = None; // (interval, its first data index)
        let mut fpmax = 0.0;
        let mut begin = 0;
        for j in 0..nrdata.len() {
            if nrdata[j] > 0 && (best.is_none() || fpint[j] > fpmax) {
                fpmax = fpint[j];
                best = Some((j, begin));
            }
            begin += nrdata[j] + 1;
        }
        let Some((j, begin)) = best else {
            return false;
        };
        let count = nrdata[j];
        let half = count / 2 + 1;
        interior.insert(j, self.u[begin + half]);
        nrdata[j] = half - 1;
        nrdata.insert(j + 1, count - half);
        fpint[j] = fpmax * (half - 1) as f64 / count as f64;
        fpint.insert(j + 1, fpmax * (count - half) as f64 / count as f64);
        true
    }

    /// The weighted least-squares spline on the knots `t`: `Err` (naming the basis
    /// function without data) where the system is singular.
    fn least_squares(&self, t: &[f64]) -> Result<Lsq> {
        let (k, d) = (self.k, self.dim);
        let n = t.len() - k - 1;
        let (rows, spans) = self.design(t);
        let mut qr = BandQr::new(n, k + 1, d);
        for (i, &span) in spans.iter().enumerate() {
            let w = self.w.map_or(1.0, |w| w[i]);
            if w > 0.0 {
                let row = &rows[i * (k + 1)..(i + 1) * (k + 1)];
                qr.add_row(span - k, row, &self.q[i * d..(i + 1) * d], w.sqrt());
            }
        }
        let coef = qr.solve().map_err(|j| {
            schoenberg_whitney_error(
                t,
                k,
                j,
                "no weighted point reaches it (repeated parameters?)",
            )
        })?;
        let residuals = self.residuals(&coef, &rows, &spans);
        Ok(Lsq {
            qr,
            coef,
            residuals,
        })
    }

    /// Each point's weighted squared residual `w_i |Q_i - C(u_i)|^2`.
    fn residuals(&self, coef: &[f64], rows: &[f64], spans: &[usize]) -> Vec<f64> {
        let (k, d) = (self.k, self.dim);
        (0..self.m())
            .map(|i| {
                let w = self.w.map_or(1.0, |w| w[i]);
                let row = &rows[i * (k + 1)..(i + 1) * (k + 1)];
                let first = spans[i] - k;
                (0..d)
                    .map(|c| {
                        let value: f64 = (0..=k).map(|j| row[j] * coef[(first + j) * d + c]).sum();
                        let r = self.q[i * d + c] - value;
                        w * r * r
                    })
                    .sum::<f64>()
            })
            .collect()
    }

    /// Phase 2 and the result.
    fn finish(&self, found: Found) -> Result<AutoSmoothed> {
        let (interior, fit, p, reached) = match found {
            Found::Final(interior, fit, reached) => (interior, fit, f64::INFINITY, reached),
            Found::Smooth(interior, fit, fp0) => {
                let (fit, p) = self.smooth(&interior, fit, fp0)?;
                (interior, fit, p, Reached::Residual)
            }
        };
        let cond = fit.qr.condition();
        if !super::well_conditioned(cond) {
            return Err(ill_conditioned(
                "smoothing",
                cond,
                &format!(
                    "the knots leave some basis function almost without data, or {}",
                    super::closest_parameters(self.u)
                ),
            ));
        }
        let rss = fit.fp();
        let curve = BSpline::new(
            KnotVector::new(self.knots(&interior))?,
            fit.coef,
            self.dim,
            self.k,
        )?;
        Ok(AutoSmoothed {
            curve,
            rss,
            p,
            reached,
        })
    }

    /// Rows of the `k`-th derivative's jumps at the interior knots, `(first column,
    /// k + 2 values)`, scaled as FITPACK's `fpdisc` scales them (by `1 / (k! fac^k)`,
    /// `fac` the number of intervals over the domain's length) so that `p` means what
    /// it means there.
    fn jump_rows(&self, t: &[f64]) -> Vec<(usize, Vec<f64>)> {
        let k = self.k;
        let n = t.len() - k - 1;
        let intervals = (n - k) as f64;
        let fac = intervals / (t[n] - t[k]);
        let fact: f64 = (1..=k).map(|i| i as f64).product();
        let scale = 1.0 / (fact * fac.powi(k as i32));
        let mut s = BasisScratch::new(k);
        let mut left = vec![0.0; (k + 1) * (k + 1)];
        let mut right = vec![0.0; (k + 1) * (k + 1)];
        (k + 1..n)
            .map(|j| {
                // Knot t_j: the spans j - 1 and j; the k-th derivative is constant on each.
                let (a, b, c) = (t[j - 1], t[j], t[j + 1]);
                derivatives_into(t, j - 1, 0.5 * (a + b), k, k, &mut left, &mut s);
                derivatives_into(t, j, 0.5 * (b + c), k, k, &mut right, &mut s);
                let (l, r) = (&left[k * (k + 1)..], &right[k * (k + 1)..]);
                // Functions j - k - 1 .. j: left covers the first k + 1, right the last.
                let row = (0..k + 2)
                    .map(|i| {
                        let on_right = if i >= 1 { r[i - 1] } else { 0.0 };
                        let on_left = if i <= k { l[i] } else { 0.0 };
                        (on_right - on_left) * scale
                    })
                    .collect();
                (j - k - 1, row)
            })
            .collect()
    }

    /// The fit on the knots `interior` whose residual is `s` (within `0.001 s`):
    /// `p` from FITPACK's iteration (fpcurf, labels 250-360: bracket the root of
    /// `F(p) = s` between `p1` (residual above `s`) and `p3` (below), step by
    /// rational interpolation).
    fn smooth(&self, interior: &[f64], lsq: Lsq, fp0: f64) -> Result<(Lsq, f64)> {
        let (k, s) = (self.k, self.s);
        let t = self.knots(interior);
        let nk1 = t.len() - k - 1;
        let jumps = self.jump_rows(&t);
        let (rows, spans) = self.design(&t);
        let acc = TOL * s;
        let r0 = &lsq.qr;
        let (mut p1, mut f1) = (0.0, fp0 - s);
        let (mut p3, mut f3) = (-1.0, lsq.fp() - s);
        let diagonal: f64 = (0..nk1).map(|i| r0.r_row(i)[0].abs()).sum();
        let mut p = nk1 as f64 / diagonal;
        let (mut ich1, mut ich3) = (false, false);
        let fail = |rss: f64| Error::ResidualNotReached {
            s,
            rss,
            knots: t.len(),
        };
        for iter in 1..=MAX_ITER {
            let qr = self.penalized(r0, &jumps, 1.0 / p, nk1);
            let coef = qr.solve().map_err(|_| fail(f64::NAN))?;
            let residuals = self.residuals(&coef, &rows, &spans);
            let fp: f64 = residuals.iter().sum();
            let f2 = fp - s;
            if f2.abs() < acc {
                return Ok((
                    Lsq {
                        qr,
                        coef,
                        residuals,
                    },
                    p,
                ));
            }
            if iter == MAX_ITER {
                return Err(fail(fp));
            }
            let p2 = p;
            if !ich3 {
                if f2 - f3 <= acc {
                    // The first p was too large.
                    (p3, f3) = (p2, f2);
                    p *= CON4;
                    if p <= p1 {
                        p = p1 * CON9 + p2 * CON1;
                    }
                    continue;
                }
                ich3 = f2 < 0.0;
            }
            if !ich1 {
                if f1 - f2 <= acc {
                    // The first p was too small.
                    (p1, f1) = (p2, f2);
                    p /= CON4;
                    if p3 >= 0.0 && p >= p3 {
                        p = p2 * CON1 + p3 * CON9;
                    }
                    continue;
                }
                ich1 = f2 > 0.0;
            }
            if f2 >= f1 || f2 <= f3 {
                return Err(fail(fp));
            }
            let (mut lo, mut hi) = ((p1, f1), (p3, f3));
            p = rational_step(&mut lo, (p2, f2), &mut hi);
            ((p1, f1), (p3, f3)) = (lo, hi);
            if !(p.is_finite() && p > 0.0) {
                return Err(fail(fp));
            }
        }
        Err(fail(f64::NAN))
    }

    /// Each point's basis row and span on the knots `t`.
    fn design(&self, t: &[f64]) -> (Vec<f64>, Vec<usize>) {
        let (k, m) = (self.k, self.m());
        let n = t.len() - k - 1;
        let mut s = BasisScratch::new(k);
        let mut rows = vec![0.0; m * (k + 1)];
        let mut spans = vec![0usize; m];
        let mut cursor = SpanCursor::new(k, n - 1);
        for i in 0..m {
            spans[i] = cursor.find(t, self.u[i]);
            let row = &mut rows[i * (k + 1)..(i + 1) * (k + 1)];
            nonzero_into(t, spans[i], self.u[i], k, row, &mut s);
        }
        (rows, spans)
    }

    /// `[R_0; D / p]` reduced: the data's triangle with the jump rows, weighted
    /// `pinv = 1 / p`, rotated in (in order of first column, as the band needs).
    fn penalized(&self, r0: &BandQr, jumps: &[(usize, Vec<f64>)], pinv: f64, n: usize) -> BandQr {
        let (k, d) = (self.k, self.dim);
        let mut qr = BandQr::new(n, k + 2, d);
        let zeros = vec![0.0; d];
        let mut next = 0;
        for i in 0..n {
            while next < jumps.len() && jumps[next].0 <= i {
                qr.add_row(jumps[next].0, &jumps[next].1, &zeros, pinv);
                next += 1;
            }
            let row = r0.r_row(i);
            qr.add_row(i, &row[..row.len().min(n - i)], r0.qtb_row(i), 1.0);
        }
        for (first, row) in &jumps[next..] {
            qr.add_row(*first, row, &zeros, pinv);
        }
        qr
    }
}

/// FITPACK's step constants (fpcurf): `con1 = 0.1`, `con9 = 0.9`, `con4 = 0.04`.
const CON1: f64 = 0.1;
const CON9: f64 = 0.9;
const CON4: f64 = 0.04;

/// The zero of the rational function `r(p) = (u p + v) / (p + w)` through
/// `(p1, f1), (p2, f2), (p3, f3)` (`p3 < 0`: at infinity), and the bracket updated so
/// that `f1 > 0 > f3` (Dierckx, section 5.2.4; FITPACK's `fprati`).
fn rational_step(lo: &mut (f64, f64), mid: (f64, f64), hi: &mut (f64, f64)) -> f64 {
    let ((p1, f1), (p2, f2), (p3, f3)) = (*lo, mid, *hi);
    let p = if p3 > 0.0 {
        let h1 = f1 * (f2 - f3);
        let h2 = f2 * (f3 - f1);
        let h3 = f3 * (f1 - f2);
        -(p1 * p2 * h3 + p2 * p3 * h1 + p3 * p1 * h2) / (p1 * h1 + p2 * h2 + p3 * h3)
    } else {
        (p1 * (f1 - f3) * f2 - p2 * (f2 - f3) * f1) / ((f1 - f2) * f3)
    };
    if f2 < 0.0 {
        *hi = mid;
    } else {
        *lo = mid;
    }
    p
}

#[cfg(test)]
mod tests {
    use super::{rational_step, smooth_to_residual, AutoKnots, Reached};
    use crate::fit::Parameters;

    #[test]
    fn rational_step_finds_the_zero_of_a_rational_function() {
        // r(p) = (1 - p) / (p + 1): r(0) = 1, r(3) = -1/2, r(inf) = -1; zero at p = 1.
        let r = |p: f64| (1.0 - p) / (p + 1.0);
        let (mut lo, mut hi) = ((0.0, r(0.0)), (-1.0, -1.0));
        let p = rational_step(&mut lo, (3.0, r(3.0)), &mut hi);
        assert!((p - 1.0).abs() < 1e-15, "{p}");
        assert_eq!(hi, (3.0, -0.5));
    }

    fn data() -> (Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (0..30).map(|i| i as f64 / 29.0).collect();
        // A smooth signal with a deterministic wiggle standing in for noise.
        let y = x
            .iter()
            .enumerate()
            .map(|(i, v)| (6.0 * v).sin() + 0.05 * (((i * 7919) % 13) as f64 / 6.0 - 1.0))
            .collect();
        (x, y)
    }

    #[test]
    fn zero_s_interpolates_and_large_s_is_a_polynomial() {
        let (x, y) = data();
        let opts = |s| AutoKnots {
            parameters: Parameters::Given(x.clone()),
            s,
            ..Default::default()
        };
        let exact = smooth_to_residual(&y, 1, 3, &opts(0.0)).unwrap();
        assert_eq!(exact.reached, Reached::Interpolant);
        for (u, v) in x.iter().zip(&y) {
            assert!((exact.curve.point(*u).unwrap()[0] - v).abs() < 1e-10);
        }
        let poly = smooth_to_residual(&y, 1, 3, &opts(1e6)).unwrap();
        assert_eq!(
            (poly.reached, poly.curve.knots().len()),
            (Reached::Polynomial, 8)
        );
    }

    #[test]
    fn residual_is_reached_within_fitpacks_tolerance() {
        let (x, y) = data();
        let s = 0.02;
        let opts = AutoKnots {
            parameters: Parameters::Given(x.clone()),
            s,
            ..Default::default()
        };
        let fit = smooth_to_residual(&y, 1, 3, &opts).unwrap();
        let rss: f64 = x
            .iter()
            .zip(&y)
            .map(|(u, v)| (fit.curve.point(*u).unwrap()[0] - v).powi(2))
            .sum();
        assert_eq!(fit.reached, Reached::Residual);
        assert!((rss - s).abs() <= 1e-3 * s, "{rss}");
        assert!(fit.p.is_finite() && fit.p > 0.0);
    }
}
