//! What the geometric kernels ask of a Bezier piece ([`BezierPiece`], the type the
//! curve classes share, in `bezier/piece.rs`): its control box, flatness and the
//! Bernstein numerators whose roots the solvers find, the product of Bernstein
//! polynomials, the distance to a segment, and locating the piece of a parameter.

pub use crate::bezier::BezierPiece;
pub(crate) use crate::bezier::PieceWork as Work;

/// The geometry's name for [`BezierPiece`].
pub type Piece = BezierPiece;

impl BezierPiece {
    /// The bounding box of the Euclidean control points (which holds the piece).
    pub(crate) fn ctrl_box(&self, lo: &mut [f64], hi: &mut [f64]) {
        lo.fill(f64::INFINITY);
        hi.fill(f64::NEG_INFINITY);
        for i in 0..=self.degree() {
            for c in 0..self.dim() {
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
        let (d, n) = (self.dim(), self.degree());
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
        let (d, s, h) = (self.dim(), self.dim() + 1, self.homogeneous());
        out.clear();
        for i in 0..=self.degree() {
            let hp = &h[i * s..i * s + d];
            out.push(super::dot(a, hp) + b * h[i * s + d]);
        }
    }

    /// The Bernstein coefficients of the numerator of `x_c'(t)` (up to a positive
    /// factor): `x_c'` itself for a polynomial piece, `X'W - XW'` for a rational one.
    pub(crate) fn derivative_numerator(&self, c: usize, out: &mut Vec<f64>) {
        let (d, s, n) = (self.dim(), self.dim() + 1, self.degree());
        let h = self.homogeneous();
        out.clear();
        if n == 0 {
            out.push(0.0);
            return;
        }
        if !self.is_rational() {
            for i in 0..n {
                out.push(n as f64 * (h[(i + 1) * s + c] - h[i * s + c]));
            }
            return;
        }
        let x: Vec<f64> = (0..=n).map(|i| h[i * s + c]).collect();
        let w: Vec<f64> = (0..=n).map(|i| h[i * s + d]).collect();
        let dx: Vec<f64> = (0..n).map(|i| n as f64 * (x[i + 1] - x[i])).collect();
        let dw: Vec<f64> = (0..n).map(|i| n as f64 * (w[i + 1] - w[i])).collect();
        let a = bernstein_mul(&dx, &w);
        let b = bernstein_mul(&x, &dw);
        out.extend(a.iter().zip(&b).map(|(p, q)| p - q));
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
    let (_, s, _) = segment_distance2(a, b, q, 1.0 / m);
    // The offset in the original units: its square scaled by `1 / m` could underflow
    // (a point `1e92` off a chord `1e269` long was at distance 0, so a piece of that
    // shape counted as flat).
    let e: Vec<f64> = (0..a.len())
        .map(|c| a[c] + s * (b[c] - a[c]) - q[c])
        .collect();
    let big = e.iter().fold(0.0f64, |x, v| x.max(v.abs()));
    if big == 0.0 || !big.is_finite() {
        return (big, s);
    }
    (
        big * e.iter().map(|v| (v / big) * (v / big)).sum::<f64>().sqrt(),
        s,
    )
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
pub(crate) fn locate(pieces: &[BezierPiece], u: f64) -> usize {
    let i = pieces.partition_point(|p| p.start <= u);
    i.saturating_sub(1).min(pieces.len() - 1)
}

/// An evaluator of a curve through its pieces at any parameter, allocation-free after
/// the first call.
pub(crate) struct PieceEval<'a> {
    pub(crate) pieces: &'a [BezierPiece],
    pub(crate) work: Work,
}

impl<'a> PieceEval<'a> {
    pub(crate) fn new(pieces: &'a [BezierPiece]) -> Self {
        PieceEval {
            pieces,
            work: Work::default(),
        }
    }

    /// Point and derivatives up to `nu` at the curve parameter `u`.
    pub(crate) fn derivs(&mut self, u: f64, nu: usize, out: &mut [f64]) {
        let p = &self.pieces[locate(self.pieces, u)];
        p.derivs(p.local(u), nu, &mut self.work, out);
    }
}
