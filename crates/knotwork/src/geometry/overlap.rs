//! Coincident stretches of two curves: where two pieces trace the same points along a
//! stretch, the intersection is that stretch, reported by its two ends instead of as
//! a point (or as a refusal).
//!
//! The test follows dhermes/bezier's `coincident_parameters` (each piece's ends are
//! located on the other, the shared interval is the one between the located ends, and
//! the pieces restricted to it are compared): two pieces that coincide along a stretch
//! coincide wherever both are defined (polynomials, and rational functions, that agree
//! on an interval agree everywhere), so the stretch ends where one of the pieces ends,
//! and each end is an end of one piece lying on the other. Between the two located
//! ends `(s_a, t_a)` and `(s_b, t_b)` the pieces are compared under the affine map
//! `t(s) = t_a + (s - s_a) (t_b - t_a) / (s_b - s_a)`, the reparametrisation that
//! relates a piece to its own split halves, sub-curves, reversal, knot refinement and
//! degree elevation: `A(s) - B(t(s))` is then a polynomial of degree at most `2n` in
//! `s` (a rational piece's numerator over `w_A w_B`), so its vanishing at `2n + 3`
//! distinct points (checked within `tol`) means it vanishes on the whole stretch up to
//! rounding. Pieces related by another reparametrisation (a line with unevenly spaced
//! control points against an even one) are not recognised here; their search ends as
//! before (a contact point, or `Coincide` where the pair budget runs out).

use super::piece::{segment_distance, Piece, Work};

/// A stretch along which two curves coincide (within `tol`): `u.0 < u.1` on the first
/// curve, and the matching parameters on the second, `v.0` at `u.0` and `v.1` at
/// `u.1` (`v.0 > v.1` where the second curve runs the other way).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Overlap {
    /// The ends on the first curve, increasing.
    pub u: (f64, f64),
    /// The matching ends on the second curve.
    pub v: (f64, f64),
}

/// Starts of the search for the parameter of a point on a piece.
const STARTS: usize = 8;

/// The stretch along which the pieces `a` and `b` coincide within `tol`, in global
/// parameters, if they do along one of positive length.
pub(super) fn stretch(a: &Piece, b: &Piece, d: usize, tol: f64) -> Option<Overlap> {
    // The ends of each piece, and whether each can lie on the other piece at all: a
    // piece lies within its flatness of its chord, so an end farther than that plus
    // `tol` from the chord is not on it (most pairs stop here, before any Newton).
    let ends_of = |p: &Piece| {
        let (mut first, mut last) = (vec![0.0; d], vec![0.0; d]);
        p.ctrl_into(0, &mut first);
        p.ctrl_into(p.degree(), &mut last);
        (first, last, p.flatness())
    };
    let (a0, a1, fa) = ends_of(a);
    let (b0, b1, fb) = ends_of(b);
    let near =
        |q: &[f64], (c0, c1, f): (&[f64], &[f64], f64)| segment_distance(c0, c1, q).0 <= f + tol;
    // (may lie on the other piece, the end's point, the piece it may lie on, which
    // piece's end it is, which end).
    let tests = [
        (near(&a0, (&b0, &b1, fb)), &a0, b, true, 0.0),
        (near(&a1, (&b0, &b1, fb)), &a1, b, true, 1.0),
        (near(&b0, (&a0, &a1, fa)), &b0, a, false, 0.0),
        (near(&b1, (&a0, &a1, fa)), &b1, a, false, 1.0),
    ];
    if tests.iter().filter(|x| x.0).count() < 2 {
        return None;
    }
    let mut work = Work::default();
    let mut buf = vec![0.0; 3 * d];
    let mut ends: Vec<(f64, f64)> = Vec::with_capacity(4);
    for &(maybe, q, onto, of_a, end) in &tests {
        if let Some(x) = maybe
            .then(|| locate(onto, q, d, tol, &mut work, &mut buf))
            .flatten()
        {
            ends.push(if of_a { (end, x) } else { (x, end) });
        }
    }
    ends.sort_by(|x, y| x.0.total_cmp(&y.0));
    let (&(s0, t0), &(s1, t1)) = (ends.first()?, ends.last()?);
    // A stretch, not one point: both pieces move between its ends.
    let tiny = 1e-9;
    if s1 - s0 <= tiny || (t1 - t0).abs() <= tiny {
        return None;
    }
    let samples = 2 * a.degree().max(b.degree()) + 3;
    let (mut pa, mut pb) = (vec![0.0; d], vec![0.0; d]);
    for k in 1..=samples {
        let w = k as f64 / (samples + 1) as f64;
        a.point(s0 + w * (s1 - s0), &mut work, &mut pa);
        b.point(t0 + w * (t1 - t0), &mut work, &mut pb);
        // NaN (an overflowing point) is no agreement either.
        if super::dist(&pa, &pb).is_nan() || super::dist(&pa, &pb) > tol {
            return None;
        }
    }
    Some(Overlap {
        u: (a.global(s0), a.global(s1)),
        v: (b.global(t0), b.global(t1)),
    })
}

