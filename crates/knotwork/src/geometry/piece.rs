//! Bezier pieces, polynomial or rational, in homogeneous coordinates.
//!
//! A piece is the curve on `[start, end]` written as a (rational) Bezier curve in the
//! local parameter `t = (u - start) / (end - start)`. Control points are kept as
//! homogeneous points `(w_i p_i, w_i)` (weights 1 for a polynomial piece), so that
//! de Casteljau's algorithm, subdivision and derivatives are the same code for both
//! (The NURBS Book, 1.4 and 4.2: a rational curve is the projection of a polynomial
//! one in homogeneous space). With positive weights the piece lies in the convex hull
//! of its Euclidean control points `p_i`, which the bounds, flattening and
//! intersection kernels rely on.

use crate::error::{Error, Result};

/// One Bezier piece of a curve: the curve on `[start, end]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// Start of the piece in the curve's parameter.
    pub start: f64,
    /// End of the piece in the curve's parameter.
    pub end: f64,
    dim: usize,
    rational: bool,
    /// `(w_i p_i, w_i)`, stride `dim + 1`.
    h: Vec<f64>,
}

/// Scratch buffers for evaluation, reused between calls.
#[derive(Debug, Default, Clone)]
pub(crate) struct Work {
    a: Vec<f64>,
    b: Vec<f64>,
    hd: Vec<f64>,
}

impl Piece {
    /// A polynomial Bezier piece on `[start, end]` from its control points (flat,
    /// `dim` per point).
    pub fn polynomial(start: f64, end: f64, control: &[f64], dim: usize) -> Piece {
        let mut h = Vec::with_capacity(control.len() / dim * (dim + 1));
        for p in control.chunks_exact(dim) {
            h.extend_from_slice(p);
            h.push(1.0);
        }
        Piece {
            start,
            end,
            dim,
            rational: false,
            h,
        }
    }

    /// A rational Bezier piece from Euclidean control points `p_i` and positive weights
    /// `w_i`: `C(t) = sum w_i p_i B_i(t) / sum w_i B_i(t)` (The NURBS Book, eq. (1.15)).
    pub fn rational(
        start: f64,
        end: f64,
        control: &[f64],
        weights: &[f64],
        dim: usize,
    ) -> Result<Piece> {
        if control.len() != weights.len() * dim {
            return Err(Error::LengthMismatch {
                argument: "weights",
                expected: control.len() / dim.max(1),
                got: weights.len(),
            });
        }
        if let Some(i) = weights.iter().position(|w| !(w.is_finite() && *w > 0.0)) {
            return Err(Error::WeightNotPositive {
                index: i,
                value: weights[i],
            });
        }
        let mut h = Vec::with_capacity(weights.len() * (dim + 1));
        for (p, &w) in control.chunks_exact(dim).zip(weights) {
            h.extend(p.iter().map(|x| w * x));
            h.push(w);
        }
        Ok(Piece {
            start,
            end,
            dim,
            rational: true,
            h,
        })
    }

    /// The same piece with its Euclidean coordinates multiplied by `f` (a power of two
    /// keeps every value exact), the weights unchanged.
    pub(crate) fn scaled(&self, f: f64) -> Piece {
        let s = self.dim + 1;
        let mut h = self.h.clone();
        for (i, x) in h.iter_mut().enumerate() {
            if i % s != self.dim {
                *x *= f;
            }
        }
        Piece { h, ..self.clone() }
    }

    /// The degree of the piece.
    pub fn degree(&self) -> usize {
        self.h.len() / (self.dim + 1) - 1
    }

    /// The dimension of the points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Whether the piece is rational.
    pub fn is_rational(&self) -> bool {
        self.rational
    }

    /// The homogeneous control points `(w_i p_i, w_i)`, stride `dim + 1`.
    pub fn homogeneous(&self) -> &[f64] {
        &self.h
    }

    /// Coordinate `c` of the Euclidean control point `i`.
    #[inline]
    pub(crate) fn ctrl(&self, i: usize, c: usize) -> f64 {
        let s = self.dim + 1;
        if self.rational {
            self.h[i * s + c] / self.h[i * s + self.dim]
        } else {
            self.h[i * s + c]
        }
    }

    /// The Euclidean control point `i` into `out`.
    #[inline]
    pub(crate) fn ctrl_into(&self, i: usize, out: &mut [f64]) {
        for (c, o) in out.iter_mut().enumerate() {
            *o = self.ctrl(i, c);
        }
    }

    /// The point and its derivatives with respect to the curve parameter, up to
    /// `order`, at `u` in `[start, end]` (clamped), into `out` (`(order + 1) * dim`).
    pub fn derivatives_at(&self, u: f64, order: usize, out: &mut [f64]) {
        self.derivs(self.local(u), order, &mut Work::default(), out);
    }

