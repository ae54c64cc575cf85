//! Intersections: curve with curve, a 2-D curve with itself, a curve with a line or
//! a plane.
//!
//! **Curve with curve.** Bezier subdivision (Lane & Riesenfeld 1980; Sederberg &
//! Nishita, "Curve intersection using Bezier clipping", CAD 22 (1990), 1, for the
//! subdivision variant): every pair of pieces whose control-point boxes, grown by
//! `tol`, overlap is halved (each piece that is not yet flat) until both pieces lie
//! within `tol` of their chords; a pair whose chords come within `tol` plus the two
//! flatness bounds of each other is a candidate, started from the chords' closest
//! points. Pieces whose boxes are apart by more than `tol` cannot meet (convex hull
//! property), so no intersection farther than `tol` from both curves is lost, and
//! a tangential touch, where the curves stay within `tol` of each other over a
//! stretch, gives a run of candidates instead of none. Each candidate is refined by
//! Gauss-Newton on `C_1(s) - C_2(t) = 0` (Newton's method in 2-D), clamped to the
//! domains; in 2-D, where the tangents are nearly parallel, also by Newton on the
//! tangency system `(C_2 - C_1) . C_1' = 0`, `C_1' x C_2' = 0`, which is regular at a
//! touch (where the first system is singular) when the curvatures differ. Refined
//! points with `|C_1(s) - C_2(t)| <= tol` are kept, and two of them are one
//! intersection when the curves stay within `tol` of each other along the straight
//! path between their parameters (checked at three points): the duplicates of one
//! crossing and the run of one touch merge, into the one with the smallest gap. Each
//! refined point is compared only with the points kept in its own connected region of
//! the search's leaf cells (see `contact`), so that the merge, like the search, costs
//! `O(n log n)` for curves of `n` pieces that cross each other `O(n)` times.
//! If the subdivision of one pair of pieces passes a budget of pairs, the curves
//! coincide along a stretch there (infinitely many intersections) and the call fails.
//!
//! **Self-intersections (2-D).** The pairs of distinct pieces as above, and inside a
//! piece: a piece whose hodograph directions `p_j - p_i` (`j > i`; for rational pieces
//! these hold the derivative's direction too: Floater, "Derivatives of rational Bezier
//! curves", CAGD 9 (1992)) lie in an open half-plane is monotone along a direction,
//! so it has no self-intersection; otherwise it is halved and its halves are
//! intersected with each other. Solutions on the diagonal `u = v` (the joints of
//! adjacent parts, cusps) are dropped.
//!
//! **Line and plane.** The signed distance `f(u) = n . (C(u) - q)` is itself a
//! B-spline (rational with the curve), whose Bezier coefficients are `n . (p_i - q)`
//! (times `w_i`): its sign changes are its roots (see `roots`), and its local extrema
//! with `|f| <= tol` are the tangential touches (roots of `f'`); they are merged as
//! above.

use super::boxtree::BoxTree;
use super::contact::{self, Cell, Point, Tally};
use super::overlap::{self, Overlap};
use super::piece::{bernstein_mul, Piece, PieceEval};
use super::roots::{derivative, eval, sign_change_roots};
use super::{check_dim, check_tol, dot, norm, ParamCurve};
use crate::error::{Error, ErrorKind, Result};

/// One intersection of two curves (or of a curve with itself).
#[derive(Debug, Clone, PartialEq)]
pub struct CurveIntersection {
    /// The parameter on the first curve.
    pub u: f64,
    /// The parameter on the second curve (for a self-intersection `v > u`).
    pub v: f64,
    /// The point, `C_1(u)`; `|C_1(u) - C_2(v)| <= tol`.
    pub point: Vec<f64>,
}

/// One intersection of a curve with a line `q + t d`.
#[derive(Debug, Clone, PartialEq)]
pub struct LineIntersection {
    /// The curve parameter.
    pub u: f64,
    /// The line parameter of the point's projection: `t = d . (C(u) - q) / |d|^2`.
    pub t: f64,
    /// The point `C(u)`, within `tol` of the line.
    pub point: Vec<f64>,
}

/// One intersection of a curve with a plane.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneIntersection {
    /// The curve parameter.
    pub u: f64,
    /// The point `C(u)`, within `tol` of the plane.
    pub point: Vec<f64>,
}

/// Pairs examined at most, per pair of pieces, before the curves are declared
/// coincident there.
const MAX_PAIRS: usize = 100_000;
/// Halvings of a piece at most in a pair's search (parameter widths `2^-52` of it).
const MAX_DEPTH: usize = 52;
/// Halvings of a piece in the search for its own loops.
const MAX_SELF_DEPTH: usize = 24;

// ---------------------------------------------------------------------------------
// Line and plane
// ---------------------------------------------------------------------------------

pub(crate) fn intersect_line<C: ParamCurve + ?Sized>(
    curve: &C,
    point: &[f64],
    direction: &[f64],
    tol: f64,
) -> Result<Vec<LineIntersection>> {
    let len = checked_flat(curve.dim(), tol, point, "direction", direction)?;
    let n = [-direction[1] / len, direction[0] / len];
    let hits = hyperplane(curve, point, &n, tol, "line")?;
    Ok(hits
        .into_iter()
        .map(|(u, p)| {
            let t = line_parameter(point, direction, len, &p);
            LineIntersection { u, t, point: p }
        })
        .collect())
}

/// `t` with `p = point + t direction`: `d . (p - point) / |d|^2`. Where `|d|^2`
/// overflows or underflows (a direction near `1e300` or `5e-324`: the quotient was
/// `0`, `inf / inf` or `0 / 0`) or the quotient does, by the direction scaled to a
/// largest component of 1, leaving out its zero components (`0 inf` is NaN): the terms
/// have the sign of `t`, so only the exact value's overflow gives `±inf`.
fn line_parameter(point: &[f64], d: &[f64], len: f64, p: &[f64]) -> f64 {
    let sq = len * len;
    let t = (d[0] * (p[0] - point[0]) + d[1] * (p[1] - point[1])) / sq;
    if t.is_finite() && sq.is_finite() && sq >= f64::MIN_POSITIVE {
        return t;
    }
    let s = d[0].abs().max(d[1].abs());
    let e = [d[0] / s, d[1] / s];
    let along: f64 = (0..2)
        .filter(|&i| e[i] != 0.0)
        .map(|i| e[i] * (p[i] - point[i]))
        .sum();
    along / dot(&e, &e) / s
}

