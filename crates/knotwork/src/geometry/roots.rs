//! Real roots of a polynomial in Bernstein form on `[0, 1]`, any degree.
//!
//! The method is Bezier subdivision with the variation-diminishing property
//! (Lane & Riesenfeld, "Bounds on a polynomial", BIT 21 (1981); the same idea as
//! Schneider's root finder in *Graphics Gems* I, "A Bezier curve-based root-finder"):
//! the number of roots in `(0, 1)` is at most the number of sign changes of the
//! Bernstein coefficients and has its parity. So no sign change means no interior
//! root, one sign change (with non-zero end coefficients) means exactly one simple
//! root, bracketed by `f(0) = c_0` and `f(1) = c_n` and found by a safeguarded
//! regula falsi (Illinois); anything else is split at `t = 1/2` by de Casteljau.
//! Splitting stops at a width of `2^-46`, where an interval that still changes sign
//! several times holds a cluster of roots (a multiple root), reported once at its
//! middle. Roots where `f` touches zero without changing sign are not found here
//! (their neighbourhood may not contain a zero in floating point at all): the
//! callers find them as roots of `f'` with `|f|` below their tolerance.

/// Width below which subdivision stops.
const MIN_WIDTH: f64 = 1.0 / (1u64 << 46) as f64;

/// Why no roots could be listed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Vanishes;

/// The roots in `[0, 1]` of `f(t) = sum_i c_i B_{n,i}(t)` where `f` changes sign, or
/// vanishes at `t = 0` or `t = 1`, appended to `out` in increasing order. Fails if
/// `f` is identically zero.
pub(crate) fn sign_change_roots(c: &[f64], out: &mut Vec<f64>) -> Result<(), Vanishes> {
    if c.iter().all(|&x| x == 0.0) {
        return Err(Vanishes);
    }
    let first = out.len();
    let mut scratch = Vec::with_capacity(c.len());
    let mut stack = vec![(c.to_vec(), 0.0_f64, 1.0_f64)];
    while let Some((c, lo, hi)) = stack.pop() {
        let n = c.len() - 1;
        if c[0] == 0.0 {
            out.push(lo);
        }
        if c[n] == 0.0 {
            out.push(hi);
        }
        let mut changes = 0;
        let mut last = 0.0_f64;
        for &x in &c {
            if x != 0.0 {
                if last != 0.0 && (x > 0.0) != (last > 0.0) {
                    changes += 1;
                }
                last = x;
            }
        }
        if changes == 0 {
            continue;
        }
        if changes == 1 && c[0] != 0.0 && c[n] != 0.0 {
            let t = bracketed(&c, &mut scratch);
            out.push(lo + t * (hi - lo));
            continue;
        }
        if hi - lo <= MIN_WIDTH {
            out.push(0.5 * (lo + hi));
            continue;
        }
        let (left, right) = split_half(&c);
        let mid = 0.5 * (lo + hi);
        // Right first so that the left half pops first: roots come out in order.
        stack.push((right, mid, hi));
        stack.push((left, lo, mid));
    }
    // Merge the copies of a root found at a shared end, and cluster points.
    let tail = &mut out[first..];
    tail.sort_by(f64::total_cmp);
    let mut kept = first;
    for i in first..out.len() {
        if kept == first || out[i] - out[kept - 1] > 2.0 * MIN_WIDTH {
            out[kept] = out[i];
            kept += 1;
        }
    }
    out.truncate(kept);
    Ok(())
}

/// `f(t)` by de Casteljau's algorithm.
pub(crate) fn eval(c: &[f64], t: f64, scratch: &mut Vec<f64>) -> f64 {
    scratch.clear();
    scratch.extend_from_slice(c);
    let n = c.len() - 1;
    for level in 1..=n {
        for i in 0..=(n - level) {
            scratch[i] += t * (scratch[i + 1] - scratch[i]);
        }
    }
    scratch[0]
}