    /// The curve parameter of the local `t`.
    #[inline]
    pub(crate) fn global(&self, t: f64) -> f64 {
        if t >= 1.0 {
            self.end
        } else {
            self.start + t * (self.end - self.start)
        }
    }

    /// The local parameter of the curve parameter `u`.
    #[inline]
    pub(crate) fn local(&self, u: f64) -> f64 {
        let len = self.end - self.start;
        if len > 0.0 {
            ((u - self.start) / len).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// The point and the derivatives with respect to the curve parameter `u`, up to
    /// `order`, at the local parameter `t`, into `out` (`(order + 1) * dim`).
    ///
    /// De Casteljau's algorithm run to level `n - k` leaves `k + 1` points whose `k`-th
    /// forward difference times `n! / (n - k)!` is the `k`-th derivative (Farin, 5th ed.,
    /// eq. (5.23)); in homogeneous coordinates, then projected by
    /// `C^(k) = (A^(k) - sum_{i=1..k} C(k,i) w^(i) C^(k-i)) / w` (The NURBS Book, eq. (4.8)).
    pub(crate) fn derivs(&self, t: f64, order: usize, work: &mut Work, out: &mut [f64]) {
        let (d, s) = (self.dim, self.dim + 1);
        let n = self.degree();
        let top = order.min(n);
        let Work { a, b, hd } = work;
        a.clear();
        a.extend_from_slice(&self.h);
        for level in 1..=(n - top) {
            for i in 0..=(n - level) {
                for c in 0..s {
                    let (x, y) = (a[i * s + c], a[(i + 1) * s + c]);
                    a[i * s + c] = lerp(x, y, t);
                }
            }
        }
        hd.clear();
        hd.resize((order + 1) * s, 0.0);
        let scale = 1.0 / (self.end - self.start);
        for k in 0..=top {
            b.clear();
            b.extend_from_slice(&a[..(top + 1) * s]);
            for level in 1..=(top - k) {
                for i in 0..=(top - level) {
                    for c in 0..s {
                        let (x, y) = (b[i * s + c], b[(i + 1) * s + c]);
                        b[i * s + c] = lerp(x, y, t);
                    }
                }
            }
            for r in 1..=k {
                for i in 0..=(k - r) {
                    for c in 0..s {
                        b[i * s + c] = b[(i + 1) * s + c] - b[i * s + c];
                    }
                }
            }
            let mut factor = 1.0;
            for j in 0..k {
                factor *= (n - j) as f64 * scale;
            }
            for c in 0..s {
                hd[k * s + c] = factor * b[c];
            }
        }
        if !self.rational {
            for k in 0..=order {
                out[k * d..(k + 1) * d].copy_from_slice(&hd[k * s..k * s + d]);
            }
            return;
        }
        let w0 = hd[d];
        for k in 0..=order {
            for c in 0..d {
                let mut v = hd[k * s + c];
                let mut binom = 1.0;
                for i in 1..=k {
                    binom = binom * (k + 1 - i) as f64 / i as f64;
                    v -= binom * hd[i * s + d] * out[(k - i) * d + c];
                }
                out[k * d + c] = v / w0;
            }
        }
    }

    /// The point at the local parameter `t`.
    pub(crate) fn point(&self, t: f64, work: &mut Work, out: &mut [f64]) {
        self.derivs(t, 0, work, out);
    }

    /// The two pieces on `[0, t]` and `[t, 1]` (de Casteljau subdivision in homogeneous
    /// coordinates; The NURBS Book, 5.3 / Farin 5th ed., 4.6).
    pub(crate) fn split(&self, t: f64) -> (Piece, Piece) {
        let s = self.dim + 1;
        let n = self.degree();
        let mut a = self.h.clone();
        let mut left = Vec::with_capacity(self.h.len());
        let mut right = vec![0.0; self.h.len()];
        left.extend_from_slice(&a[..s]);
        right[n * s..].copy_from_slice(&a[n * s..]);
        for level in 1..=n {
            for i in 0..=(n - level) {
                for c in 0..s {
                    let (x, y) = (a[i * s + c], a[(i + 1) * s + c]);
                    a[i * s + c] = lerp(x, y, t);
                }
            }
            left.extend_from_slice(&a[..s]);
            right[(n - level) * s..(n - level + 1) * s]
                .copy_from_slice(&a[(n - level) * s..(n - level + 1) * s]);
        }
        let mid = self.global(t);
        (
            Piece {
                start: self.start,
                end: mid,
                dim: self.dim,
                rational: self.rational,
                h: left,
            },
            Piece {
                start: mid,
                end: self.end,
                dim: self.dim,
                rational: self.rational,
                h: right,
            },
        )
    }

    /// The bounding box of the Euclidean control points (which holds the piece).
    pub(crate) fn ctrl_box(&self, lo: &mut [f64], hi: &mut [f64]) {
        lo.fill(f64::INFINITY);
        hi.fill(f64::NEG_INFINITY);
        for i in 0..=self.degree() {
            for c in 0..self.dim {
                let x = self.ctrl(i, c);
                lo[c] = lo[c].min(x);
                hi[c] = hi[c].max(x);
            }
        }
    }

    /// The largest distance of a control point from the chord `p_0 p_n`: by the convex
    /// hull property, a bound on the distance of every point of the piece from the
    /// chord (the distance to a segment is convex, so its maximum over the hull is at a
    /// vertex).
    pub(crate) fn flatness(&self) -> f64 {
        let (d, n) = (self.dim, self.degree());
        let mut p0 = vec![0.0; d];
        let mut pn = vec![0.0; d];
        let mut q = vec![0.0; d];
        self.ctrl_into(0, &mut p0);
        self.ctrl_into(n, &mut pn);
        let mut worst: f64 = 0.0;
        for i in 1..n {
            self.ctrl_into(i, &mut q);
            worst = worst.max(segment_distance(&p0, &pn, &q).0);
        }
        worst
    }

    /// The Bernstein coefficients of the numerator of the affine function
    /// `f(t) = a . C(t) + b`: `w_i (a . p_i + b)`, over the denominator
    /// `W(t) = sum_i w_i B_i(t) > 0` (1 for a polynomial piece), which keeps the sign.
    pub(crate) fn affine_numerator(&self, a: &[f64], b: f64, out: &mut Vec<f64>) {
        let (d, s) = (self.dim, self.dim + 1);
        out.clear();
        for i in 0..=self.degree() {
            let hp = &self.h[i * s..i * s + d];
            out.push(super::dot(a, hp) + b * self.h[i * s + d]);
        }
    }

    /// The Bernstein coefficients of the numerator of `x_c'(t)` (up to a positive
    /// factor): `x_c'` itself for a polynomial piece, `X'W - XW'` for a rational one.
    pub(crate) fn derivative_numerator(&self, c: usize, out: &mut Vec<f64>) {
        let (d, s, n) = (self.dim, self.dim + 1, self.degree());
        out.clear();
        if n == 0 {
            out.push(0.0);
            return;
        }
        if !self.rational {
            for i in 0..n {
                out.push(n as f64 * (self.h[(i + 1) * s + c] - self.h[i * s + c]));
            }
            return;
        }
        let x: Vec<f64> = (0..=n).map(|i| self.h[i * s + c]).collect();
        let w: Vec<f64> = (0..=n).map(|i| self.h[i * s + d]).collect();
        let dx: Vec<f64> = (0..n).map(|i| n as f64 * (x[i + 1] - x[i])).collect();
        let dw: Vec<f64> = (0..n).map(|i| n as f64 * (w[i + 1] - w[i])).collect();
        let a = bernstein_mul(&dx, &w);
        let b = bernstein_mul(&x, &dw);
        out.extend(a.iter().zip(&b).map(|(p, q)| p - q));
    }
}

/// `x + t (y - x)`, de Casteljau's step; where `y - x` overflows (coordinates of
/// opposite signs near `f64::MAX`) or `t (y - x)` is `0 * inf`, the convex combination
/// `(1 - t) x + t y`, which stays within `max(|x|, |y|)` up to rounding: the step gives
/// the same bits as before wherever it was finite, and no NaN where it was not (a
/// fuzz finding: `intersect_line` on a curve with control points -1e300 and f64::MAX
/// answered a NaN point).
#[inline]
fn lerp(x: f64, y: f64, t: f64) -> f64 {
    let v = x + t * (y - x);
    if v.is_finite() {
        v
    } else {
        (1.0 - t) * x + t * y
    }
}

/// The product of two polynomials in Bernstein form, degrees `m` and `n`:
/// `c_k = sum_{i+j=k} C(m,i) C(n,j) / C(m+n,k) a_i b_j` (Farouki & Rajan, "Algorithms
/// for polynomials in Bernstein form", CAGD 5 (1988), eq. (8)).
pub(crate) fn bernstein_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let (m, n) = (a.len() - 1, b.len() - 1);
    let mut c = vec![0.0; m + n + 1];
    for (i, &ai) in a.iter().enumerate() {
        for (j, &bj) in b.iter().enumerate() {
            c[i + j] += binomial(m, i) * binomial(n, j) / binomial(m + n, i + j) * ai * bj;
        }
    }
    c
}

/// `C(n, k)` as a float.
pub(crate) fn binomial(n: usize, k: usize) -> f64 {
    let k = k.min(n - k);
    let mut r = 1.0;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
    }
    r
}

