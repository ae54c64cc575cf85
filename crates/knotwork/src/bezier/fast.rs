//! Bezier evaluation by de Casteljau's algorithm, four parameters in step.
//!
//! De Casteljau's triangle (Farin, *Curves and Surfaces for CAGD*, 5th ed., 4.1): every
//! level replaces neighbouring points `a, b` by the point dividing them in the ratio
//! `u : 1 - u`, until one is left. Each step is written
//!
//! `a + u (b - a)` for `u <= 1/2`, `b - (1 - u) (b - a)` above,
//!
//! so that equal points stay exactly equal (a constant curve evaluates to its point,
//! a coordinate that all control points share is reproduced exactly), `u = 0` and
//! `u = 1` give the end points exactly, and `1 - u` is exact on `[1/2, 2]`
//! (Sterbenz). Only convex combinations in `[0, 1]`: nothing overflows that the control
//! points do not, at any degree (the scaled Bernstein form's `C(n, n/2)` did for degree
//! 50 near 1e300), and the rounding is at most `2n` ulps of `max |p_i|` in `[0, 1]`
//! (docs/accuracy.md); outside (extrapolation) the factors grow as `(2|u| + 1)^n`.
//!
//! Four parameters run in step (one AVX register, chosen at run time where the CPU has
//! it): the half a parameter lies in picks its base point and weight by selects, so
//! that neither SIMD nor unsorted parameters meet a branch. A group that is not full
//! repeats its last parameter, so every parameter's operations are the same whatever
//! its neighbours: the same bits alone, in any batch and on every instruction set (no
//! fused multiply-adds).

use super::Bezier;
use crate::wide::{Real, Wide};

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

/// Parameters evaluated together: four lanes fill two SSE2 or one AVX register.
const LANES: usize = 4;

/// One step of the triangle for one parameter: the point `u` of the way from `a` to
/// `b`, from `a` with weight `w = u` (`u <= 1/2`) or from `b` with `w = u - 1`.
#[inline(always)]
fn step<T: Real>(a: T, b: T, upper: bool, w: T) -> T {
    let base = if upper { b } else { a };
    base + w * (b - a)
}

/// One level's step for whole points `a`, `b` at `u`, into `out`: the same operations
/// as the kernels', so that the levels of `Bezier::de_casteljau` end in the point that
/// evaluation returns, bit for bit.
pub(crate) fn step_into(a: &[f64], b: &[f64], u: f64, out: &mut [f64]) {
    let (upper, w) = side(u);
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = step(x, y, upper, w);
    }
}

/// The base side and weight of parameter `u` (see [`step`]).
#[inline(always)]
fn side(u: f64) -> (bool, f64) {
    let upper = u > 0.5;
    (upper, if upper { -(1.0 - u) } else { u })
}

/// De Casteljau's steps ([`step`]) at `u` on `work` (`dim` values per point) in
/// [`Wide`] arithmetic: the point, `dim` values.
fn wide_de_casteljau(mut work: Vec<Wide>, dim: usize, u: f64) -> Vec<Wide> {
    let n = work.len() / dim - 1;
    let (upper, w) = side(u);
    let w = Wide::of(w);
    for level in 1..=n {
        for i in 0..=n - level {
            for c in 0..dim {
                work[i * dim + c] = step(work[i * dim + c], work[(i + 1) * dim + c], upper, w);
            }
        }
    }
    work.truncate(dim);
    work
}