/// The coefficients on `[0, 1/2]` and `[1/2, 1]`.
fn split_half(c: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = c.len() - 1;
    let mut a = c.to_vec();
    let mut left = Vec::with_capacity(n + 1);
    let mut right = vec![0.0; n + 1];
    left.push(a[0]);
    right[n] = a[n];
    for level in 1..=n {
        for i in 0..=(n - level) {
            a[i] = 0.5 * (a[i] + a[i + 1]);
        }
        left.push(a[0]);
        right[n - level] = a[n - level];
    }
    (left, right)
}

/// The root in `(0, 1)` of a polynomial with `c_0` and `c_n` of opposite signs and one
/// root there: the Illinois variant of regula falsi (Dowell & Jarratt, BIT 11 (1971)),
/// with a bisection whenever the bracket fails to halve in three steps, down to a
/// bracket of a few ulps.
fn bracketed(c: &[f64], scratch: &mut Vec<f64>) -> f64 {
    let n = c.len() - 1;
    let (mut a, mut b) = (0.0_f64, 1.0_f64);
    let (mut fa, mut fb) = (c[0], c[n]);
    let mut side = 0i8;
    let mut width = b - a;
    for iter in 0..300 {
        let mut m = (a * fb - b * fa) / (fb - fa);
        if iter % 3 == 2 {
            if b - a > 0.5 * width {
                m = 0.5 * (a + b);
            }
            width = b - a;
        }
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
            if !(m > a && m < b) {
                break;
            }
        }
        let fm = eval(c, m, scratch);
        if fm == 0.0 {
            return m;
        }
        if (fm > 0.0) == (fb > 0.0) {
            b = m;
            fb = fm;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = m;
            fa = fm;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        if b - a <= 4.0 * f64::EPSILON * b.abs().max(f64::MIN_POSITIVE) {
            break;
        }
    }
    if eval(c, a, scratch).abs() <= eval(c, b, scratch).abs() {
        a
    } else {
        b
    }
}

/// The forward differences `n (c_{i+1} - c_i)`: the derivative's coefficients.
pub(crate) fn derivative(c: &[f64]) -> Vec<f64> {
    let n = c.len() - 1;
    if n == 0 {
        return vec![0.0];
    }
    (0..n).map(|i| n as f64 * (c[i + 1] - c[i])).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bernstein coefficients of `prod (t - r_k)` by multiplying linear factors.
    fn from_roots(roots: &[f64]) -> Vec<f64> {
        let mut c = vec![1.0];
        for &r in roots {
            // (t - r) = -r B_{1,0} + (1 - r) B_{1,1}
            c = crate::geometry::piece::bernstein_mul(&c, &[-r, 1.0 - r]);
        }
        c
    }

    #[test]
    fn simple_roots_of_a_quintic() {
        let roots = [0.05, 0.2, 0.5, 0.51, 0.9];
        let c = from_roots(&roots);
        let mut out = Vec::new();
        sign_change_roots(&c, &mut out).unwrap();
        assert_eq!(out.len(), 5, "{out:?}");
        for (a, b) in out.iter().zip(&roots) {
            assert!((a - b).abs() < 1e-14, "{a} vs {b}");
        }
    }

    #[test]
    fn end_roots_and_triple_root() {
        let c = from_roots(&[0.0, 1.0]);
        let mut out = Vec::new();
        sign_change_roots(&c, &mut out).unwrap();
        assert_eq!(out, vec![0.0, 1.0]);
        out.clear();
        let c = from_roots(&[0.3, 0.3, 0.3]);
        sign_change_roots(&c, &mut out).unwrap();
        assert_eq!(out.len(), 1, "{out:?}");
        assert!((out[0] - 0.3).abs() < 1e-5, "{out:?}");
        assert_eq!(sign_change_roots(&[0.0, 0.0], &mut out), Err(Vanishes));
    }

    #[test]
    fn high_degree() {
        let roots: Vec<f64> = (1..20).map(|k| k as f64 / 20.0).collect();
        let c = from_roots(&roots);
        let mut out = Vec::new();
        sign_change_roots(&c, &mut out).unwrap();
        assert_eq!(out.len(), 19);
        // Wilkinson's polynomial in Bernstein form: the rounding of its coefficients
        // alone moves the middle roots by ~1e-10 (its condition), not the solver.
        for (a, b) in out.iter().zip(&roots) {
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
    }
}
