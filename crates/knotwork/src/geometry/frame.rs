//! Differential geometry: the Frenet frame, curvature and torsion.
//!
//! With `C', C'', C'''` the derivative vectors at `u` (do Carmo, *Differential
//! Geometry of Curves and Surfaces*, 1-5 and 1-6, ex. 12, for an arbitrary
//! parametrisation):
//!
//! - tangent `T = C' / |C'|`;
//! - curvature `kappa = |C' x C''| / |C'|^3`; in 2-D signed, `(x'y'' - y'x'') / |C'|^3`;
//!   in `n`-D `|C''_perp| / |C'|^2` with `C''_perp = C'' - (C'' . T) T`;
//! - principal normal `N = C''_perp / |C''_perp|` (in 2-D the left normal instead,
//!   `N = (-T_y, T_x)`, which the signed curvature makes consistent: `C'' . N =
//!   kappa |C'|^2`);
//! - binormal `B = T x N` and torsion `tau = (C' x C'') . C''' / |C' x C''|^2` in 3-D.
//!
//! Where these are undefined the functions fail with a [`ErrorKind::Parameter`]
//! error that names `u` and the value, instead of returning NaN: the speed counts as
//! zero where `|C'| <= 1e-12 L / (b - a)` (`L` the diagonal of the control points'
//! box, `[a, b]` the domain), the curvature as zero where
//! `|C' x C''| <= 1e-12 |C'| max(|C''|, |C'|^2 / L)`: a direction angle under `1e-12`
//! or a radius of curvature over `1e12 L`, both below what the rounding of the
//! derivatives can resolve.

use super::{check_dim, dot, extent, norm, ParamCurve};
use crate::error::{Error, ErrorKind, Result};

/// Relative threshold of zero speed and zero curvature.
const ZERO: f64 = 1e-12;

struct Frames {
    ders: Vec<f64>,
    m: usize,
    d: usize,
    /// Reference speed `L / (b - a)`.
    speed_ref: f64,
    /// Reference length `L`.
    length_ref: f64,
}

impl Frames {
    fn new<C: ParamCurve + ?Sized>(
        curve: &C,
        us: &[f64],
        nu: usize,
        what: &'static str,
    ) -> Result<Frames> {
        let (m, d) = (us.len(), curve.dim());
        let mut ders = vec![0.0; (nu + 1) * m * d];
        curve.eval_derivatives(us, nu, &mut ders)?;
        // A derivative beyond float64 is ±inf (docs/accuracy.md, "Overflow"), from which
        // no frame follows (inf / inf): the typed error names the parameter instead.
        for (k, slab) in ders.chunks_exact(m * d).enumerate() {
            if let Some(i) = slab.iter().position(|x| !x.is_finite()) {
                return Err(Error::DerivativeOverflow {
                    u: us[i / d],
                    order: k,
                    what,
                });
            }
        }
        let (a, b) = curve.domain();
        let length_ref = extent(curve.control_polygon(), d);
        Ok(Frames {
            ders,
            m,
            d,
            speed_ref: length_ref / (b - a),
            length_ref,
        })
    }

    fn der(&self, k: usize, row: usize) -> &[f64] {
        &self.ders[(k * self.m + row) * self.d..][..self.d]
    }

    /// `|C'|`, or the zero-speed error.
    fn speed(&self, row: usize, u: f64, what: &'static str) -> Result<f64> {
        let v = norm(self.der(1, row));
        if v > ZERO * self.speed_ref {
            Ok(v)
        } else {
            Err(Error::Degenerate {
                u,
                size: v,
                what,
                curvature: false,
            })
        }
    }

    /// `C''_perp = C'' - (C'' . T) T` into `out`; returns `|C''_perp|` after checking
    /// that the curvature is not zero (unless `allow_zero`).
    fn perp(&self, row: usize, u: f64, what: &'static str, out: &mut [f64]) -> Result<f64> {
        let v = self.speed(row, u, what)?;
        let (d1, d2) = (self.der(1, row), self.der(2, row));
        let proj = dot(d1, d2) / (v * v);
        for c in 0..self.d {
            out[c] = d2[c] - proj * d1[c];
        }
        let p = norm(out);
        let scale = norm(d2).max(v * v / self.length_ref);
        if p * v > ZERO * v * scale && p > 0.0 {
            Ok(p)
        } else {
            Err(Error::Degenerate {
                u,
                size: p * v,
                what,
                curvature: true,
            })
        }
    }
}