impl Bezier {
    /// Evaluates every `u` into `out` by de Casteljau's triangle. A point whose `f64`
    /// value is not finite (far extrapolation overflows, or `b - a` of coordinates near
    /// `±f64::MAX`, whose `0 (b - a)` was NaN) is computed again in [`Wide`] arithmetic
    /// by the same steps and rounded: `±inf` where the exact value overflows, its value
    /// where only an intermediate did (docs/accuracy.md, "Overflow").
    pub(crate) fn de_casteljau_into(&self, us: &[f64], out: &mut [f64]) {
        self.de_casteljau_f64(us, out);
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(self.dim)) {
            if !o.iter().all(|x| x.is_finite()) {
                self.wide_point(u, o);
            }
        }
    }

    /// The steps of [`Self::one_by_one`] at one `u`, in [`Wide`] arithmetic.
    fn wide_point(&self, u: f64, o: &mut [f64]) {
        let work: Vec<Wide> = self.control.iter().map(|&x| Wide::of(x)).collect();
        for (o, w) in o.iter_mut().zip(wide_de_casteljau(work, self.dim, u)) {
            *o = w.to_f64();
        }
    }

    /// The `k`-th derivatives at every `u` (checked) into `out` (`dim` per `u`), given
    /// the `k`-th hodograph `hodograph`: its value by [`Self::de_casteljau_into`], bit
    /// for bit; where its control points overflow `f64` (`n (p_{i+1} - p_i)` of
    /// coordinates near `±f64::MAX`), the [`Wide`] hodograph's de Casteljau at every
    /// `u`, `±inf` where the exact value overflows (docs/accuracy.md, "Overflow").
    pub(crate) fn derivative_chunk(
        &self,
        hodograph: &Bezier,
        k: usize,
        us: &[f64],
        out: &mut [f64],
    ) {
        if hodograph.control.iter().all(|x| x.is_finite()) {
            return hodograph.de_casteljau_into(us, out);
        }
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(self.dim)) {
            for (o, w) in o.iter_mut().zip(self.wide_derivative(u, k)) {
                *o = w.to_f64();
            }
        }
    }

    /// The `k`-th derivative at `u` in [`Wide`] arithmetic: the hodograph's differences
    /// `k` times, then de Casteljau's steps.
    fn wide_derivative(&self, u: f64, k: usize) -> Vec<Wide> {
        let (n, d) = (self.degree(), self.dim);
        if k > n {
            return vec![Wide::of(0.0); d];
        }
        let mut work: Vec<Wide> = self.control.iter().map(|&x| Wide::of(x)).collect();
        for j in 0..k {
            let factor = Wide::of((n - j) as f64);
            for i in 0..(n - j) * d {
                work[i] = factor * (work[i + d] - work[i]);
            }
            work.truncate((n - j) * d);
        }
        wide_de_casteljau(work, d, u)
    }

    /// [`Self::de_casteljau_into`] in `f64` only.
    fn de_casteljau_f64(&self, us: &[f64], out: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if crate::force::use_avx2() {
            #[allow(unsafe_code)]
            // SAFETY: `de_casteljau_avx2` requires only that the CPU supports AVX2, which
            // `use_avx2` detected; its body is the same safe code as `by_dim`.
            return unsafe { self.de_casteljau_avx2(us, out) };
        }
        self.by_dim(us, out);
    }

    /// [`Self::by_dim`] compiled for AVX2: the lanes fill one 256-bit register and the
    /// selects become blends. No fused multiply-adds: the same bits as without AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn de_casteljau_avx2(&self, us: &[f64], out: &mut [f64]) {
        self.by_dim(us, out);
    }

    #[inline(always)]
    fn by_dim(&self, us: &[f64], out: &mut [f64]) {
        match self.dim {
            1 => self.lanes::<1>(us, out),
            2 => self.lanes::<2>(us, out),
            3 => self.lanes::<3>(us, out),
            4 => self.lanes::<4>(us, out),
            _ => self.one_by_one(us, out),
        }
    }

    /// [`LANES`] parameters at a time for `D` coordinates.
    #[inline(always)]
    fn lanes<const D: usize>(&self, us: &[f64], out: &mut [f64]) {
        let n = self.degree();
        let mut work = vec![[[0.0; LANES]; D]; n + 1];
        for (uc, oc) in us.chunks(LANES).zip(out.chunks_mut(LANES * D)) {
            let mut upper = [false; LANES];
            let mut w = [0.0; LANES];
            for l in 0..LANES {
                // A short last group repeats its last parameter (same operations).
                (upper[l], w[l]) = side(uc[l.min(uc.len() - 1)]);
            }
            for (row, p) in work.iter_mut().zip(self.control.chunks_exact(D)) {
                for k in 0..D {
                    row[k] = [p[k]; LANES];
                }
            }
            for level in 1..=n {
                for i in 0..=n - level {
                    let next = work[i + 1];
                    for k in 0..D {
                        for l in 0..LANES {
                            work[i][k][l] = step(work[i][k][l], next[k][l], upper[l], w[l]);
                        }
                    }
                }
            }
            for (l, o) in oc.chunks_exact_mut(D).enumerate() {
                for k in 0..D {
                    o[k] = work[0][k][l];
                }
            }
        }
    }

    /// Any dimension, one parameter at a time: the same operations as [`Self::lanes`].
    fn one_by_one(&self, us: &[f64], out: &mut [f64]) {
        let (n, d) = (self.degree(), self.dim);
        let mut work = self.control.clone();
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            let (upper, w) = side(u);
            work.copy_from_slice(&self.control);
            for level in 1..=n {
                for i in 0..=n - level {
                    for c in 0..d {
                        work[i * d + c] = step(work[i * d + c], work[(i + 1) * d + c], upper, w);
                    }
                }
            }
            o.copy_from_slice(&work[..d]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_gives_the_same_bits() {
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
                b.de_casteljau_into(&us, &mut fast);
                // Portable lanes, one point at a time, and shuffled: the same bits.
                let mut portable = vec![0.0; us.len() * d];
                b.by_dim(&us, &mut portable);
                assert_eq!(portable, fast);
                let mut single = vec![0.0; us.len() * d];
                b.one_by_one(&us, &mut single);
                assert_eq!(single, fast, "n={n} d={d}");
                for (i, &u) in us.iter().enumerate().step_by(37) {
                    let mut one = vec![0.0; d];
                    b.de_casteljau_into(&[u], &mut one);
                    assert_eq!(one, fast[i * d..(i + 1) * d]);
                }
                // The ends are the end points exactly.
                assert_eq!(&fast[..d], &b.control_points()[..d]);
                assert_eq!(&fast[500 * d..], &b.control_points()[n * d..]);
            }
        }
    }

    #[test]
    fn equal_points_give_that_point_exactly() {
        for n in [1usize, 7, 30] {
            let b = Bezier::new(vec![0.1; n + 1], 1).unwrap();
            let us: Vec<f64> = (0..=97).map(|i| i as f64 / 97.0).collect();
            let mut out = vec![0.0; us.len()];
            b.de_casteljau_into(&us, &mut out);
            assert!(out.iter().all(|&x| x == 0.1), "n={n}");
        }
    }
}
