//! Closest point of a curve to query points: point inversion and projection (The
//! NURBS Book, 6.1, eqs. (6.3)-(6.5)).
//!
//! Global step: the pieces are visited in increasing order of the distance from the
//! query to the bounding box of their control points (a lower bound of the distance to
//! the piece, by the convex hull property), and a piece is skipped once that bound
//! exceeds the best distance found; a box tree hands the pieces out in that order
//! lazily, so that a query on a long curve visits `O(log n)` nodes, not all pieces.
//! In each visited piece the curve is sampled at
//! `4 (p + 1) + 1` parameters (the book's "evaluate at n equally spaced values" step,
//! per piece), and every discrete local minimum of the distance is refined.
//!
//! Local step: Newton's iteration for `g(u) = C'(u) . (C(u) - P) = 0`,
//! `u <- u - g / (C'' . (C - P) + |C'|^2)` (eq. (6.3)), kept inside the bracket of
//! samples around the minimum where `g` changes sign (a step outside it, or a
//! non-positive `g'`, is replaced by bisection), which clamps it to the domain as the
//! book's step (6.5) does. Convergence test: the point moves by at most `tol`,
//! `|u_{i+1} - u_i| |C'(u_i)| <= tol` (the book's (6.4) first criterion, on the step).
//! A minimum at a piece end (`g` does not change sign there) is the end itself.

#[cfg(feature = "parallel")]
use rayon::prelude::*;

use super::boxtree::BoxTree;
use super::piece::{Piece, Work};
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

/// A piece and its samples `(u, point)`, `dim + 1` per sample.
struct Sampled<'a> {
    piece: &'a Piece,
    samples: &'a [f64],
}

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
        let mut finder = Finder::new(&pieces, &tree, d, tol);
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

/// The `4 (p + 1) + 1` samples of a piece, `(u, point)` each, into `samples`.
fn sample(piece: &Piece, work: &mut Work, pt: &mut [f64], samples: &mut Vec<f64>) {
    let m = 4 * (piece.degree() + 1);
    samples.clear();
    for k in 0..=m {
        let t = k as f64 / m as f64;
        piece.point(t, work, pt);
        samples.push(piece.global(t));
        samples.extend_from_slice(pt);
    }
}

struct Finder<'a> {
    pieces: &'a [Piece],
    tree: &'a BoxTree,
    d: usize,
    tol: f64,
    work: Work,
    ders: Vec<f64>,
    samples: Vec<f64>,
    pt: Vec<f64>,
    d2: Vec<f64>,
}

impl<'a> Finder<'a> {
    fn new(pieces: &'a [Piece], tree: &'a BoxTree, d: usize, tol: f64) -> Self {
        Finder {
            pieces,
            tree,
            d,
            tol,
            work: Work::default(),
            ders: vec![0.0; 3 * d],
            samples: Vec::new(),
            pt: vec![0.0; d],
            d2: Vec::new(),
        }
    }

    /// The closest parameter and distance to `q`; the point goes to `best_point`.
    /// Pieces come in increasing order of their box's distance (ties by index) from
    /// the box tree, and the search stops at the first whose box is farther than the
    /// best point found: the order and the stop of a sort of every piece's bound.
    fn query(&mut self, q: &[f64], best_point: &mut [f64]) -> (f64, f64) {
        let d = self.d;
        let (mut best_u, mut best_d2) = (f64::NAN, f64::INFINITY);
        let mut samples = std::mem::take(&mut self.samples);
        for (lb, i) in self.tree.nearest_first(q) {
            if lb > best_d2 {
                break;
            }
            let piece = &self.pieces[i];
            sample(piece, &mut self.work, &mut self.pt, &mut samples);
            let s = Sampled {
                piece,
                samples: &samples,
            };
            let stride = d + 1;
            let m = s.samples.len() / stride;
            self.d2.clear();
            for k in 0..m {
                let p = &s.samples[k * stride + 1..(k + 1) * stride];
                self.d2.push(dist2(p, q));
            }
            for k in 0..m {
                let here = self.d2[k];
                let left = if k > 0 { self.d2[k - 1] } else { f64::INFINITY };
                let right = if k + 1 < m {
                    self.d2[k + 1]
                } else {
                    f64::INFINITY
                };
                if here > left || here > right {
                    continue;
                }
                let (u, d2) = self.refine(&s, k, q);
                if d2 < best_d2 {
                    best_d2 = d2;
                    best_u = u;
                    best_point.copy_from_slice(&self.ders[..d]);
                }
            }
        }
        self.samples = samples;
        (best_u, best_d2.sqrt())
    }

    /// `g(u)` and `g'(u)`, leaving the point in `ders[..d]` and `C'` in `ders[d..2d]`.
    fn g(&mut self, piece: &Piece, u: f64, q: &[f64]) -> (f64, f64, f64) {
        let d = self.d;
        piece.derivs(piece.local(u), 2, &mut self.work, &mut self.ders);
        let (mut g, mut gp, mut v2) = (0.0, 0.0, 0.0);
        for (c, &qc) in q.iter().enumerate() {
            let r = self.ders[c] - qc;
            let d1 = self.ders[d + c];
            g += d1 * r;
            gp += self.ders[2 * d + c] * r + d1 * d1;
            v2 += d1 * d1;
        }
        (g, gp, v2.sqrt())
    }

    /// Refines the local minimum at sample `k`; returns `(u, distance^2)` with the point
    /// in `ders[..d]`.
    fn refine(&mut self, s: &Sampled<'_>, k: usize, q: &[f64]) -> (f64, f64) {
        let stride = self.d + 1;
        let m = s.samples.len() / stride;
        let uk = s.samples[k * stride];
        let (gk, _, _) = self.g(s.piece, uk, q);
        let bracket = if gk > 0.0 && k > 0 {
            Some((s.samples[(k - 1) * stride], uk))
        } else if gk < 0.0 && k + 1 < m {
            Some((uk, s.samples[(k + 1) * stride]))
        } else {
            None
        };
        let Some((mut lo, mut hi)) = bracket else {
            let d2 = dist2(&self.ders[..self.d], q);
            return (uk, d2);
        };
        let (glo, _, _) = self.g(s.piece, lo, q);
        let (ghi, _, _) = self.g(s.piece, hi, q);
        if glo > 0.0 || ghi < 0.0 {
            // No sign change: the minimum of the bracket is at the sample.
            self.g(s.piece, uk, q);
            return (uk, dist2(&self.ders[..self.d], q));
        }
        let mut u = uk;
        for _ in 0..100 {
            let (g, gp, speed) = self.g(s.piece, u, q);
            if g == 0.0 {
                break;
            }
            if g < 0.0 {
                lo = lo.max(u);
            } else {
                hi = hi.min(u);
            }
            let mut next = if gp > 0.0 { u - g / gp } else { f64::NAN };
            if !(next >= lo && next <= hi) {
                next = 0.5 * (lo + hi);
            }
            let step = (next - u).abs() * speed;
            u = next;
            if step <= self.tol || hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(lo.abs()) {
                break;
            }
        }
        self.g(s.piece, u, q);
        (u, dist2(&self.ders[..self.d], q))
    }
}

#[inline]
fn dist2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}
