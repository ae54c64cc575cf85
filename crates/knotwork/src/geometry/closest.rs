//! Closest point of a curve to query points: point inversion and projection (The
//! NURBS Book, 6.1, eqs. (6.3)-(6.5)).
//!
//! Global step: the pieces are visited in increasing order of the distance from the
//! query to the bounding box of their control points (a lower bound of the distance to
//! the piece, by the convex hull property), and a piece is skipped once that bound
//! exceeds the best distance found; a box tree hands the pieces out in that order
//! lazily, so that a query on a long curve visits `O(log n)` nodes, not all pieces.
//! In each visited piece the candidates are the piece's ends and the roots of
//! `g(u) = C'(u) . (C(u) - P)` (the book's eq. (6.3) condition) where `g` changes sign,
//! all of them, found in Bernstein form by subdivision (`roots.rs`), to a few ulps of
//! the parameter: the book's "evaluate at n equally spaced values, then Newton" start
//! misses a minimum that lies between two samples where the curve folds back, and
//! then answers a farther point. The closest candidate wins; `tol` is met with room
//! to spare (the point is exact to the rounding of the root).

#[cfg(feature = "parallel")]
use rayon::prelude::*;

use super::boxtree::BoxTree;
use super::piece::{bernstein_mul, Piece, Work};
use super::roots::sign_change_roots;
use super::{check_tol, ParamCurve};
use crate::error::{Error, Result};

/// The closest points to many query points, as parallel arrays.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosestPoint {
    /// The parameter of each closest point.
    pub u: Vec<f64>,
    /// The closest points, flat, `dim` per point.
    pub points: Vec<f64>,
    /// The distances from the query points.
    pub distance: Vec<f64>,
}

/// Queries per parallel task.
#[cfg(feature = "parallel")]
const CHUNK: usize = 256;

pub(crate) fn closest_points<C: ParamCurve + ?Sized>(
    curve: &C,
    points: &[f64],
    tol: f64,
) -> Result<ClosestPoint> {
    check_tol("tol", tol)?;
    let d = curve.dim();
    if !points.len().is_multiple_of(d) {
        return Err(Error::Ragged {
            argument: "points",
            len: points.len(),
            dim: d,
        });
    }
    crate::validate::finite("points", crate::ErrorKind::Parameter, points)?;
    // Coordinates whose squared distances would overflow (beyond 2^510) are brought
    // down to 2^510 by a power of two, exactly, and tiny ones (below 2^-500) up to 1,
    // and the results scaled back: the squares stay finite, and values near 1 beside
    // huge ones keep their bits (2^-500 is still a normal number).
    let big = super::magnitude(curve.control_polygon()).max(super::magnitude(points));
    let e = big.log2().floor();
    let scale = if e > 510.0 {
        2f64.powi(510 - e as i32)
    } else if big > 0.0 && e < -500.0 {
        2f64.powi(-e as i32)
    } else {
        1.0
    };
    let mut pieces = curve.pieces()?;
    let scaled_points: Vec<f64>;
    let points = if scale != 1.0 {
        pieces = pieces.iter().map(|p| p.scaled(scale)).collect();
        scaled_points = points.iter().map(|x| x * scale).collect();
        &scaled_points[..]
    } else {
        points
    };
    let tree = BoxTree::new(&pieces, d);
    let n = points.len() / d;
    let mut out = ClosestPoint {
        u: vec![0.0; n],
        points: vec![0.0; n * d],
        distance: vec![0.0; n],
    };
    let run = |q: &[f64], u: &mut [f64], p: &mut [f64], dist: &mut [f64]| {
        let mut finder = Finder::new(&pieces, &tree, d);
        for (i, qi) in q.chunks_exact(d).enumerate() {
            let (ui, di) = finder.query(qi, &mut p[i * d..(i + 1) * d]);
            u[i] = ui;
            dist[i] = di;
        }
    };
    // Without the `parallel` feature (no rayon) every query runs on this thread.
    #[cfg(feature = "parallel")]
    let parallel = n >= 4 * CHUNK;
    #[cfg(not(feature = "parallel"))]
    let parallel = false;
    if parallel {
        #[cfg(feature = "parallel")]
        points
            .par_chunks(CHUNK * d)
            .zip(out.u.par_chunks_mut(CHUNK))
            .zip(out.points.par_chunks_mut(CHUNK * d))
            .zip(out.distance.par_chunks_mut(CHUNK))
            .for_each(|(((q, u), p), dist)| run(q, u, p, dist));
    } else {
        run(points, &mut out.u, &mut out.points, &mut out.distance);
    }
    if scale != 1.0 {
        for x in out.points.iter_mut().chain(out.distance.iter_mut()) {
            *x /= scale;
        }
    }
    Ok(out)
}

