//! Arc length `L(u0, u1) = integral_{u0}^{u1} |C'(u)| du` and its inverse.
//!
//! The speed `|C'(u)|` is smooth inside each Bezier piece (knot span) and may only
//! lose smoothness at the knots, so the integral is taken piece by piece. On each
//! interval the 16-point Gauss-Legendre rule `G(a, b)` (Abramowitz & Stegun 25.4.29;
//! nodes computed here by Newton's method on `P_16`) is compared with the same rule on
//! the two halves, `G(a, m) + G(m, b)`; the difference is the error estimate of the
//! coarse value and an overestimate of the error of the fine one, which is kept.
//! Intervals whose estimate exceeds their share of `tol` (proportional to the
//! parameter width) are halved again (adaptive Gauss-Legendre quadrature: Davis &
//! Rabinowitz, *Methods of Numerical Integration*, 2nd ed., 6.2). A cusp (zero speed)
//! only costs more halvings near it. The reported error is the sum of the estimates;
//! an estimate already at the rounding level (`64 eps` of the value) ends the
//! halving, so `tol` below `~1e-15 L` is met only to rounding, which the reported
//! estimate then says.
//!
//! The inverse `u(s)` solves `L(a, u) = s` by Newton's method with bisection as a
//! safeguard, `dL/du = |C'(u)|`, inside the accepted interval that holds `s` (whose
//! partial lengths are taken by one Gauss-Legendre rule on the stretch `[start, u]`).

use std::sync::OnceLock;

use super::piece::{Piece, Work};
use super::{check_in_domain, check_tol, norm, ParamCurve};
use crate::error::{Error, ErrorKind, Result};

/// The arc length and its error estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcLength {
    /// The length (negative if the range runs backwards).
    pub value: f64,
    /// The estimated absolute error: the sum over the accepted intervals of
    /// `|G(a, m) + G(m, b) - G(a, b)|` (at least `2 eps` of each interval's length),
    /// normally far above the true error.
    pub error: f64,
}

const ORDER: usize = 16;
const MAX_DEPTH: usize = 48;

/// 16-point Gauss-Legendre nodes and weights on `[-1, 1]`.
fn gauss_legendre() -> &'static ([f64; ORDER], [f64; ORDER]) {
    static RULE: OnceLock<([f64; ORDER], [f64; ORDER])> = OnceLock::new();
    RULE.get_or_init(|| {
        let n = ORDER;
        let mut x = [0.0; ORDER];
        let mut w = [0.0; ORDER];
        for i in 0..n {
            // Tricomi's initial guess, then Newton on P_n (Press et al., Numerical
            // Recipes, 3rd ed., 4.6 `gauleg`).
            let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, 0.0);
                for j in 0..n {
                    let p2 = p1;
                    p1 = p0;
                    p0 = ((2 * j + 1) as f64 * z * p1 - j as f64 * p2) / (j + 1) as f64;
                }
                dp = n as f64 * (z * p0 - p1) / (z * z - 1.0);
                let dz = p0 / dp;
                z -= dz;
                if dz.abs() <= 1e-16 {
                    break;
                }
            }
            x[i] = z;
            w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        }
        (x, w)
    })
}

/// Speed integrals on one piece.
struct Integrator<'a> {
    piece: &'a Piece,
    work: Work,
    out: Vec<f64>,
    /// For a polynomial piece of degree `n >= 1`, its hodograph with respect to the
    /// curve parameter: the Bezier points `n (p_{i+1} - p_i) / (end - start)` of `C'`
    /// (Farin, 5th ed., 5.3), so that the speed is one de Casteljau run of degree
    /// `n - 1` instead of the general derivative triangle.
    hodograph: Vec<f64>,
    /// The largest hodograph point's norm: `|C'| <= S` on the piece, and the rounding
    /// of an evaluated speed is a few ulps of `S`, not of the speed (near a cusp the
    /// speed is a difference of much larger numbers).
    speed_scale: f64,
}

impl<'a> Integrator<'a> {
    fn new(piece: &'a Piece) -> Self {
        let (d, n) = (piece.dim(), piece.degree());
        let mut hodograph = Vec::new();
        if !piece.is_rational() && n >= 1 {
            let scale = n as f64 / (piece.end - piece.start);
            for i in 0..n {
                for c in 0..d {
                    hodograph.push(scale * (piece.ctrl(i + 1, c) - piece.ctrl(i, c)));
                }
            }
        }
        let speed_scale = hodograph
            .chunks_exact(d.max(1))
            .map(norm)
            .fold(0.0f64, f64::max);
        Integrator {
            piece,
            work: Work::default(),
            out: vec![0.0; 2 * d],
            hodograph,
            speed_scale,
        }
    }

