//! The one Bezier piece type that B-splines, NURBS and the geometry share.
//!
//! A piece is the curve on `[start, end]` written as a (rational) Bezier curve in the
//! local parameter `t = (u - start) / (end - start)`. Every class hands its pieces out
//! as this type: [`crate::Bezier::to_piece`], [`crate::bspline::BezierSegment::to_piece`]
//! and [`crate::nurbs::RationalBezierSegment::to_piece`] (a rational Bezier curve keeps
//! one as its homogeneous form), and the geometric queries run on nothing else.
//!
//! Control points are always homogeneous, `(w_i p_i, w_i)`, with `w_i = 1` for a
//! polynomial piece, rather than Euclidean points with an optional weight column: one
//! stride and one code path serve both kinds for de Casteljau's algorithm, subdivision
//! and derivatives (The NURBS Book, 1.4 and 4.2: a rational curve is the projection of
//! a polynomial one in homogeneous space), and the geometry reads weights the same way
//! for both. A weight of 1 costs one coordinate per point and changes no value: the
//! polynomial case never divides by it, and `1 * b` is `b`. With positive weights the
//! piece lies in the convex hull of its Euclidean control points `p_i`, which the
//! bounds, flattening and intersection kernels rely on.
//!
//! Two de Casteljau steps stay in use, each where it was, so that every result keeps
//! its bits: the piece's own methods (derivatives, subdivision: the geometry) step by
//! [`lerp`], `x + t (y - x)` with its overflow fallback; a rational Bezier curve's
//! `point` runs the curve classes' two-sided step on the piece's homogeneous points
//! (`bezier/fast.rs`, through [`BezierPiece::homogeneous_curve`]).

use super::Bezier;
use crate::error::{Error, Result};

/// One Bezier piece of a curve, polynomial or rational: the curve on `[start, end]`.
#[derive(Debug, Clone, PartialEq)]
pub struct BezierPiece {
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

impl BezierPiece {
    /// A polynomial Bezier piece on `[start, end]` from its control points (flat,
    /// `dim` per point).
    pub fn polynomial(start: f64, end: f64, control: &[f64], dim: usize) -> BezierPiece {
        let mut h = Vec::with_capacity(control.len() / dim * (dim + 1));
        for p in control.chunks_exact(dim) {
            h.extend_from_slice(p);
            h.push(1.0);
        }
        BezierPiece {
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
    ) -> Result<BezierPiece> {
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
        Ok(BezierPiece {
            start,
            end,
            dim,
            rational: true,
            h,
        })
    }

    /// The same piece with its Euclidean coordinates multiplied by `f` (a power of two
    /// keeps every value exact), the weights unchanged.
    pub(crate) fn scaled(&self, f: f64) -> BezierPiece {
        let s = self.dim + 1;
        let mut h = self.h.clone();
        for (i, x) in h.iter_mut().enumerate() {
            if i % s != self.dim {
                *x *= f;
            }
        }
        BezierPiece { h, ..self.clone() }
    }

    /// The same control points as the piece on `[start, end]` (a segment's Bezier
    /// curve on `[0, 1]` placed on its knot span).
    pub(crate) fn on(&self, start: f64, end: f64) -> BezierPiece {
        BezierPiece {
            start,
            end,
            ..self.clone()
        }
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

    /// The weight of control point `i` (1 for a polynomial piece).
    #[inline]
    pub fn weight(&self, i: usize) -> f64 {
        self.h[i * (self.dim + 1) + self.dim]
    }

    /// The homogeneous control points as a polynomial Bezier curve of dimension
    /// `dim + 1` on `[0, 1]`, the form the curve classes' evaluation runs on.
    pub fn homogeneous_curve(&self) -> Result<Bezier> {
        Bezier::new(self.h.clone(), self.dim + 1)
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
    /// `nu`, at `u` in `[start, end]` (clamped), into `out` (`(nu + 1) * dim`).
    pub fn derivatives_at(&self, u: f64, nu: usize, out: &mut [f64]) {
        self.derivs(self.local(u), nu, &mut Work::default(), out);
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
    /// `nu`, at the local parameter `t`, into `out` (`(nu + 1) * dim`).
    ///
    /// De Casteljau's algorithm run to level `n - k` leaves `k + 1` points whose `k`-th
    /// forward difference times `n! / (n - k)!` is the `k`-th derivative (Farin, 5th ed.,
    /// eq. (5.23)); in homogeneous coordinates, then projected by
    /// `C^(k) = (A^(k) - sum_{i=1..k} C(k,i) w^(i) C^(k-i)) / w` (The NURBS Book, eq. (4.8)).
    pub(crate) fn derivs(&self, t: f64, nu: usize, work: &mut Work, out: &mut [f64]) {
        let (d, s) = (self.dim, self.dim + 1);
        let n = self.degree();
        let top = nu.min(n);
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
        hd.resize((nu + 1) * s, 0.0);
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
            for k in 0..=nu {
                out[k * d..(k + 1) * d].copy_from_slice(&hd[k * s..k * s + d]);
            }
            return;
        }
        let w0 = hd[d];
        for k in 0..=nu {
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
    pub(crate) fn split(&self, t: f64) -> (BezierPiece, BezierPiece) {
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
            BezierPiece {
                start: self.start,
                end: mid,
                dim: self.dim,
                rational: self.rational,
                h: left,
            },
            BezierPiece {
                start: mid,
                end: self.end,
                dim: self.dim,
                rational: self.rational,
                h: right,
            },
        )
    }
}

/// `x + t (y - x)`, de Casteljau's step; where `y - x` overflows (coordinates of
/// opposite signs near `f64::MAX`) or `t (y - x)` is `0 * inf`, the convex combination
/// `(1 - t) x + t y`, which stays within `max(|x|, |y|)` up to rounding: the step gives
/// the same bits as before wherever it was finite, and no NaN where it was not (a
/// fuzz finding: `intersect_line` on a curve with control points -1e300 and f64::MAX
/// answered a NaN point).
#[inline]
pub(crate) fn lerp(x: f64, y: f64, t: f64) -> f64 {
    let v = x + t * (y - x);
    if v.is_finite() {
        v
    } else {
        (1.0 - t) * x + t * y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rational_quarter_circle_derivatives() {
        // Quarter circle: (1,0),(1,1),(0,1), weights 1, 1/sqrt2, 1 (The NURBS Book, Ex. 7.1).
        let w = std::f64::consts::FRAC_1_SQRT_2;
        let p =
            BezierPiece::rational(0.0, 1.0, &[1., 0., 1., 1., 0., 1.], &[1., w, 1.], 2).unwrap();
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
        let p = BezierPiece::polynomial(2.0, 4.0, &[0., 0., 1., 2., 3., 2., 4., 0.], 2);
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
