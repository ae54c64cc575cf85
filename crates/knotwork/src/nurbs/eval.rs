//! Evaluation of NURBS curves: projection of the homogeneous curve, and rational
//! derivatives (The NURBS Book, A4.1 p. 124 and A4.2 p. 127).

use super::Nurbs;
use crate::basis::check_len;
use crate::error::{Error, Result};
use crate::options::Extrapolate;
use crate::wide::{Real, Wide};

impl Nurbs {
    /// The point at `u` (in the domain; a closed curve wraps `u`).
    pub fn point(&self, u: f64) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.dim()];
        self.evaluate_into(&[u], &mut out, Extrapolate::No)?;
        Ok(out)
    }

    /// Evaluates at every `u` into `out` (`us.len() * dim`, row-major) by A4.1: the
    /// homogeneous point `C^w(u) = (A(u), w(u))` by de Boor, then `C(u) = A(u) / w(u)`.
    /// Outside the domain is an error unless `ex` is [`Extrapolate::Yes`]; there `w(u)` may reach zero,
    /// which is an error naming `u`. On error `out` is untouched.
    pub fn evaluate_into(&self, us: &[f64], out: &mut [f64], ex: Extrapolate) -> Result<()> {
        let (d, hd) = (self.dim(), self.dim() + 1);
        check_len("out", out.len(), us.len() * d)?;
        let mut h = vec![0.0; us.len() * hd];
        self.homog.evaluate_into(us, &mut h, ex)?;
        check_projectable(us, &h, hd)?;
        for ((o, p), &u) in out.chunks_exact_mut(d).zip(h.chunks_exact(hd)).zip(us) {
            let w = p[d];
            for (oc, &x) in o.iter_mut().zip(&p[..d]) {
                *oc = x / w;
            }
            if !o.iter().all(|x| x.is_finite()) {
                self.wide_row(u, 0, &binomials(0), o, 1);
            }
        }
        Ok(())
    }

    /// Points and derivatives up to `nu` at every `u`, into `out` laid out
    /// `(nu + 1, us.len(), dim)`: `out[k]` holds the `k`-th derivatives.
    ///
    /// The NURBS Book, A4.2 (eq. (4.8), p. 127): with `A^(k)` and `w^(k)` the derivatives
    /// of the homogeneous curve `C^w = (A, w)` (A3.2),
    /// `C^(k) = (A^(k) - sum_{i=1..k} C(k, i) w^(i) C^(k-i)) / w`.
    /// Unlike a B-spline's, the derivatives of a rational curve do not vanish above the
    /// degree.
    pub fn derivatives_into(
        &self,
        us: &[f64],
        nu: usize,
        out: &mut [f64],
        extrapolate: Extrapolate,
    ) -> Result<()> {
        let (d, hd, m) = (self.dim(), self.dim() + 1, us.len());
        check_len("out", out.len(), (nu + 1) * m * d)?;
        let mut h = vec![0.0; (nu + 1) * m * hd];
        self.homog.derivatives_into(us, nu, &mut h, extrapolate)?;
        check_projectable(us, &h[..m * hd], hd)?;
        let binom = binomials(nu);
        let mut v = vec![0.0; d];
        for row in 0..m {
            let w0 = h[row * hd + d];
            for k in 0..=nu {
                let hk = &h[(k * m + row) * hd..][..hd];
                v.copy_from_slice(&hk[..d]);
                for i in 1..=k {
                    let wi = h[(i * m + row) * hd + d];
                    if wi == 0.0 {
                        continue;
                    }
                    let c = binom[k * (nu + 1) + i] * wi;
                    let prev = &out[((k - i) * m + row) * d..][..d];
                    for (vc, &pc) in v.iter_mut().zip(prev) {
                        *vc -= c * pc;
                    }
                }
                let o = &mut out[(k * m + row) * d..][..d];
                for (oc, &vc) in o.iter_mut().zip(&v) {
                    *oc = vc / w0;
                }
            }
            let finite = (0..=nu).all(|k| {
                let o = &out[(k * m + row) * d..][..d];
                o.iter().all(|x| x.is_finite())
            });
            if !finite {
                self.wide_row(us[row], nu, &binom, &mut out[row * d..], m);
            }
        }
        Ok(())
    }

    /// A4.2 at one `u` in [`Wide`] arithmetic, from the homogeneous curve's
    /// [`Wide`] derivatives, into `out` (`out[k * stride * d..][..d]` for derivative `k`):
    /// where the `f64` quotients overflow (`inf - inf` was NaN), `±inf` with the exact
    /// value's sign, or the finite value where only an intermediate overflowed.
    fn wide_row(&self, u: f64, nu: usize, binom: &[f64], out: &mut [f64], stride: usize) {
        let d = self.dim();
        let h: Vec<Vec<Wide>> = (0..=nu).map(|k| self.homog.wide_derivative(u, k)).collect();
        let (w0, zero) = (h[0][d], Wide::of(0.0));
        let mut ders: Vec<Vec<Wide>> = Vec::with_capacity(nu + 1);
        for k in 0..=nu {
            let mut v = h[k][..d].to_vec();
            for i in 1..=k {
                let wi = h[i][d];
                if wi == zero {
                    continue;
                }
                let c = Wide::of(binom[k * (nu + 1) + i]) * wi;
                for (vc, &pc) in v.iter_mut().zip(&ders[k - i]) {
                    *vc = *vc - c * pc;
                }
            }
            let o = &mut out[k * stride * d..][..d];
            for (oc, &vc) in o.iter_mut().zip(&v) {
                *oc = (vc / w0).to_f64();
            }
            ders.push(v.into_iter().map(|vc| vc / w0).collect());
        }
    }

    /// The point and its derivatives up to `nu` at one `u`: `nu + 1` vectors.
    pub fn derivatives(&self, u: f64, nu: usize) -> Result<Vec<Vec<f64>>> {
        let d = self.dim();
        let mut out = vec![0.0; (nu + 1) * d];
        self.derivatives_into(&[u], nu, &mut out, Extrapolate::No)?;
        Ok(out.chunks_exact(d).map(<[f64]>::to_vec).collect())
    }
}

/// Checks that every homogeneous point has a positive weight (always so in the domain,
/// where `w(u)` is a convex combination of positive weights; not so when extrapolating).
fn check_projectable(us: &[f64], h: &[f64], hd: usize) -> Result<()> {
    for (u, p) in us.iter().zip(h.chunks_exact(hd)) {
        let w = p[hd - 1];
        if w.is_nan() || w <= 0.0 {
            return Err(Error::PoleAt { u: *u, w });
        }
    }
    Ok(())
}

/// The binomial coefficients `C(k, i)` for `k, i <= n`, row-major `(n + 1) x (n + 1)`.
pub(crate) fn binomials(n: usize) -> Vec<f64> {
    let q = n + 1;
    let mut b = vec![0.0; q * q];
    for k in 0..q {
        b[k * q] = 1.0;
        for i in 1..=k {
            b[k * q + i] = b[(k - 1) * q + i - 1] + if i < k { b[(k - 1) * q + i] } else { 0.0 };
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::binomials;

    #[test]
    fn pascal() {
        let b = binomials(4);
        assert_eq!(&b[20..25], &[1., 4., 6., 4., 1.]);
        assert_eq!(&b[10..13], &[1., 2., 1.]);
    }
}