    fn speed(&mut self, u: f64) -> f64 {
        let t = self.piece.local(u);
        let d = self.piece.dim();
        if self.hodograph.is_empty() {
            self.piece.derivs(t, 1, &mut self.work, &mut self.out);
            return norm(&self.out[d..]);
        }
        // de Casteljau on the hodograph, in a scratch copy.
        let a = &mut self.out;
        a.clear();
        a.extend_from_slice(&self.hodograph);
        let m = a.len() / d;
        for level in 1..m {
            for i in 0..m - level {
                for c in 0..d {
                    let (x, y) = (a[i * d + c], a[(i + 1) * d + c]);
                    a[i * d + c] = x + t * (y - x);
                }
            }
        }
        norm(&a[..d])
    }

    /// `G(a, b)`.
    fn rule(&mut self, a: f64, b: f64) -> f64 {
        let (x, w) = gauss_legendre();
        let (h, m) = (0.5 * (b - a), 0.5 * (a + b));
        let mut s = 0.0;
        for i in 0..ORDER {
            s += w[i] * self.speed(m + h * x[i]);
        }
        s * h
    }

    /// Adaptive integral on `[a, b]` to `tol`; accepted intervals go to `leaves` as
    /// `(start, end, length)`.
    fn adaptive(
        &mut self,
        a: f64,
        b: f64,
        tol: f64,
        mut leaves: Option<&mut Vec<(f64, f64, f64)>>,
    ) -> (f64, f64) {
        let (mut value, mut error) = (0.0, 0.0);
        let whole = self.rule(a, b);
        let mut stack = vec![(a, b, whole, tol, 0usize)];
        while let Some((a, b, q, tl, depth)) = stack.pop() {
            let m = 0.5 * (a + b);
            let (ql, qr) = (self.rule(a, m), self.rule(m, b));
            let e = (ql + qr - q).abs();
            // The rounding level: of the values, and of the speeds' own evaluation over
            // the interval (which does not shrink relative to the value near a cusp,
            // where halving would otherwise go on to the depth limit everywhere in the
            // cusp's rounding neighbourhood: 2^48 intervals).
            let noise = self.speed_scale * (b - a);
            let rounding = 64.0 * f64::EPSILON * (ql.abs() + qr.abs()).max(noise);
            // A non-finite estimate (a speed that overflows) cannot shrink by halving.
            if e <= tl || e <= rounding || depth >= MAX_DEPTH || !(a < m && m < b) || !e.is_finite()
            {
                value += ql + qr;
                // Never below the rounding of the sum itself.
                error += e.max(2.0 * f64::EPSILON * (ql.abs() + qr.abs()).max(noise));
                if let Some(l) = leaves.as_deref_mut() {
                    l.push((a, m, ql));
                    l.push((m, b, qr));
                }
            } else {
                stack.push((m, b, qr, 0.5 * tl, depth + 1));
                stack.push((a, m, ql, 0.5 * tl, depth + 1));
            }
        }
        (value, error)
    }
}

/// `L(u0, u1)` over the pieces, each sharing `tol` by its parameter width.
fn integrate(
    pieces: &[Piece],
    u0: f64,
    u1: f64,
    tol: f64,
    mut leaves: Option<&mut Vec<(f64, f64, f64)>>,
) -> ArcLength {
    let (mut value, mut error) = (0.0, 0.0);
    let width = u1 - u0;
    for piece in pieces {
        let (a, b) = (piece.start.max(u0), piece.end.min(u1));
        if a >= b {
            continue;
        }
        let share = if width > 0.0 {
            tol * (b - a) / width
        } else {
            tol
        };
        let (v, e) = Integrator::new(piece).adaptive(a, b, share, leaves.as_deref_mut());
        value += v;
        error += e;
    }
    ArcLength { value, error }
}

pub(crate) fn length<C: ParamCurve + ?Sized>(
    curve: &C,
    range: Option<(f64, f64)>,
    tol: f64,
) -> Result<ArcLength> {
    check_tol("tol", tol)?;
    let domain = curve.domain();
    let (u0, u1) = range.unwrap_or(domain);
    check_in_domain("u0", u0, domain)?;
    check_in_domain("u1", u1, domain)?;
    let pieces = curve.pieces()?;
    if u1 < u0 {
        let r = finite_length(integrate(&pieces, u1, u0, tol, None))?;
        return Ok(ArcLength {
            value: -r.value,
            error: r.error,
        });
    }
    finite_length(integrate(&pieces, u0, u1, tol, None))
}