/// The local parameter of `p` on the piece, if the piece passes within `tol` of it:
/// Newton on `g(t) = C'(t) . (C(t) - p)` from `STARTS + 1` evenly spaced starts,
/// clamped to `[0, 1]`, keeping the nearest point found.
fn locate(
    piece: &Piece,
    p: &[f64],
    d: usize,
    tol: f64,
    work: &mut Work,
    buf: &mut [f64],
) -> Option<f64> {
    let mut best: Option<(f64, f64)> = None;
    for k in 0..=STARTS {
        let mut t = k as f64 / STARTS as f64;
        for _ in 0..30 {
            piece.derivs(t, 2, work, buf);
            let (c, c1, c2) = (&buf[..d], &buf[d..2 * d], &buf[2 * d..3 * d]);
            let (mut g, mut dg) = (0.0, 0.0);
            for i in 0..d {
                let r = c[i] - p[i];
                g += c1[i] * r;
                dg += c2[i] * r + c1[i] * c1[i];
            }
            if !(dg > 0.0 && dg.is_finite()) {
                break;
            }
            let next = (t - g / dg).clamp(0.0, 1.0);
            let done = (next - t).abs() <= 4.0 * f64::EPSILON;
            t = next;
            if done {
                break;
            }
        }
        piece.point(t, work, &mut buf[..d]);
        let gap = super::dist(&buf[..d], p);
        if gap <= tol && best.is_none_or(|(g, _)| gap < g) {
            best = Some((gap, t));
        }
    }
    best.map(|(_, t)| t)
}

/// The stretches of consecutive pairs of pieces joined into maximal ones: two join
/// where one ends where the next begins on both curves (within `tol` of each other,
/// and at parameters `1e-9` of the domains apart at most), the same way round.
pub(super) fn chained(
    mut parts: Vec<Overlap>,
    width: (f64, f64),
    mut same_point: impl FnMut(bool, f64, f64) -> bool,
) -> Vec<Overlap> {
    parts.sort_by(|x, y| x.u.0.total_cmp(&y.u.0));
    let mut out: Vec<Overlap> = Vec::new();
    for o in parts {
        if let Some(last) = out.last_mut() {
            let forward = |x: &Overlap| x.v.1 > x.v.0;
            let joins = forward(last) == forward(&o)
                && (o.u.0 - last.u.1).abs() <= 1e-9 * width.0
                && (o.v.0 - last.v.1).abs() <= 1e-9 * width.1
                && same_point(true, last.u.1, o.u.0)
                && same_point(false, last.v.1, o.v.0);
            if joins {
                last.u.1 = o.u.1;
                last.v.1 = o.v.1;
                continue;
            }
            // The same stretch found from two pairs (a piece end at a joint of the other).
            if o.u.0 >= last.u.0 && o.u.1 <= last.u.1 && forward(last) == forward(&o) {
                continue;
            }
        }
        out.push(o);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{CurveGeometry, ParamCurve};
    use crate::Bezier;

    fn cubic() -> Bezier {
        Bezier::new(vec![0., 0., 1., 2., 3., 2., 4., 0.], 2).unwrap()
    }

    #[test]
    fn a_piece_and_its_part_share_the_part() {
        let c = cubic();
        let (left, _) = c.split(0.3).unwrap();
        let (pa, pb) = (c.pieces().unwrap(), left.pieces().unwrap());
        let o = stretch(&pa[0], &pb[0], 2, 1e-12).unwrap();
        assert!(
            (o.u.0 - 0.0).abs() < 1e-12 && (o.u.1 - 0.3).abs() < 1e-12,
            "{o:?}"
        );
        assert!(
            (o.v.0 - 0.0).abs() < 1e-12 && (o.v.1 - 1.0).abs() < 1e-12,
            "{o:?}"
        );
    }

    #[test]
    fn touching_pieces_share_no_stretch() {
        // Consecutive parts of one curve meet at a point; a tangent line touches.
        let c = cubic();
        let (left, right) = c.split(0.5).unwrap();
        let (pl, pr) = (left.pieces().unwrap(), right.pieces().unwrap());
        assert_eq!(stretch(&pl[0], &pr[0], 2, 1e-9), None);
        let parabola = Bezier::new(vec![-1., 1., 0., -1., 1., 1.], 2).unwrap();
        let tangent = Bezier::new(vec![-1., 0., 1., 0.], 2).unwrap();
        let (pp, pt) = (parabola.pieces().unwrap(), tangent.pieces().unwrap());
        assert_eq!(stretch(&pp[0], &pt[0], 2, 1e-3), None);
    }

    #[test]
    fn the_points_api_still_refuses_a_shared_stretch() {
        let c = cubic();
        let e = c.intersect(&c.reversed(), 1e-9).unwrap_err();
        assert_eq!(e.rule(), "finitely_many", "{e}");
        let (points, shared) = c.intersections(&c.reversed(), 1e-9).unwrap();
        assert!(points.is_empty());
        assert_eq!(shared.len(), 1);
        let o = shared[0];
        let near = |x: f64, y: f64| (x - y).abs() < 1e-9;
        assert!(near(o.u.0, 0.0) && near(o.u.1, 1.0) && near(o.v.0, 1.0) && near(o.v.1, 0.0));
    }
}