pub(crate) fn intersect_plane<C: ParamCurve + ?Sized>(
    curve: &C,
    point: &[f64],
    normal: &[f64],
    tol: f64,
) -> Result<Vec<PlaneIntersection>> {
    let len = checked_flat(curve.dim(), tol, point, "normal", normal)?;
    let n: Vec<f64> = normal.iter().map(|x| x / len).collect();
    Ok(hyperplane(curve, point, &n, tol, "plane")?
        .into_iter()
        .map(|(u, point)| PlaneIntersection { u, point })
        .collect())
}

/// The checks of a line's or a plane's intersection: the curve's dimension (2 for a
/// line, given by its `"direction"`; 3 for a plane, by its `"normal"`), `tol`, the
/// point and that vector (finite, of that dimension, not zero). Returns its length.
fn checked_flat(
    dim: usize,
    tol: f64,
    point: &[f64],
    argument: &'static str,
    v: &[f64],
) -> Result<f64> {
    let (operation, dims): (_, &'static [usize]) = if argument == "direction" {
        ("intersect_line", &[2])
    } else {
        ("intersect_plane", &[3])
    };
    check_dim(operation, dim, dims)?;
    let want = dims[0];
    check_tol("tol", tol)?;
    check_vector("point", point, want)?;
    check_vector(argument, v, want)?;
    let len = norm(v);
    if len == 0.0 {
        return Err(Error::ZeroVector {
            argument,
            value: v.to_vec(),
        });
    }
    Ok(len)
}

fn check_vector(argument: &'static str, v: &[f64], dim: usize) -> Result<()> {
    if v.len() != dim {
        return Err(Error::LengthMismatch {
            argument,
            expected: dim,
            got: v.len(),
        });
    }
    crate::validate::finite(argument, crate::ErrorKind::Parameter, v)
}

/// The parameters and points where `f(u) = n . (C(u) - q)` (unit `n`) vanishes or
/// touches zero within `tol`.
fn hyperplane<C: ParamCurve + ?Sized>(
    curve: &C,
    q: &[f64],
    n: &[f64],
    tol: f64,
    what: &'static str,
) -> Result<Vec<(f64, Vec<f64>)>> {
    let d = curve.dim();
    let pieces = curve.pieces()?;
    let offset = -dot(n, q);
    let mut eval_c = PieceEval::new(&pieces);
    let mut pt = vec![0.0; d];
    let mut f_at = |u: f64, pt: &mut [f64]| {
        eval_c.derivs(u, 0, pt);
        dot(n, pt) + offset
    };
    // (u, is an extremum of f)
    let mut cands: Vec<(f64, bool)> = Vec::new();
    let mut coeffs = Vec::new();
    let mut ts = Vec::new();
    let mut scratch = Vec::new();
    for piece in &pieces {
        piece.affine_numerator(n, offset, &mut coeffs);
        ts.clear();
        let lies_along = || Error::LiesAlong {
            what,
            start: piece.start,
            end: piece.end,
            tol,
        };
        sign_change_roots(&coeffs, &mut ts).map_err(|_| lies_along())?;
        cands.extend(ts.iter().map(|&t| (piece.global(t), false)));
        // Touches: extrema of f (roots of the numerator of f') within tol of zero.
        let dnum = if piece.is_rational() {
            let w: Vec<f64> = (0..=piece.degree())
                .map(|i| piece.homogeneous()[i * (d + 1) + d])
                .collect();
            let a = bernstein_mul(&derivative(&coeffs), &w);
            let b = bernstein_mul(&coeffs, &derivative(&w));
            a.iter().zip(&b).map(|(x, y)| x - y).collect()
        } else {
            derivative(&coeffs)
        };
        ts.clear();
        ts.push(0.0);
        ts.push(1.0);
        if sign_change_roots(&dnum, &mut ts).is_err() {
            // f constant on the piece.
            if eval(&coeffs, 0.0, &mut scratch).abs() <= tol {
                return Err(lies_along());
            }
            continue;
        }
        for &t in &ts {
            let u = piece.global(t);
            if f_at(u, &mut pt).abs() <= tol {
                cands.push((u, t > 0.0 && t < 1.0));
            }
        }
    }
    cands.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Merge the candidates of one contact: |f| <= tol along the way between them. The
    // contact is the extremum of f if there is one (a double root is located far more
    // accurately as a simple root of f' than as a root of f), else the smallest |f|.
    let mut groups: Vec<(f64, bool, f64)> = Vec::new(); // (u, extremum, |f|)
    for &(u, ext) in &cands {
        let fu = f_at(u, &mut pt).abs();
        if let Some(last) = groups.last_mut() {
            let u0 = last.0;
            let same = u == u0
                || (1..=3).all(|k| f_at(u0 + (u - u0) * k as f64 / 4.0, &mut pt).abs() <= tol);
            if same {
                if (ext, -fu) > (last.1, -last.2) {
                    *last = (u, ext, fu);
                }
                continue;
            }
        }
        groups.push((u, ext, fu));
    }
    Ok(groups
        .into_iter()
        .map(|(u, _, _)| {
            let mut p = vec![0.0; d];
            f_at(u, &mut p);
            (u, p)
        })
        .collect())
}

// ---------------------------------------------------------------------------------
// Curve with curve
// ---------------------------------------------------------------------------------

pub(crate) fn intersect<A, B>(a: &A, b: &B, tol: f64) -> Result<Vec<CurveIntersection>>
where
    A: ParamCurve + ?Sized,
    B: ParamCurve + ?Sized,
{
    let (points, overlaps) = intersections(a, b, tol)?;
    match overlaps.first() {
        // The points alone would hide the stretch: as before, a refusal.
        Some(o) => Err(Error::Coincide {
            u: o.u.0,
            v: o.v.0,
            tol,
        }),
        None => Ok(points),
    }
}

/// The intersections of two curves: the isolated points, and the stretches along
/// which the curves coincide within `tol` (see `overlap`), each by its two ends; no
/// point lies on a stretch.
pub(crate) fn intersections<A, B>(
    a: &A,
    b: &B,
    tol: f64,
) -> Result<(Vec<CurveIntersection>, Vec<Overlap>)>
where
    A: ParamCurve + ?Sized,
    B: ParamCurve + ?Sized,
{
    intersect_tallied(a, b, tol, &mut Tally::default())
}

