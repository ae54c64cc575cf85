//! Flattening: a polyline within a chordal tolerance.
//!
//! Two proven bounds decide how a Bezier part is cut, and the part is halved (de
//! Casteljau) only while neither allows a few chords:
//!
//! - the convex hull bound: if every control point lies within `tol` of the chord, so
//!   does every point of the part (it lies in the hull of its control points, and the
//!   distance to a segment is convex, so its maximum over the hull is at a vertex;
//!   Lane & Riesenfeld, IEEE PAMI 2 (1980)); this is the test for rational parts;
//! - the second-difference bound of a polynomial part of degree `n`: on `N` equal
//!   parameter steps each point lies within `n (n - 1) max_i |p_i - 2 p_{i+1} +
//!   p_{i+2}| / (8 N^2)` of the chord's point at the same parameter (Filip, Magedson &
//!   Markot, "Surface algorithms using bounds on derivatives", CAGD 3 (1986), from
//!   `|C - L| <= h^2 max |C''| / 8`), so the smallest `N` with that bound `<= tol`
//!   meets `tol`; it is used when `N <= 16`, else the part is halved, which keeps the
//!   steps adaptive to where the curve bends.
//!
//! Every vertex is a point of the curve, with its parameter; the maximum distance of
//! the curve from its polyline is at most `tol` by either bound. A `tol` below the
//! rounding of the curve's own points (`16 eps` times its largest control-point
//! coordinate) cannot be certified and is refused, naming the achievable one.

use super::piece::{Piece, Work};
use super::{check_tol, ParamCurve};
use crate::error::{Error, ErrorKind, Result};

/// Halvings of one piece at most: the bound is met long before for any `tol` above
/// the rounding level of the coordinates.
const MAX_DEPTH: usize = 50;
/// Equal steps used at most instead of halving.
const MAX_UNIFORM: usize = 16;

/// The number of equal steps after which the second-difference bound is `<= tol`
/// (`usize::MAX` for rational parts, which it does not cover).
fn uniform_steps(p: &Piece, tol: f64) -> usize {
    let (n, d) = (p.degree(), p.dim());
    if p.is_rational() {
        return usize::MAX;
    }
    if n < 2 {
        return 1;
    }
    let mut m: f64 = 0.0;
    let mut second = vec![0.0; d];
    for i in 0..=n - 2 {
        for (c, x) in second.iter_mut().enumerate() {
            *x = p.ctrl(i, c) - 2.0 * p.ctrl(i + 1, c) + p.ctrl(i + 2, c);
        }
        m = m.max(super::norm(&second));
    }
    let steps = ((n * (n - 1)) as f64 * m / (8.0 * tol)).sqrt().ceil();
    if steps.is_finite() && steps <= MAX_UNIFORM as f64 {
        (steps as usize).max(1)
    } else {
        usize::MAX
    }
}

/// The smallest chordal tolerance flattening can certify: the points it computes
/// round by a few ulps of the largest coordinate `M` of the control points, and so do
/// the distances of the flatness test, so below `16 eps M` no halving can bring the
/// bound under `tol` and the subdivision would run to its depth limit (`2^50` parts, a
/// hang). Such a `tol` is refused with the achievable one in the message, as are
/// control points whose spread overflows `f64` (no distance between them is finite).
pub(crate) fn achievable_tol(control: &[f64]) -> f64 {
    16.0 * f64::EPSILON * super::magnitude(control)
}

fn check_achievable(control: &[f64], d: usize, tol: f64) -> Result<()> {
    let floor = achievable_tol(control);
    if !super::extent(control, d).is_finite() {
        return Err(Error::Unrepresentable {
            argument: "curve",
            what: "must have control points whose differences float64 holds to be flattened",
            value: super::magnitude(control),
            kind: ErrorKind::ControlPoint,
        });
    }
    if tol < floor {
        return Err(Error::BelowRounding {
            argument: "tol",
            value: tol,
            floor,
            reason: "16 eps times its largest coordinate, the rounding of its points",
        });
    }
    Ok(())
}

/// A polyline through points of a curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// The vertices, flat, `dim` per point.
    pub points: Vec<f64>,
    /// The curve parameter of each vertex, increasing (repeated only where the curve
    /// jumps, at a knot of multiplicity `degree + 1`).
    pub u: Vec<f64>,
}

pub(crate) fn flatten<C: ParamCurve + ?Sized>(curve: &C, tol: f64) -> Result<Polyline> {
    check_tol("tol", tol)?;
    let d = curve.dim();
    check_achievable(curve.control_polygon(), d, tol)?;
    let pieces = curve.pieces()?;
    let mut out = Polyline {
        points: Vec::new(),
        u: Vec::new(),
    };
    let mut pt = vec![0.0; d];
    let mut work = Work::default();
    pieces[0].ctrl_into(0, &mut pt);
    out.points.extend_from_slice(&pt);
    out.u.push(pieces[0].start);
    for piece in pieces {
        // A curve that jumps at a knot of multiplicity `p + 1`: start the piece anew
        // (its parameter repeats) instead of bridging the gap with a chord.
        piece.ctrl_into(0, &mut pt);
        if pt[..] != out.points[out.points.len() - d..] {
            out.points.extend_from_slice(&pt);
            out.u.push(piece.start);
        }
        let mut stack = vec![(piece, 0usize)];
        while let Some((p, depth)) = stack.pop() {
            if depth >= MAX_DEPTH || p.flatness() <= tol {
                p.ctrl_into(p.degree(), &mut pt);
                out.points.extend_from_slice(&pt);
                out.u.push(p.end);
                continue;
            }
            let steps = uniform_steps(&p, tol);
            if steps <= MAX_UNIFORM {
                for k in 1..=steps {
                    let t = k as f64 / steps as f64;
                    if k == steps {
                        p.ctrl_into(p.degree(), &mut pt);
                    } else {
                        p.point(t, &mut work, &mut pt);
                    }
                    out.points.extend_from_slice(&pt);
                    out.u.push(p.global(t));
                }
            } else {
                let (l, r) = p.split(0.5);
                stack.push((r, depth + 1));
                stack.push((l, depth + 1));
            }
        }
    }
    Ok(out)
}