/// The length, or an error if it (or its estimate) overflows `f64`: a curve whose
/// coordinates come near `1e308` may be longer than any `f64`.
fn finite_length(r: ArcLength) -> Result<ArcLength> {
    if r.value.is_finite() && r.error.is_finite() {
        return Ok(r);
    }
    Err(Error::Unrepresentable {
        argument: "curve",
        what: "must have an arc length that float64 holds",
        value: if r.value.is_finite() {
            r.error
        } else {
            r.value
        },
        kind: crate::ErrorKind::ControlPoint,
    })
}

/// The accepted intervals of the whole domain with their cumulative lengths.
struct Table {
    pieces: Vec<Piece>,
    /// `(start, end, length before start)`.
    leaves: Vec<(f64, f64, f64)>,
    total: f64,
    domain: (f64, f64),
}

impl Table {
    fn new<C: ParamCurve + ?Sized>(curve: &C, tol: f64) -> Result<Table> {
        let pieces = curve.pieces()?;
        let domain = curve.domain();
        let mut raw = Vec::new();
        finite_length(integrate(&pieces, domain.0, domain.1, tol, Some(&mut raw)))?;
        let mut leaves = Vec::with_capacity(raw.len());
        let mut cum = 0.0;
        for (a, b, l) in raw {
            leaves.push((a, b, cum));
            cum += l;
        }
        Ok(Table {
            pieces,
            leaves,
            total: cum,
            domain,
        })
    }

    /// The parameter at arc length `s` in `[0, total]`: Newton on `L(start, u) = target`
    /// in the leaf holding `s`, bisection-safeguarded, until the residual is `<= tol`.
    fn param(&self, s: f64, tol: f64) -> f64 {
        if s <= 0.0 {
            return self.domain.0;
        }
        // Within rounding of the total (a length computed by another call, to another
        // tolerance, differs from it by a few ulps): the end itself.
        if s >= self.total * (1.0 - 4.0 * f64::EPSILON) {
            return self.domain.1;
        }
        let k = self.leaves.partition_point(|l| l.2 <= s).saturating_sub(1);
        let (a, b, cum) = self.leaves[k];
        let target = s - cum;
        let piece = &self.pieces[super::piece::locate(&self.pieces, 0.5 * (a + b))];
        let mut integ = Integrator::new(piece);
        let (mut lo, mut hi) = (a, b);
        let leaf_len = integ.rule(a, b);
        let mut u = a + (b - a) * (target / leaf_len).clamp(0.0, 1.0);
        for _ in 0..100 {
            let f = integ.rule(a, u) - target;
            if f.abs() <= tol {
                break;
            }
            if f < 0.0 {
                lo = u;
            } else {
                hi = u;
            }
            let v = integ.speed(u);
            let mut next = if v > 0.0 { u - f / v } else { f64::NAN };
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if next == u || hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(lo.abs()) {
                break;
            }
            u = next;
        }
        u
    }
}

pub(crate) fn param_at_length<C: ParamCurve + ?Sized>(
    curve: &C,
    s: &[f64],
    tol: f64,
) -> Result<Vec<f64>> {
    check_tol("tol", tol)?;
    crate::validate::finite("s", crate::ErrorKind::Parameter, s)?;
    let table = Table::new(curve, 0.5 * tol)?;
    let slack = tol + 8.0 * f64::EPSILON * table.total;
    if let Some(i) = s
        .iter()
        .position(|&x| x < -slack || x > table.total + slack)
    {
        return Err(Error::LengthOutOfRange {
            index: i,
            value: s[i],
            total: table.total,
        });
    }
    Ok(s.iter().map(|&x| table.param(x, 0.5 * tol)).collect())
}

pub(crate) fn sample_equal_length<C: ParamCurve + ?Sized>(
    curve: &C,
    n: usize,
    tol: f64,
) -> Result<Vec<f64>> {
    check_tol("tol", tol)?;
    if n < 2 {
        return Err(Error::TooSmall {
            argument: "n",
            min: 2,
            got: n,
            purpose: "(both ends are samples)",
            kind: ErrorKind::Parameter,
        });
    }
    crate::validate::values_for("n", n, "the number of parameters", &[n])?;
    let table = Table::new(curve, 0.5 * tol)?;
    let mut out: Vec<f64> = (0..n)
        .map(|k| table.param(table.total * k as f64 / (n - 1) as f64, 0.5 * tol))
        .collect();
    out[0] = table.domain.0;
    out[n - 1] = table.domain.1;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_degree_31() {
        let (x, w) = gauss_legendre();
        let sum_w: f64 = w.iter().sum();
        assert!((sum_w - 2.0).abs() < 1e-14);
        // integral of t^30 over [-1, 1] is 2/31.
        let s: f64 = x.iter().zip(w).map(|(x, w)| w * x.powi(30)).sum();
        assert!((s - 2.0 / 31.0).abs() < 1e-15, "{s}");
    }
}