/// [`intersections`], counting the merge's tests in `tally`.
fn intersect_tallied<A, B>(
    a: &A,
    b: &B,
    tol: f64,
    tally: &mut Tally,
) -> Result<(Vec<CurveIntersection>, Vec<Overlap>)>
where
    A: ParamCurve + ?Sized,
    B: ParamCurve + ?Sized,
{
    check_tol("tol", tol)?;
    let d = a.dim();
    if b.dim() != d {
        return Err(Error::DimensionMismatch {
            argument: "other",
            expected: d,
            got: b.dim(),
            purpose: "to be intersected with the curve",
        });
    }
    if d < 2 {
        return Err(Error::Dimension {
            argument: "curve",
            min: 2,
            got: d,
            purpose: "for intersections",
            kind: ErrorKind::Shape,
        });
    }
    let pa = a.pieces()?;
    let pb = b.pieces()?;
    let (search, parts) = searched_apart(&pa, &pb, d, tol)?;
    let solver = Solver {
        a: &pa,
        b: &pb,
        da: a.domain(),
        db: b.domain(),
        d,
        tol,
    };
    let overlaps = solver.chained(parts);
    let mut points = solver.solve(&search, None, tally)?;
    if !overlaps.is_empty() {
        let mut ev = solver.evaluators();
        points.retain(|x| !solver.on_overlap(&mut ev, &overlaps, (x.u, x.v, 0.0)));
    }
    Ok((points, overlaps))
}

/// The subdivision search of [`searched`], except for the pairs of pieces that
/// coincide along a stretch: those are returned as stretches instead.
fn searched_apart(
    pa: &[Piece],
    pb: &[Piece],
    d: usize,
    tol: f64,
) -> Result<(Search, Vec<Overlap>)> {
    let mut search = Search::new(d, tol);
    let mut parts = Vec::new();
    let mut near = Near::new(pb, d);
    for x in pa {
        for &j in near.of(x, tol) {
            match overlap::stretch(x, &pb[j], d, tol) {
                Some(o) => parts.push(o),
                None => search.push(x.clone(), pb[j].clone()),
            }
        }
    }
    search.run()?;
    Ok((search, parts))
}

/// The subdivision search over every pair of pieces of `pa` and `pb` whose boxes come
/// within `tol`, shared stretches included (the tests' view of the search).
#[cfg(test)]
fn searched(pa: &[Piece], pb: &[Piece], d: usize, tol: f64) -> Result<Search> {
    let mut search = Search::new(d, tol);
    let mut near = Near::new(pb, d);
    for x in pa {
        for &j in near.of(x, tol) {
            search.push(x.clone(), pb[j].clone());
        }
    }
    search.run()?;
    Ok(search)
}

pub(crate) fn self_intersections<C: ParamCurve + ?Sized>(
    curve: &C,
    tol: f64,
) -> Result<Vec<CurveIntersection>> {
    check_dim("self_intersections", curve.dim(), &[2])?;
    check_tol("tol", tol)?;
    let pieces = curve.pieces()?;
    let search = self_searched(&pieces, tol)?;
    let domain = curve.domain();
    let solver = Solver {
        a: &pieces,
        b: &pieces,
        da: domain,
        db: domain,
        d: 2,
        tol,
    };
    let period = if curve.is_closed() {
        Some(domain.1 - domain.0)
    } else {
        None
    };
    solver.solve(&search, Some(period), &mut Tally::default())
}

/// The subdivision search for self-intersections: pairs of distinct pieces whose boxes
/// come within `tol`, and the halves of each piece that is not monotone.
fn self_searched(pieces: &[Piece], tol: f64) -> Result<Search> {
    let mut search = Search::new(2, tol);
    let mut near = Near::new(pieces, 2);
    for (i, x) in pieces.iter().enumerate() {
        for &j in near.of(x, tol).iter().filter(|&&j| j > i) {
            search.push(x.clone(), pieces[j].clone());
        }
        let mut stack = vec![(x.clone(), 0usize)];
        while let Some((p, depth)) = stack.pop() {
            if depth >= MAX_SELF_DEPTH || monotone(&p) {
                continue;
            }
            let (l, r) = p.split(0.5);
            search.push(l.clone(), r.clone());
            stack.push((l, depth + 1));
            stack.push((r, depth + 1));
        }
    }
    search.run()?;
    Ok(search)
}

/// The pieces of a curve whose boxes come near a given piece's box.
///
/// A pair of pieces whose control-point boxes are more than `tol` apart is dropped by
/// the search's first test; asking a box tree for the others (in increasing index, the
/// order of a scan) keeps the search's pairs and their order while costing
/// `O(log n)` per piece instead of `O(n)`.
struct Near {
    tree: BoxTree,
    lo: Vec<f64>,
    hi: Vec<f64>,
    hits: Vec<usize>,
}

impl Near {
    fn new(pieces: &[Piece], d: usize) -> Self {
        Near {
            tree: BoxTree::new(pieces, d),
            lo: vec![0.0; d],
            hi: vec![0.0; d],
            hits: Vec::new(),
        }
    }

    /// The indices of the pieces whose boxes come within `tol` of `x`'s, increasing.
    fn of(&mut self, x: &Piece, tol: f64) -> &[usize] {
        x.ctrl_box(&mut self.lo, &mut self.hi);
        self.hits.clear();
        self.tree
            .overlapping(&self.lo, &self.hi, tol, &mut self.hits);
        &self.hits
    }
}

/// Whether every direction `p_j - p_i`, `j > i`, of a 2-D piece lies in one open
/// half-plane (the largest angular gap between them exceeds pi).
fn monotone(p: &Piece) -> bool {
    let n = p.degree();
    let mut angles = Vec::with_capacity(n * (n + 1) / 2);
    for i in 0..n {
        for j in i + 1..=n {
            let (x, y) = (p.ctrl(j, 0) - p.ctrl(i, 0), p.ctrl(j, 1) - p.ctrl(i, 1));
            if x != 0.0 || y != 0.0 {
                angles.push(y.atan2(x));
            }
        }
    }
    if angles.is_empty() {
        return true;
    }
    angles.sort_by(f64::total_cmp);
    let mut gap = angles[0] + std::f64::consts::TAU - angles[angles.len() - 1];
    for w in angles.windows(2) {
        gap = gap.max(w[1] - w[0]);
    }
    gap > std::f64::consts::PI * (1.0 + 1e-12)
}

/// The subdivision search for candidate parameter pairs.
struct Search {
    d: usize,
    tol: f64,
    roots: Vec<(Piece, Piece)>,
    /// Pairs to examine, with the halvings of each piece so far.
    stack: Vec<(Piece, Piece, (usize, usize))>,
    leaves: Vec<(f64, f64)>,
    /// For each leaf, the flatness of a piece in it that could not be halved further
    /// while farther than `tol` from its chord (0 where none): the leaf's candidate
    /// is then only as good as that.
    unresolved: Vec<f64>,
    /// The parameter rectangle of each leaf's pair of pieces.
    cells: Vec<Cell>,
    lo: [Vec<f64>; 2],
    hi: [Vec<f64>; 2],
    /// Pairs examined, over every root pair (a measure of the work, for tests).
    pairs: usize,
}