/// Where the distance from `q` can be least on a piece, as local parameters in
/// increasing order: the piece's ends and every root of
/// `g(t) = C'(t) . (C(t) - q)` (half the derivative of the squared distance) where `g`
/// changes sign. `g` is found in Bernstein form through its numerator,
/// `sum_c num(x_c') (X_c - q_c W)` (the sign of `g` times the positive `W^3`; for a
/// polynomial piece `W = 1`), and its roots by [`sign_change_roots`]: every interior
/// minimum of the distance is a sign change of `g` from negative to positive, so none
/// is missed however sharply the curve turns between two parameters (a sampled search
/// misses a minimum between samples where the curve folds back).
fn candidates(piece: &Piece, q: &[f64], work: &mut Numerators, out: &mut Vec<f64>) {
    let d = q.len();
    out.clear();
    out.push(0.0);
    let Numerators { unit, dn, af, g } = work;
    dn.clear();
    af.clear();
    unit.clear();
    unit.resize(d, 0.0);
    for c in 0..d {
        let mut v = Vec::new();
        piece.derivative_numerator(c, &mut v);
        dn.push(v);
        unit[c] = 1.0;
        let mut v = Vec::new();
        piece.affine_numerator(unit, -q[c], &mut v);
        af.push(v);
        unit[c] = 0.0;
    }
    // Exact powers of two bring both factors to magnitude about 1, so that the
    // products cannot overflow; a positive factor keeps every sign of `g`.
    let (f1, f2) = (unit_scale(dn), unit_scale(af));
    if let (Some(f1), Some(f2)) = (f1, f2) {
        g.clear();
        for (a, b) in dn.iter().zip(af.iter()) {
            let a: Vec<f64> = a.iter().map(|x| x * f1).collect();
            let b: Vec<f64> = b.iter().map(|x| x * f2).collect();
            let term = bernstein_mul(&a, &b);
            if g.is_empty() {
                g.resize(term.len(), 0.0);
            }
            for (gi, ti) in g.iter_mut().zip(&term) {
                *gi += ti;
            }
        }
        // `Vanishes`: `g` is zero everywhere (a constant piece, or an arc about `q`):
        // every parameter is as close as the ends.
        let _ = sign_change_roots(g, out);
    }
    out.push(1.0);
}

/// A power of two that brings the largest magnitude among `v` to `[1, 2)`; `None`
/// where every entry is zero (a constant piece: no interior candidate) or one is not
/// finite.
fn unit_scale(v: &[Vec<f64>]) -> Option<f64> {
    let m = v.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return None;
    }
    Some(2f64.powi(-(m.log2().floor() as i32)))
}

/// Scratch space of [`candidates`].
#[derive(Default)]
struct Numerators {
    unit: Vec<f64>,
    dn: Vec<Vec<f64>>,
    af: Vec<Vec<f64>>,
    g: Vec<f64>,
}

struct Finder<'a> {
    pieces: &'a [Piece],
    tree: &'a BoxTree,
    work: Work,
    numerators: Numerators,
    ts: Vec<f64>,
    pt: Vec<f64>,
}

impl<'a> Finder<'a> {
    fn new(pieces: &'a [Piece], tree: &'a BoxTree, d: usize) -> Self {
        Finder {
            pieces,
            tree,
            work: Work::default(),
            numerators: Numerators::default(),
            ts: Vec::new(),
            pt: vec![0.0; d],
        }
    }

    /// The closest parameter and distance to `q`; the point goes to `best_point`.
    /// Pieces come in increasing order of their box's distance (ties by index) from
    /// the box tree, and the search stops at the first whose box is farther than the
    /// best point found: the order and the stop of a sort of every piece's bound.
    /// Within a piece the candidates come in increasing order, and a tie keeps the
    /// first.
    fn query(&mut self, q: &[f64], best_point: &mut [f64]) -> (f64, f64) {
        let (mut best_u, mut best_d2) = (f64::NAN, f64::INFINITY);
        let mut ts = std::mem::take(&mut self.ts);
        for (lb, i) in self.tree.nearest_first(q) {
            if lb > best_d2 {
                break;
            }
            let piece = &self.pieces[i];
            candidates(piece, q, &mut self.numerators, &mut ts);
            for &t in &ts {
                piece.point(t, &mut self.work, &mut self.pt);
                let d2 = dist2(&self.pt, q);
                if d2 < best_d2 {
                    best_d2 = d2;
                    best_u = piece.global(t);
                    best_point.copy_from_slice(&self.pt);
                }
            }
        }
        self.ts = ts;
        (best_u, best_d2.sqrt())
    }
}

#[inline]
fn dist2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}