/// Unit tangents, `(us.len(), dim)` flat.
pub(crate) fn tangent<C: ParamCurve + ?Sized>(curve: &C, us: &[f64]) -> Result<Vec<f64>> {
    let f = Frames::new(curve, us, 1, "tangent")?;
    let mut out = vec![0.0; us.len() * f.d];
    for (row, o) in out.chunks_exact_mut(f.d).enumerate() {
        let v = f.speed(row, us[row], "tangent")?;
        for (oc, x) in o.iter_mut().zip(f.der(1, row)) {
            *oc = x / v;
        }
    }
    Ok(out)
}

/// Unit normals: the left normal in 2-D, the principal normal above.
pub(crate) fn normal<C: ParamCurve + ?Sized>(curve: &C, us: &[f64]) -> Result<Vec<f64>> {
    let d = curve.dim();
    if d < 2 {
        return Err(Error::Dimension {
            argument: "curve",
            min: 2,
            got: d,
            purpose: "for a normal",
            kind: ErrorKind::Shape,
        });
    }
    let f = Frames::new(curve, us, if d == 2 { 1 } else { 2 }, "normal")?;
    let mut out = vec![0.0; us.len() * d];
    for (row, o) in out.chunks_exact_mut(d).enumerate() {
        if d == 2 {
            let v = f.speed(row, us[row], "normal")?;
            let t = f.der(1, row);
            o[0] = -t[1] / v;
            o[1] = t[0] / v;
        } else {
            let p = f.perp(row, us[row], "principal normal", o)?;
            o.iter_mut().for_each(|x| *x /= p);
        }
    }
    Ok(out)
}

#[inline]
fn cross(a: &[f64], b: &[f64]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Binormals `T x N` of a 3-D curve.
pub(crate) fn binormal<C: ParamCurve + ?Sized>(curve: &C, us: &[f64]) -> Result<Vec<f64>> {
    check_dim("a binormal", curve.dim(), &[3])?;
    let f = Frames::new(curve, us, 2, "binormal")?;
    let mut out = vec![0.0; us.len() * 3];
    let mut perp = [0.0; 3];
    for (row, o) in out.chunks_exact_mut(3).enumerate() {
        f.perp(row, us[row], "binormal", &mut perp)?;
        // B = (C' x C'') / |C' x C''|: the same as T x N, without the rounding of N.
        let b = cross(f.der(1, row), f.der(2, row));
        let n = norm(&b);
        for c in 0..3 {
            o[c] = b[c] / n;
        }
    }
    Ok(out)
}

/// Curvature, signed in 2-D.
pub(crate) fn curvature<C: ParamCurve + ?Sized>(curve: &C, us: &[f64]) -> Result<Vec<f64>> {
    let d = curve.dim();
    let f = Frames::new(curve, us, 2, "curvature")?;
    let mut perp = vec![0.0; d];
    let mut out = Vec::with_capacity(us.len());
    for (row, &u) in us.iter().enumerate() {
        f.speed(row, u, "curvature")?;
        // Powers |C'|^3 of speeds near 1e-300 or 1e300 underflow or overflow: the
        // derivatives are scaled by a power of two sigma (exact) that brings the speed
        // near 1, and kappa(sigma C) = kappa(C) / sigma is scaled back.
        let sigma = 2f64.powi(-(norm(f.der(1, row)).log2().floor().clamp(-1000.0, 1000.0) as i32));
        let d1: Vec<f64> = f.der(1, row).iter().map(|x| x * sigma).collect();
        let d2: Vec<f64> = f.der(2, row).iter().map(|x| x * sigma).collect();
        let (d1, d2) = (&d1[..], &d2[..]);
        let v = norm(d1);
        let k = sigma
            * match d {
                1 => 0.0,
                2 => (d1[0] * d2[1] - d1[1] * d2[0]) / (v * v * v),
                3 => norm(&cross(d1, d2)) / (v * v * v),
                _ => {
                    let proj = dot(d1, d2) / (v * v);
                    for c in 0..d {
                        perp[c] = d2[c] - proj * d1[c];
                    }
                    norm(&perp) / (v * v)
                }
            };
        out.push(k);
    }
    Ok(out)
}

/// Torsion of a 3-D curve.
pub(crate) fn torsion<C: ParamCurve + ?Sized>(curve: &C, us: &[f64]) -> Result<Vec<f64>> {
    check_dim("torsion", curve.dim(), &[3])?;
    let f = Frames::new(curve, us, 3, "torsion")?;
    let mut perp = [0.0; 3];
    let mut out = Vec::with_capacity(us.len());
    for (row, &u) in us.iter().enumerate() {
        f.perp(row, u, "torsion", &mut perp)?;
        let b = cross(f.der(1, row), f.der(2, row));
        out.push(dot(&b, f.der(3, row)) / dot(&b, &b));
    }
    Ok(out)
}