impl Search {
    fn new(d: usize, tol: f64) -> Self {
        Search {
            d,
            tol,
            roots: Vec::new(),
            stack: Vec::new(),
            leaves: Vec::new(),
            unresolved: Vec::new(),
            cells: Vec::new(),
            lo: [vec![0.0; d], vec![0.0; d]],
            hi: [vec![0.0; d], vec![0.0; d]],
            pairs: 0,
        }
    }

    fn push(&mut self, a: Piece, b: Piece) {
        self.roots.push((a, b));
    }

    /// Searches every pair pushed, each with its own budget.
    fn run(&mut self) -> Result<()> {
        for (a, b) in std::mem::take(&mut self.roots) {
            self.stack.push((a, b, (0, 0)));
            self.drain()?;
        }
        Ok(())
    }

    fn drain(&mut self) -> Result<()> {
        let (d, tol) = (self.d, self.tol);
        let mut count = 0usize;
        let mut buf = vec![0.0; 4 * d];
        while let Some((a, b, depth)) = self.stack.pop() {
            count += 1;
            self.pairs += 1;
            if count > MAX_PAIRS {
                return Err(Error::Coincide {
                    u: a.start,
                    v: b.start,
                    tol,
                });
            }
            let [lo0, lo1] = &mut self.lo;
            let [hi0, hi1] = &mut self.hi;
            a.ctrl_box(lo0, hi0);
            b.ctrl_box(lo1, hi1);
            if (0..d).any(|c| lo0[c] > hi1[c] + tol || lo1[c] > hi0[c] + tol) {
                continue;
            }
            let (fa, fb) = (a.flatness(), b.flatness());
            let (ea, eb) = (extent(lo0, hi0), extent(lo1, hi1));
            let Some((split_a, split_b)) = halvings(fa, fb, ea, eb, depth, tol) else {
                let (p1, rest) = buf.split_at_mut(d);
                let (q1, rest) = rest.split_at_mut(d);
                let (p2, q2) = rest.split_at_mut(d);
                a.ctrl_into(0, p1);
                a.ctrl_into(a.degree(), q1);
                b.ctrl_into(0, p2);
                b.ctrl_into(b.degree(), q2);
                let (s, t, dist) = segments_closest(p1, q1, p2, q2);
                if dist <= tol + fa + fb {
                    self.leaves.push((a.global(s), b.global(t)));
                    self.unresolved.push(stuck_flatness(fa, fb, depth).max(0.0));
                    self.cells.push([a.start, a.end, b.start, b.end]);
                }
                continue;
            };
            let (da, db) = (depth.0 + split_a as usize, depth.1 + split_b as usize);
            let halves = |p: Piece, split: bool| {
                if split {
                    let (l, r) = p.split(0.5);
                    vec![l, r]
                } else {
                    vec![p]
                }
            };
            let bs = halves(b, split_b);
            for x in halves(a, split_a) {
                for y in &bs {
                    self.stack.push((x.clone(), y.clone(), (da, db)));
                }
            }
        }
        Ok(())
    }
}

/// Which pieces of a pair to halve (`None`: neither, the pair is a leaf), from their
/// flatness, their boxes' diagonals and their halvings so far (`depth`).
///
/// A piece is halved while it is not within `tol` of its chord and has been halved
/// fewer than `MAX_DEPTH` times (its parameter width is then `2^-52` of its piece's:
/// halving cannot refine it further). A flat piece is still halved while it is the
/// larger of the two, so that the boxes stay comparable and keep culling (a long
/// straight piece's box would otherwise overlap every part of the other curve); and
/// of two pieces that both need halving, only the larger is halved while its box is
/// more than twice the other's: halving the small one cannot separate it from a box
/// that covers both halves, and would multiply the pairs by the halvings the large one
/// still needs (a piece with coordinates near `1e300` against one near `1`: the large
/// piece's end region shrinks to the small curve's size only after tens of halvings,
/// and halving both made their product of pairs).
fn halvings(
    fa: f64,
    fb: f64,
    ea: f64,
    eb: f64,
    depth: (usize, usize),
    tol: f64,
) -> Option<(bool, bool)> {
    let (open_a, open_b) = (depth.0 < MAX_DEPTH, depth.1 < MAX_DEPTH);
    // Beside a piece that can no longer be halved, the leaf test is no tighter than
    // its flatness: halving the other piece below that only multiplies the pairs.
    let floor = tol.max(stuck_flatness(fa, fb, depth));
    let rough_a = open_a && fa > floor;
    let rough_b = open_b && fb > floor;
    if !rough_a && !rough_b {
        return None;
    }
    let want_a = rough_a || (open_a && ea > eb);
    let want_b = rough_b || (open_b && eb > ea);
    Some(match (want_a, want_b) {
        (true, true) if ea > 2.0 * eb => (true, false),
        (true, true) if eb > 2.0 * ea => (false, true),
        pair => pair,
    })
}

/// The largest flatness of the pieces of a pair that have been halved `MAX_DEPTH`
/// times (`-inf` if neither has).
fn stuck_flatness(fa: f64, fb: f64, depth: (usize, usize)) -> f64 {
    let a = if depth.0 >= MAX_DEPTH {
        fa
    } else {
        f64::NEG_INFINITY
    };
    let b = if depth.1 >= MAX_DEPTH {
        fb
    } else {
        f64::NEG_INFINITY
    };
    a.max(b)
}

/// The size of a box: its largest half-side, `(hi - lo) / 2` in the coordinate where
/// that is largest. Halved before subtracting, so that boxes spanning `±f64::MAX`
/// stay finite (their diagonal was `inf`, and two infinite boxes compared equal).
fn extent(lo: &[f64], hi: &[f64]) -> f64 {
    lo.iter()
        .zip(hi)
        .map(|(a, b)| 0.5 * b - 0.5 * a)
        .fold(0.0, f64::max)
}

