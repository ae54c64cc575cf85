//! Bezier evaluation in `O(n)` per point: Horner on the Bernstein form.
//!
//! Schumaker & Volk, "Efficient evaluation of multivariate polynomials", CAGD 3 (1986):
//! for `u <= 1/2`, `P(u) = (1-u)^n sum_i C(n,i) s^i p_i` with `s = u / (1-u) <= 1`, and
//! for `u > 1/2` the mirror image with `s = (1-u)/u`. Every term is a positive multiple
//! of a control point, so Horner's rounding stays `O(n)` ulps of `sum_i B_{n,i}(u) |p_i|`,
//! as de Casteljau's does, at `n` multiply-adds per coordinate instead of `n(n+1)/2`.
//! Used up to [`MAX_VS_DEGREE`], where `C(n,i)` and `2^n` stay far from overflow.
//!
//! Four parameters run in step (one AVX register, chosen at run time where the CPU has
//! it): the half of `[0, 1]` a parameter lies in picks its ratio and the order of the
//! rows by selects, so that neither SIMD nor unsorted parameters meet a branch. Every
//! instruction set computes the same bits (no fused multiply-adds).

use super::Bezier;

/// Highest degree evaluated this way (de Casteljau above it).
pub(crate) const MAX_VS_DEGREE: usize = 200;

/// `x^n` by binary powering, inlined: `f64::powi` with an exponent not known at compile
/// time becomes a call into the runtime library per point.
#[inline(always)]
pub(crate) fn ipow(x: f64, n: usize) -> f64 {
    let (mut base, mut e, mut acc) = (x, n, 1.0);
    while e > 0 {
        if e & 1 == 1 {
            acc *= base;
        }
        base *= base;
        e >>= 1;
    }
    acc
}

/// `x^n` for each lane, as [`ipow`]: the lanes step together, so the multiplies
/// vectorise (mapping `ipow` over the lanes does not; cubic evaluation was 25% slower).
#[inline(always)]
fn ipow_lanes(x: [f64; LANES], n: usize) -> [f64; LANES] {
    let (mut base, mut e, mut acc) = (x, n, [1.0; LANES]);
    while e > 0 {
        if e & 1 == 1 {
            for l in 0..LANES {
                acc[l] *= base[l];
            }
        }
        for b in base.iter_mut() {
            *b *= *b;
        }
        e >>= 1;
    }
    acc
}

/// Parameters evaluated together by [`ScaledBernstein`]: four lanes fill two SSE2 or one
/// AVX register.
const LANES: usize = 4;

/// The control points scaled by their binomial coefficients, `C(n,i) p_i`.
pub(crate) struct ScaledBernstein {
    n: usize,
    dim: usize,
    q: Vec<f64>,
}

impl ScaledBernstein {
    pub(crate) fn new(curve: &Bezier) -> Self {
        let (n, d) = (curve.degree(), curve.dim());
        let mut binom = 1.0;
        let mut q = Vec::with_capacity((n + 1) * d);
        for i in 0..=n {
            if i > 0 {
                binom = binom * (n + 1 - i) as f64 / i as f64;
            }
            q.extend(
                curve.control_points()[i * d..(i + 1) * d]
                    .iter()
                    .map(|&x| binom * x),
            );
        }
        ScaledBernstein { n, dim: d, q }
    }