/// The distance from `q` to the segment `a b`, and the segment's parameter of the
/// nearest point. Coordinates whose squares overflow (near `1e154` and beyond) or
/// underflow are handled by working relative to `a`, scaled by the largest offset.
pub(crate) fn segment_distance(a: &[f64], b: &[f64], q: &[f64]) -> (f64, f64) {
    let (dist2, s, ok) = segment_distance2(a, b, q, 1.0);
    if ok {
        return (dist2.sqrt(), s);
    }
    let m = a.iter().zip(b).zip(q).fold(0.0f64, |m, ((x, y), z)| {
        m.max((y - x).abs()).max((z - x).abs())
    });
    if m == 0.0 || !m.is_finite() {
        return (if m == 0.0 { 0.0 } else { f64::INFINITY }, 0.0);
    }
    let (dist2, s, _) = segment_distance2(a, b, q, 1.0 / m);
    (m * dist2.sqrt(), s)
}

/// The squared distance of [`segment_distance`] with every offset from `a` multiplied
/// by `scale`, the parameter, and whether the sums stayed normal numbers.
fn segment_distance2(a: &[f64], b: &[f64], q: &[f64], scale: f64) -> (f64, f64, bool) {
    let mut ab2 = 0.0;
    let mut aq_ab = 0.0;
    for c in 0..a.len() {
        let ab = (b[c] - a[c]) * scale;
        ab2 += ab * ab;
        aq_ab += (q[c] - a[c]) * scale * ab;
    }
    let s = if ab2 > 0.0 {
        (aq_ab / ab2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut dist2 = 0.0;
    for c in 0..a.len() {
        let e = (a[c] + s * (b[c] - a[c]) - q[c]) * scale;
        dist2 += e * e;
    }
    let normal = |x: f64| x.is_finite() && (x == 0.0 || x >= f64::MIN_POSITIVE);
    let ok = normal(ab2) && normal(dist2) && aq_ab.is_finite();
    (dist2, s, ok)
}

/// Locates the piece holding the curve parameter `u` (pieces in order, the last
/// closed on the right).
pub(crate) fn locate(pieces: &[Piece], u: f64) -> usize {
    let i = pieces.partition_point(|p| p.start <= u);
    i.saturating_sub(1).min(pieces.len() - 1)
}

/// An evaluator of a curve through its pieces at any parameter, allocation-free after
/// the first call.
pub(crate) struct PieceEval<'a> {
    pub(crate) pieces: &'a [Piece],
    pub(crate) work: Work,
}

impl<'a> PieceEval<'a> {
    pub(crate) fn new(pieces: &'a [Piece]) -> Self {
        PieceEval {
            pieces,
            work: Work::default(),
        }
    }

    /// Point and derivatives up to `order` at the curve parameter `u`.
    pub(crate) fn derivs(&mut self, u: f64, order: usize, out: &mut [f64]) {
        let p = &self.pieces[locate(self.pieces, u)];
        p.derivs(p.local(u), order, &mut self.work, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rational_quarter_circle_derivatives() {
        // Quarter circle: (1,0),(1,1),(0,1), weights 1, 1/sqrt2, 1 (The NURBS Book, Ex. 7.1).
        let w = std::f64::consts::FRAC_1_SQRT_2;
        let p = Piece::rational(0.0, 1.0, &[1., 0., 1., 1., 0., 1.], &[1., w, 1.], 2).unwrap();
        let mut work = Work::default();
        let mut out = [0.0; 6];
        for &t in &[0.0, 0.3, 0.5, 1.0] {
            p.derivs(t, 2, &mut work, &mut out);
            let r = (out[0] * out[0] + out[1] * out[1]).sqrt();
            assert!((r - 1.0).abs() < 1e-15);
            // C . C' = 0 on a circle, and C . C'' = -|C'|^2.
            let cd = out[0] * out[2] + out[1] * out[3];
            let cdd = out[0] * out[4] + out[1] * out[5] + out[2] * out[2] + out[3] * out[3];
            assert!(cd.abs() < 1e-14 && cdd.abs() < 1e-13, "{cd} {cdd}");
        }
    }

    #[test]
    fn split_halves_agree() {
        let p = Piece::polynomial(2.0, 4.0, &[0., 0., 1., 2., 3., 2., 4., 0.], 2);
        let (l, r) = p.split(0.25);
        let mut work = Work::default();
        let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
        p.derivs(0.25 * 0.5, 1, &mut work, &mut a);
        l.derivs(0.5, 1, &mut work, &mut b);
        for k in 0..4 {
            assert!((a[k] - b[k]).abs() < 1e-14);
        }
        assert_eq!(l.end, 2.5);
        assert_eq!(r.start, 2.5);
    }
}