/// The closest points of the segments `p1 q1` and `p2 q2`: `(s, t, distance)`
/// (Ericson, *Real-Time Collision Detection*, 5.1.9). The offsets are scaled by a
/// power of two near the largest of them first (exact), so that their squares neither
/// overflow (segments `1e200` long gave `inf / inf`, a NaN distance, and the pair
/// was dropped) nor underflow.
fn segments_closest(p1: &[f64], q1: &[f64], p2: &[f64], q2: &[f64]) -> (f64, f64, f64) {
    let d = p1.len();
    let mut big = 0.0f64;
    for k in 0..d {
        for x in [q1[k] - p1[k], q2[k] - p2[k], p1[k] - p2[k]] {
            big = big.max(x.abs());
        }
    }
    if big == 0.0 {
        return (0.0, 0.0, 0.0);
    }
    if !big.is_finite() {
        // Offsets beyond float64 (coordinates ±MAX): the same computation on halves.
        let half = |v: &[f64]| v.iter().map(|x| 0.5 * x).collect::<Vec<f64>>();
        let (s, t, dist) = segments_closest(&half(p1), &half(q1), &half(p2), &half(q2));
        return (s, t, 2.0 * dist);
    }
    // 1 / big: the offsets at most 1 in size, so that their products cannot overflow
    // (the parameters are ratios of them: any scale gives the same ones).
    let scale = 1.0 / big;
    let (mut a, mut e, mut f, mut c, mut b) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..d {
        let d1 = (q1[k] - p1[k]) * scale;
        let d2 = (q2[k] - p2[k]) * scale;
        let r = (p1[k] - p2[k]) * scale;
        a += d1 * d1;
        e += d2 * d2;
        f += d2 * r;
        c += d1 * r;
        b += d1 * d2;
    }
    let (s, t) = if a == 0.0 && e == 0.0 {
        (0.0, 0.0)
    } else if a == 0.0 {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else if e == 0.0 {
        ((-c / a).clamp(0.0, 1.0), 0.0)
    } else {
        let denom = a * e - b * b;
        let mut s = if denom > 0.0 {
            ((b * f - c * e) / denom).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let mut t = (b * s + f) / e;
        if t < 0.0 {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else if t > 1.0 {
            t = 1.0;
            s = ((b - c) / a).clamp(0.0, 1.0);
        }
        (s, t)
    };
    // The gap in the original units (its scaled square could underflow beside a long
    // segment's), its norm scaled by its own largest component.
    let gap: Vec<f64> = (0..d)
        .map(|k| (p1[k] - p2[k]) + s * (q1[k] - p1[k]) - t * (q2[k] - p2[k]))
        .collect();
    (s, t, robust_norm(&gap))
}

/// `|x|` without overflow or underflow of the squares (scaled by the largest `|x_k|`).
fn robust_norm(x: &[f64]) -> f64 {
    let m = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * x.iter().map(|v| (v / m) * (v / m)).sum::<f64>().sqrt()
}

/// Refinement and merging of the candidates.
struct Solver<'a> {
    a: &'a [Piece],
    b: &'a [Piece],
    da: (f64, f64),
    db: (f64, f64),
    d: usize,
    tol: f64,
}

/// Derivatives of both curves at one parameter pair.
struct Pair {
    ca: Vec<f64>,
    cb: Vec<f64>,
}

impl Solver<'_> {
    fn eval(&self, ea: &mut PieceEval, eb: &mut PieceEval, s: f64, t: f64, pair: &mut Pair) {
        ea.derivs(s, 2, &mut pair.ca);
        eb.derivs(t, 2, &mut pair.cb);
    }

    fn gap(&self, ea: &mut PieceEval, eb: &mut PieceEval, s: f64, t: f64, pair: &mut Pair) -> f64 {
        ea.derivs(s, 0, &mut pair.ca[..self.d]);
        eb.derivs(t, 0, &mut pair.cb[..self.d]);
        let mut g = 0.0;
        for c in 0..self.d {
            let x = pair.ca[c] - pair.cb[c];
            g += x * x;
        }
        g.sqrt()
    }

    /// Refines every candidate, keeps those within `tol`, merges one contact's copies.
    /// `diagonal`: for self-intersections, `Some(period)` (None for open curves): drop
    /// solutions with `u = v` (mod the period) and order `u < v`.
    fn solve(
        &self,
        search: &Search,
        diagonal: Option<Option<f64>>,
        tally: &mut Tally,
    ) -> Result<Vec<CurveIntersection>> {
        let found = self.refined(search, diagonal)?;
        let mut kept = self.merge(&found, &search.cells, tally);
        kept.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut ea = PieceEval::new(self.a);
        Ok(kept
            .into_iter()
            .map(|(u, v, _)| {
                let mut point = vec![0.0; self.d];
                ea.derivs(u, 0, &mut point);
                CurveIntersection { u, v, point }
            })
            .collect())
    }

    /// The candidates refined, those within `tol` (off the diagonal), in order.
    ///
    /// Fails ([`Error::BelowRounding`] on `tol`) where a candidate whose leaf holds a
    /// piece that halving could not bring within `tol` of its chord does not refine
    /// to a point within `tol`: the curve there moves farther than `tol` between
    /// parameters `2^-52` of its piece apart (coordinates near `1e300` beside ones
    /// near 1, or a `tol` below the coordinates' rounding), so the search can neither
    /// find an intersection there nor rule one out.
    fn refined(&self, search: &Search, diagonal: Option<Option<f64>>) -> Result<Vec<Point>> {
        let (mut ea, mut eb, mut pair) = self.evaluators();
        let mut found: Vec<Point> = Vec::new();
        for (&(s0, t0), &rough) in search.leaves.iter().zip(&search.unresolved) {
            let Some((mut s, mut t, gap)) = self.refine(&mut ea, &mut eb, &mut pair, s0, t0) else {
                if rough > self.tol {
                    return Err(Error::BelowRounding {
                        argument: "tol",
                        value: self.tol,
                        floor: rough,
                        reason: "the curves move farther than that between the closest \
                                 parameters the search can tell apart",
                    });
                }
                continue;
            };
            if let Some(period) = diagonal {
                let width = self.da.1 - self.da.0;
                let near = 1e-9 * width;
                let mut sep = (s - t).abs();
                if let Some(p) = period {
                    sep = sep.min((p - sep).abs());
                }
                if sep <= near || self.degenerate_loop(&mut ea, s, t, period) {
                    continue;
                }
                if period.is_some() {
                    // A closed curve's end is its start.
                    let end = self.da.1;
                    if end - s <= near {
                        s = self.da.0;
                    }
                    if end - t <= near {
                        t = self.da.0;
                    }
                }
                if s > t {
                    std::mem::swap(&mut s, &mut t);
                }
            }
            found.push((s, t, gap));
        }
        found.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)));
        Ok(found)
    }

    /// Whether the curves stay within `tol` along the straight path from `(s0, t0)` to
    /// `(s, t)` (at three points): one contact.
    fn same_contact(&self, ev: &mut (PieceEval, PieceEval, Pair), k: Point, x: Point) -> bool {
        let ((s0, t0, _), (s, t, _)) = (k, x);
        let (ea, eb, pair) = ev;
        (s == s0 && t == t0)
            || (1..=3).all(|j| {
                let w = j as f64 / 4.0;
                self.gap(ea, eb, s0 + w * (s - s0), t0 + w * (t - t0), pair) <= self.tol
            })
    }

    /// The contacts of the refined points `found` (see `contact`): the one with the
    /// smallest gap of each.
    fn merge(&self, found: &[Point], cells: &[Cell], tally: &mut Tally) -> Vec<Point> {
        let region = contact::regions(cells, found);
        let mut ev = self.evaluators();
        contact::merge(found, &region, cells.len(), tally, |k, x| {
            self.same_contact(&mut ev, k, x)
        })
    }

    /// The stretches of the pairs of pieces joined into maximal ones.
    fn chained(&self, parts: Vec<Overlap>) -> Vec<Overlap> {
        let (mut ea, mut eb, _) = self.evaluators();
        let (mut p, mut q) = (vec![0.0; self.d], vec![0.0; self.d]);
        let widths = (self.da.1 - self.da.0, self.db.1 - self.db.0);
        overlap::chained(parts, widths, |first, x, y| {
            let e = if first { &mut ea } else { &mut eb };
            e.derivs(x, 0, &mut p);
            e.derivs(y, 0, &mut q);
            super::dist(&p, &q) <= self.tol
        })
    }

    /// Whether the point `x` belongs to one of the stretches: inside its parameter
    /// box, or one contact with one of its ends (the pair of pieces beside a stretch
    /// meets it where it ends).
    fn on_overlap(
        &self,
        ev: &mut (PieceEval, PieceEval, Pair),
        overlaps: &[Overlap],
        x: Point,
    ) -> bool {
        overlaps.iter().any(|o| {
            let (vlo, vhi) = (o.v.0.min(o.v.1), o.v.0.max(o.v.1));
            (o.u.0 <= x.0 && x.0 <= o.u.1 && vlo <= x.1 && x.1 <= vhi)
                || self.same_contact(ev, (o.u.0, o.v.0, 0.0), x)
                || self.same_contact(ev, (o.u.1, o.v.1, 0.0), x)
        })
    }

    fn evaluators(&self) -> (PieceEval<'_>, PieceEval<'_>, Pair) {
        let d = self.d;
        (
            PieceEval::new(self.a),
            PieceEval::new(self.b),
            Pair {
                ca: vec![0.0; 3 * d],
                cb: vec![0.0; 3 * d],
            },
        )
    }

    /// Whether the curve between `u` and `v` (the shorter way round a closed curve)
    /// stays within `tol` of `C(u)`: a joint or a cusp, not a loop (2-D).
    fn degenerate_loop(&self, ea: &mut PieceEval, u: f64, v: f64, period: Option<f64>) -> bool {
        let (lo, hi) = (u.min(v), u.max(v));
        let (start, len) = match period {
            Some(p) if hi - lo > 0.5 * p => (hi, p - (hi - lo)),
            _ => (lo, hi - lo),
        };
        let (mut base, mut q) = ([0.0; 2], [0.0; 2]);
        ea.derivs(start, 0, &mut base);
        (1..8).all(|k| {
            let mut w = start + len * k as f64 / 8.0;
            if let Some(p) = period {
                if w > self.da.1 {
                    w -= p;
                }
            }
            ea.derivs(w, 0, &mut q);
            super::dist(&base, &q) <= self.tol
        })
    }

    /// Gauss-Newton (2-D: Newton) from `(s, t)`, then in 2-D the tangency system when
    /// the tangents are nearly parallel; `(s, t, gap)` if the gap ends `<= tol`.
    fn refine(
        &self,
        ea: &mut PieceEval,
        eb: &mut PieceEval,
        pair: &mut Pair,
        s0: f64,
        t0: f64,
    ) -> Option<(f64, f64, f64)> {
        let d = self.d;
        let (mut s, mut t) = (s0, t0);
        let mut sin = 1.0;
        for _ in 0..60 {
            self.eval(ea, eb, s, t, pair);
            let (ca, cb) = (&pair.ca, &pair.cb);
            // J = [C_1', -C_2'], r = C_1 - C_2; (J^T J) delta = -J^T r.
            let (mut aa, mut ab, mut bb, mut ar, mut br, mut rr) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            for c in 0..d {
                let (x, y, r) = (ca[d + c], -cb[d + c], ca[c] - cb[c]);
                aa += x * x;
                ab += x * y;
                bb += y * y;
                ar += x * r;
                br += y * r;
                rr += r * r;
            }
            if rr == 0.0 {
                break;
            }
            let det = aa * bb - ab * ab;
            sin = if aa > 0.0 && bb > 0.0 {
                (det.max(0.0) / (aa * bb)).sqrt()
            } else {
                0.0
            };
            // Levenberg-Marquardt damping keeps the step finite at a tangency.
            let mu = 1e-14 * (aa + bb) + f64::MIN_POSITIVE;
            let det = (aa + mu) * (bb + mu) - ab * ab;
            if !(det > 0.0 && det.is_finite()) {
                // Constant pieces (degree 0: J = 0, mu^2 underflows) or derivatives beyond
                // float64: no Newton step (0 / 0 was NaN); the start is the answer.
                break;
            }
            let ds = -((bb + mu) * ar - ab * br) / det;
            let dt = -((aa + mu) * br - ab * ar) / det;
            let ns = (s + ds).clamp(self.da.0, self.da.1);
            let nt = (t + dt).clamp(self.db.0, self.db.1);
            let step = (ns - s).abs() * aa.sqrt() + (nt - t).abs() * bb.sqrt();
            let moved = ns != s || nt != t;
            s = ns;
            t = nt;
            if !moved || step <= 1e-3 * f64::EPSILON * (1.0 + rr.sqrt()) {
                break;
            }
        }
        let mut best = (s, t, self.gap(ea, eb, s, t, pair));
        if d == 2 && sin < 1e-4 {
            if let Some((ts, tt)) = self.tangency(ea, eb, pair, s, t) {
                let g = self.gap(ea, eb, ts, tt, pair);
                if g <= best.2.max(self.tol) && g <= self.tol {
                    best = (ts, tt, g);
                }
            }
        }
        (best.2 <= self.tol).then_some(best)
    }

    /// Newton on `F_1 = (C_2(t) - C_1(s)) . C_1'(s)`, `F_2 = C_1'(s) x C_2'(t)` (2-D).
    fn tangency(
        &self,
        ea: &mut PieceEval,
        eb: &mut PieceEval,
        pair: &mut Pair,
        s0: f64,
        t0: f64,
    ) -> Option<(f64, f64)> {
        let cross = |a: &[f64], b: &[f64]| a[0] * b[1] - a[1] * b[0];
        let (mut s, mut t) = (s0, t0);
        for _ in 0..50 {
            self.eval(ea, eb, s, t, pair);
            let (ca, cb) = (&pair.ca, &pair.cb);
            let (p1, d1, dd1) = (&ca[0..2], &ca[2..4], &ca[4..6]);
            let (p2, d2, dd2) = (&cb[0..2], &cb[2..4], &cb[4..6]);
            let r = [p2[0] - p1[0], p2[1] - p1[1]];
            let f1 = r[0] * d1[0] + r[1] * d1[1];
            let f2 = cross(d1, d2);
            let j11 = -(d1[0] * d1[0] + d1[1] * d1[1]) + r[0] * dd1[0] + r[1] * dd1[1];
            let j12 = d2[0] * d1[0] + d2[1] * d1[1];
            let j21 = cross(dd1, d2);
            let j22 = cross(d1, dd2);
            let det = j11 * j22 - j12 * j21;
            if det == 0.0 || !det.is_finite() {
                return None;
            }
            let ds = -(j22 * f1 - j12 * f2) / det;
            let dt = -(j11 * f2 - j21 * f1) / det;
            let ns = (s + ds).clamp(self.da.0, self.da.1);
            let nt = (t + dt).clamp(self.db.0, self.db.1);
            let moved = ns != s || nt != t;
            let small = (ns - s).abs() <= 4.0 * f64::EPSILON * (1.0 + s.abs())
                && (nt - t).abs() <= 4.0 * f64::EPSILON * (1.0 + t.abs());
            s = ns;
            t = nt;
            if !moved || small {
                return Some((s, t));
            }
        }
        Some((s, t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_points_of_segments() {
        let (s, t, d) = segments_closest(&[0., 0.], &[2., 0.], &[1., -1.], &[1., 1.]);
        assert_eq!((s, t, d), (0.5, 0.5, 0.0));
        let (s, t, d) =
            segments_closest(&[0., 0., 0.], &[1., 0., 0.], &[2., 1., 0.], &[2., 2., 0.]);
        assert_eq!((s, t), (1.0, 0.0));
        assert!((d - 2f64.sqrt()).abs() < 1e-15);
    }

    /// The merge as it was: every point against every contact kept, in order.
    fn merge_full_scan(solver: &Solver, found: &[Point]) -> Vec<Point> {
        let mut ev = solver.evaluators();
        let mut kept: Vec<Point> = Vec::new();
        for &x in found {
            match kept
                .iter()
                .position(|&k| solver.same_contact(&mut ev, k, x))
            {
                Some(i) if x.2 < kept[i].2 => kept[i] = x,
                Some(_) => {}
                None => kept.push(x),
            }
        }
        kept
    }

    /// The clamped cubic through `(x_i, y_i)` as control points.
    fn cubic(points: impl Iterator<Item = (f64, f64)>) -> crate::BSpline {
        let pts: Vec<f64> = points.flat_map(|(x, y)| [x, y]).collect();
        crate::BSpline::clamped(pts, 2, 3, crate::KnotDomain::Standard).unwrap()
    }

    /// The bench's wiggly band, `(i, sin(i / 7) + 0.3 sin(i / 3))`, scaled in y.
    fn wiggle(n: usize, amplitude: f64) -> crate::BSpline {
        cubic((0..n).map(|i| {
            let x = i as f64;
            (x, amplitude * ((x / 7.0).sin() + 0.3 * (x / 3.0).sin()))
        }))
    }

    fn mirror(c: &crate::BSpline) -> crate::BSpline {
        c.transformed(&[1.0, 0.0, 0.0, -1.0], 2, &[0.0, 0.0])
            .unwrap()
    }

    /// The refined points, the merge by regions and the full scan of `a` with `b`
    /// (`b = None`: of `a` with itself); the count of the merge's tests.
    fn both_merges(
        a: &crate::BSpline,
        b: Option<&crate::BSpline>,
        tol: f64,
    ) -> (Vec<Point>, Vec<Point>, Vec<Point>, usize) {
        let pa = a.pieces().unwrap();
        let pb = b.map(|b| b.pieces().unwrap());
        let search = match &pb {
            Some(pb) => searched(&pa, pb, 2, tol).unwrap(),
            None => self_searched(&pa, tol).unwrap(),
        };
        let solver = Solver {
            a: &pa,
            b: pb.as_deref().unwrap_or(&pa),
            da: a.domain(),
            db: b.unwrap_or(a).domain(),
            d: 2,
            tol,
        };
        let diagonal = b.is_none().then_some(None);
        let found = solver.refined(&search, diagonal).unwrap();
        let mut tally = Tally::default();
        let by_region = solver.merge(&found, &search.cells, &mut tally);
        let full = merge_full_scan(&solver, &found);
        (found, by_region, full, tally.tests)
    }

    #[test]
    fn merge_by_regions_is_the_full_scan() {
        // Crossings (the bench's curve and its mirror, at a fine and a coarse tol, where
        // one crossing refines to many copies), curves within tol of each other all
        // along (one contact through many crossings), near-touches, and loops.
        let w = wiggle(400, 1.0);
        // A chirp: its zeros are not equally spaced (see `crossings_apart_stay_apart`).
        let chirp_of = |amplitude: f64| {
            cubic((0..400).map(move |i| {
                let x = i as f64;
                (x, amplitude * (x.powf(1.3) / 9.0).sin())
            }))
        };
        let (chirp, flat) = (chirp_of(1.0), chirp_of(1e-4));
        let line = cubic((0..400).map(|i| (i as f64, 0.0)));
        let lifted = cubic((0..400).map(|i| (i as f64, 1.0 + 1e-3 * (i as f64).cos())));
        let dome = cubic((0..400).map(|i| (i as f64, 1.0 - ((i as f64 - 200.0) / 50.0).powi(2))));
        // A prolate cycloid whose loops shrink: no two equally spaced in parameter.
        let loops = cubic((0..300).map(|i| {
            let t = i as f64 * 0.4 * (1.0 + i as f64 / 600.0);
            (t - 2.0 * t.sin(), 2.0 * t.cos())
        }));
        let cases: [(&crate::BSpline, Option<&crate::BSpline>, f64); 8] = [
            (&w, Some(&mirror(&w)), 1e-10),
            (&chirp, Some(&mirror(&chirp)), 1e-3),
            (&line, Some(&flat), 1e-3),
            (&line, Some(&flat), 1e-6),
            (&lifted, Some(&dome), 1e-3),
            (&w, Some(&line), 1e-9),
            (&loops, None, 1e-10),
            (&loops, None, 1e-2),
        ];
        for (k, (a, b, tol)) in cases.into_iter().enumerate() {
            let (found, by_region, full, _) = both_merges(a, b, tol);
            assert!(!found.is_empty(), "case {k}: no candidates");
            assert_eq!(by_region, full, "case {k}");
        }
    }

    #[test]
    fn crossings_apart_stay_apart() {
        // The curve and its mirror cross at the zeros of y (found here by the line
        // kernel). y = sin(x / 7) + 0.3 sin(x / 3) has the period P = 42 pi and
        // y(x + P / 2) = -y(x): the quarter points of the path between the crossings at
        // x and x + 2P are zeros too, so the full scan merged those two crossings (13 of
        // the 19 were left at tol 1e-4). The curves separate between them, so the
        // regions keep them apart.
        let w = wiggle(400, 1.0);
        let tol = 1e-4;
        let (_, by_region, full, _) = both_merges(&w, Some(&mirror(&w)), tol);
        let zeros = intersect_line(&w, &[0.0, 0.0], &[1.0, 0.0], 1e-12).unwrap();
        assert_eq!(zeros.len(), 19);
        assert!(full.len() < zeros.len());
        assert_eq!(by_region.len(), zeros.len());
        for (x, z) in by_region.iter().zip(&zeros) {
            // Within tol: |2 y(s)| <= tol with |y'| > 0.05 at every zero.
            assert!((x.0 - z.u).abs() <= 0.1 && x.1 == x.0, "{x:?} vs {}", z.u);
        }
    }

    #[test]
    fn merge_tests_grow_linearly() {
        // 10 times the pieces, 10 times the crossings: at most about 10 times the tests
        // (the full scan made about 100 times as many).
        let tally = |n: usize| {
            let w = wiggle(n, 1.0);
            let (found, kept, _, tests) = both_merges(&w, Some(&mirror(&w)), 1e-9);
            assert!(
                kept.len() > n / 40,
                "{} crossings for {n} points",
                kept.len()
            );
            assert!(
                tests <= 2 * found.len(),
                "{tests} tests for {} points",
                found.len()
            );
            tests
        };
        let (small, large) = (tally(300), tally(3000));
        assert!(
            large <= 12 * small,
            "{small} tests at n = 300, {large} at n = 3000"
        );
    }

    /// The fuzz finding `intersect 1243262039177389929`: a closed cubic near 1 against
    /// a quintic whose control points hold `-1e300` and `1e154`. Near its ends the
    /// quintic leaves the small curve's region within `2^-52` of its parameter range,
    /// so no halving makes it flat; the search halved the small curve to `tol` beside
    /// it (456,636 pairs at `tol = 1e-6`, 1.2 s; at `1e-12` the pair budget ran out and
    /// the call said the curves coincide). A chord `1e269` long beside an offset of
    /// `1e92` also had flatness 0 (the scaled square underflowed), and the closest
    /// points of two such chords a NaN distance. Now the work does not depend on `tol`
    /// and the call is a typed error on `tol`: it cannot be met there.
    #[test]
    fn huge_beside_small_is_bounded_work_and_a_typed_error() {
        let pa = vec![
            5.388693393145003,
            1.6692164348680212,
            -1.685697871562354,
            -4.917123389008493,
            9.306752273135,
            2.4109536654779777,
            1e-300,
            5.439035885430188,
            1e-300,
            9.805782014744409,
            3.7973149722974764,
            8.377867313083122,
            -3.670958141569292,
            6.652785344418653,
            7.066803645532385,
            7.447794990484525,
            6.094039770774902,
            3.6585265979342267,
            5.736146242953788,
            2.6771681726855423,
            7.6422464033963,
            -2.921927377529732,
            7.988942591284726,
            0.5097423696658474,
        ];
        let a = crate::BSpline::closed(pa, 2, 3).unwrap();
        let knots = crate::KnotVector::new([[0.0; 6], [1.0; 6]].concat()).unwrap();
        let pb = vec![
            7.4923980790949365,
            1e-300,
            6.30956099118157,
            -4.922276676546846,
            -1e300,
            7.668844415253421,
            -9.533714957002182,
            -4.808817472667011,
            1e-300,
            1e154,
            0.23740996175624218,
            0.5908701628852224,
        ];
        let b = crate::BSpline::new(knots, pb, 2, 5).unwrap();
        let (pa, pb) = (a.pieces().unwrap(), b.pieces().unwrap());
        for tol in [1.0, 1e-3, 1e-6, 1e-12] {
            let pairs = searched(&pa, &pb, 2, tol).unwrap().pairs;
            assert!(pairs < 5_000, "tol {tol}: {pairs} pairs");
            let e = intersect(&a, &b, tol).unwrap_err();
            assert_eq!((e.argument(), e.rule()), ("tol", "achievable"), "{e}");
        }
    }

    #[test]
    fn flatness_and_chord_distance_beside_huge_offsets() {
        // (0, 0), (5e268, 1e92), (1e269, 0): the middle point is 1e92 off the chord.
        let p = Piece::polynomial(0., 1., &[0., 0., 5e268, 1e92, 1e269, 0.], 2);
        assert_eq!(p.flatness(), 1e92);
        // Two chords 1e269 long, 3 apart: distance 3 (was NaN).
        let (_, _, d) = segments_closest(&[0., 0.], &[1e269, 0.], &[2., 3.], &[2., 1e269]);
        assert_eq!(d, 3.0);
        let m = f64::MAX;
        let (_, _, d) = segments_closest(&[-m, 0.], &[m, 0.], &[0., 1.], &[0., 2.]);
        assert_eq!(d, 1.0);
    }

    #[test]
    fn monotone_pieces() {
        let arch = Piece::polynomial(0., 1., &[0., 0., 1., 2., 2., 0.], 2);
        assert!(monotone(&arch));
        let looped = Piece::polynomial(0., 1., &[0., 0., 2., 1., -1., 1., 1., 0.], 2);
        assert!(!monotone(&looped));
    }
}