    /// Evaluates every `u` in `[0, 1]` into `out`.
    pub(crate) fn evaluate(&self, us: &[f64], out: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            #[allow(unsafe_code)]
            // SAFETY: `evaluate_avx2` requires only that the CPU supports AVX2, which
            // was detected just above; its body is the same safe code as `by_dim`.
            return unsafe { self.evaluate_avx2(us, out) };
        }
        self.by_dim(us, out);
    }

    /// [`Self::by_dim`] compiled for AVX2: the lanes of [`Self::eval_fixed`] fill one
    /// 256-bit register and the row selects become single blends.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn evaluate_avx2(&self, us: &[f64], out: &mut [f64]) {
        self.by_dim(us, out);
    }

    #[inline(always)]
    fn by_dim(&self, us: &[f64], out: &mut [f64]) {
        match self.dim {
            1 => self.eval_fixed::<1>(us, out),
            2 => self.eval_fixed::<2>(us, out),
            3 => self.eval_fixed::<3>(us, out),
            4 => self.eval_fixed::<4>(us, out),
            _ => self.eval_any(us, out),
        }
    }

    /// [`Self::evaluate`] for `D` coordinates, [`LANES`] parameters at a time.
    ///
    /// The two halves of `[0, 1]` differ only in the ratio and in the order the rows are
    /// taken: each lane picks its ratio by min/max and its row by a select, not by a
    /// branch, so that the lanes run in step (SIMD) and unsorted parameters cost no
    /// mispredictions.
    #[inline(always)]
    fn eval_fixed<const D: usize>(&self, us: &[f64], out: &mut [f64]) {
        let n = self.n;
        let forward: Vec<[f64; D]> = self
            .q
            .chunks_exact(D)
            .map(|c| {
                let mut r = [0.0; D];
                r.copy_from_slice(c);
                r
            })
            .collect();
        let backward: Vec<[f64; D]> = forward.iter().rev().copied().collect();
        let mut u_chunks = us.chunks_exact(LANES);
        let mut o_chunks = out.chunks_exact_mut(LANES * D);
        for (uc, oc) in (&mut u_chunks).zip(&mut o_chunks) {
            let mut s = [0.0; LANES];
            let mut den = [0.0; LANES];
            let mut upper = [false; LANES];
            for l in 0..LANES {
                let (u, v) = (uc[l], 1.0 - uc[l]);
                den[l] = u.max(v);
                s[l] = u.min(v) / den[l];
                upper[l] = u > 0.5;
            }
            let mut acc = [[0.0; LANES]; D];
            for (j, (f, b)) in forward.iter().zip(&backward).enumerate() {
                for k in 0..D {
                    for l in 0..LANES {
                        let row = if upper[l] { f[k] } else { b[k] };
                        acc[k][l] = if j == 0 { row } else { acc[k][l] * s[l] + row };
                    }
                }
            }
            let scale = ipow_lanes(den, n);
            for l in 0..LANES {
                for k in 0..D {
                    oc[l * D + k] = acc[k][l] * scale[l];
                }
            }
        }
        let tail = o_chunks.into_remainder();
        for (&u, o) in u_chunks.remainder().iter().zip(tail.chunks_exact_mut(D)) {
            let v = 1.0 - u;
            let (num, den) = (u.min(v), u.max(v));
            let rows = if u > 0.5 { &forward } else { &backward };
            let s = num / den;
            let mut acc = rows[0];
            for row in &rows[1..] {
                for k in 0..D {
                    acc[k] = acc[k] * s + row[k];
                }
            }
            let scale = ipow(den, n);
            for (oc, a) in o.iter_mut().zip(acc) {
                *oc = a * scale;
            }
        }
    }

    fn eval_any(&self, us: &[f64], out: &mut [f64]) {
        let (n, d) = (self.n, self.dim);
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            // Horner from the last point in s = u / (1 - u), or from the first in (1 - u) / u.
            let forward = u > 0.5;
            let (s, scale) = if forward {
                ((1.0 - u) / u, ipow(u, n))
            } else {
                (u / (1.0 - u), ipow(1.0 - u, n))
            };
            o.fill(0.0);
            for step in 0..=n {
                let i = if forward { step } else { n - step };
                for (oc, &r) in o.iter_mut().zip(&self.q[i * d..(i + 1) * d]) {
                    *oc = *oc * s + r;
                }
            }
            for oc in o.iter_mut() {
                *oc *= scale;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_de_casteljau() {
        let mut seed = 3u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
        };
        for n in [0usize, 1, 2, 3, 5, 10, 20, 40] {
            for d in 1..=5 {
                let control: Vec<f64> = (0..(n + 1) * d).map(|_| next()).collect();
                let b = Bezier::new(control, d).unwrap();
                let us: Vec<f64> = (0..=500).map(|i| i as f64 / 500.0).collect();
                let mut fast = vec![0.0; us.len() * d];
                ScaledBernstein::new(&b).evaluate(&us, &mut fast);
                let mut slow = vec![0.0; us.len() * d];
                b.de_casteljau_chunk(&us, &mut slow);
                // Both are O(n) ulps of sum_i B_i |p_i| <= 2 (points in [-2, 2]).
                let tol = 4.0 * (n as f64 + 1.0) * f64::EPSILON * 2.0;
                for (x, y) in fast.iter().zip(&slow) {
                    assert!((x - y).abs() <= tol, "n={n} d={d}: {x} vs {y}");
                }
                // Unsorted parameters (both halves within one group of lanes) agree too.
                let mixed: Vec<f64> = (0..=500)
                    .map(|i| ((i * 263) % 501) as f64 / 500.0)
                    .collect();
                let mut shuffled = vec![0.0; us.len() * d];
                ScaledBernstein::new(&b).evaluate(&mixed, &mut shuffled);
                for (i, row) in shuffled.chunks_exact(d).enumerate() {
                    let at = (i * 263) % 501;
                    assert_eq!(
                        row,
                        &fast[at * d..(at + 1) * d],
                        "n={n} d={d} u={}",
                        mixed[i]
                    );
                }
                // Every instruction set computes the same bits (no fused multiply-adds).
                let mut portable = vec![0.0; us.len() * d];
                ScaledBernstein::new(&b).by_dim(&us, &mut portable);
                assert_eq!(portable, fast);
                // The ends are the end points exactly.
                assert_eq!(&fast[..d], &b.control_points()[..d]);
                assert_eq!(&fast[500 * d..], &b.control_points()[n * d..]);
            }
        }
    }
}
