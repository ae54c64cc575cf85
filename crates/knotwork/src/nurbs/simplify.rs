//! [`Nurbs::simplify`] of an open curve in one sweep, with the removals of the loop that
//! retries every knot from the first after each success.
//!
//! That loop removes, again and again, the first knot that [`Nurbs::remove_knot`] can
//! remove, and costs `O(n)` removal tests per removal. A removal test is local (A5.8 on
//! a window of the homogeneous curve, see `bspline::sweep`) but for four numbers of the
//! whole curve: the tolerance left `tol_s`, the smallest weight `w_min` and the largest
//! norm `M = |P|_max` of the curve (the homogeneous tolerance is
//! `tol_s w_min / (1 + M)`), and the largest norm `F` of the points outside the window
//! (the new curve's `|P|_max` is the larger of `F` and the window's). A test that
//! failed fails again while its window is unchanged, `tol_s` and `w_min` have not grown
//! and `M` and `F` have not shrunk (more copies go only with a larger homogeneous
//! tolerance, and each is accepted only with a smaller bound). So the sweep retries
//! the knots near each removal, as [`crate::BSpline::simplify`] does, and further back
//! only where one of those numbers moved the wrong way: from the first knot when `w_min`
//! grew or `M` shrank, from the knots whose windows hold the largest point behind when
//! the removal lowered the largest norm of its window below it.
//!
//! The curve made from a removal divides and multiplies again by the weights
//! (`Nurbs::from_homogeneous`, then `Nurbs::new`): its Cartesian points are the
//! removal's homogeneous points over their weights, and its homogeneous points those
//! times the weights. The sweep holds the latter; doing so once more must change
//! nothing (it is checked for every point, and the loop runs instead if it would).

use super::ops::NurbsRemoval;
use super::Nurbs;
use crate::bspline::sweep::{Extremes, Sweep};
use crate::bspline::BSpline;
use crate::error::Result;
use crate::knots::KnotVector;

/// `h` as the curve made from it holds it: `w (h / w)` per coordinate, `w` last.
fn settle(h: &[f64], out: &mut Vec<f64>) {
    let d = h.len() - 1;
    let w = h[d];
    out.extend(h[..d].iter().map(|&x| w * (x / w)));
    out.push(w);
}

/// Whether settling the homogeneous points `h` (flat, `hd` per point) into `out`
/// gives points that settle to themselves.
fn settled(h: &[f64], hd: usize, out: &mut Vec<f64>) -> bool {
    out.clear();
    let mut again = Vec::with_capacity(hd);
    for pt in h.chunks_exact(hd) {
        let at = out.len();
        settle(pt, out);
        again.clear();
        settle(&out[at..], &mut again);
        if again != out[at..] {
            return false;
        }
    }
    true
}

/// The extremes of the homogeneous points `h`.
fn extremes(h: &[f64], hd: usize) -> Extremes {
    h.chunks_exact(hd)
        .map(|pt| Extremes::of(pt, 0))
        .reduce(Extremes::and)
        .expect("a window has points")
}

/// A removal the test accepted.
struct Accepted {
    removed: usize,
    bound: f64,
    /// The window as A5.8 left it.
    window: BSpline,
    /// The largest norm of the window's points before.
    old_norm: f64,
}

/// The latest removal's window, whose Cartesian points are still its homogeneous
/// points (not yet settled) over the weights.
struct Latest {
    start: usize,
    raw: Vec<f64>,
    fresh: f64,
    settled: f64,
}

/// The sweep's state between removals.
struct Simplify {
    sweep: Sweep,
    hd: usize,
    tol: f64,
    /// `|P|_max` of the current curve.
    norm: f64,
    latest: Option<Latest>,
    removed: usize,
    bound: f64,
}

/// [`Nurbs::simplify`] of a non-periodic curve; `None` where settling is not exact (the
/// caller then runs the loop).
pub(super) fn simplify_open(curve: &Nurbs, tol: f64) -> Result<Option<NurbsRemoval>> {
    let homog = &curve.homog;
    let hd = homog.dim();
    let mut scratch = Vec::new();
    if !settled(homog.control_points(), hd, &mut scratch) || scratch != homog.control_points() {
        return Ok(None);
    }
    let mut s = Simplify {
        sweep: Sweep::tracked(homog),
        hd,
        tol,
        norm: curve.max_norm(),
        latest: None,
        removed: 0,
        bound: 0.0,
    };
    let (a, b) = homog.domain();
    let p = s.sweep.degree();
    let mut i = 0;
    while i < s.sweep.n_knots() {
        let u = s.sweep.knot(i);
        let r = s.sweep.last_copy(i);
        if u <= a || u >= b {
            i = r + 1;
            continue;
        }
        let before = s.sweep.extremes();
        let Some(acc) = s.attempt(r, u, before.weight)? else {
            i = r + 1;
            continue;
        };
        let near = s
            .sweep
            .first_copy(r.saturating_sub(acc.removed + 3 * p + 5));
        let Some(from) = s.accept(acc, before)? else {
            return Ok(None);
        };
        i = from.map_or(near, |f| f.min(near));
    }
    s.finish(curve).map(Some)
}

impl Simplify {
    /// [`Nurbs::remove_knot`]`(u, usize::MAX, tol_s)` on the knot whose last copy is at
    /// `r`, on its window: the same test with `M`, `w_min` and `F` of the whole curve.
    fn attempt(&mut self, r: usize, u: f64, w_min: f64) -> Result<Option<Accepted>> {
        let tol_s = (self.tol - self.bound).max(0.0);
        let tol_h = tol_s * w_min / (1.0 + self.norm);
        crate::validate::tolerance(tol_h, crate::validate::Infinite::Refused)?;
        let local = self.sweep.take_window(r)?;
        let outside = self.sweep.outside_window();
        let mut want = usize::MAX;
        while want > 0 {
            let removal = local.remove_open(u, want, tol_h)?;
            if removal.removed == 0 {
                break;
            }
            let new = extremes(removal.curve.control_points(), self.hd);
            if outside.bad + new.bad == 0 {
                let bound = removal.bound * (1.0 + outside.norm.max(new.norm)) / w_min;
                if bound <= tol_s {
                    return Ok(Some(Accepted {
                        removed: removal.removed,
                        bound,
                        old_norm: extremes(local.control_points(), self.hd).norm,
                        window: removal.curve,
                    }));
                }
            }
            want = removal.removed - 1;
        }
        Ok(None)
    }

    /// Applies an accepted removal; returns where to retry from if further back than
    /// the knots near it (`Some(None)`: only those), or `None` if settling is not exact.
    fn accept(&mut self, acc: Accepted, before: Extremes) -> Result<Option<Option<usize>>> {
        let hd = self.hd;
        let raw = acc.window.control_points();
        let mut points = Vec::with_capacity(raw.len());
        if !settled(raw, hd, &mut points) {
            return Ok(None);
        }
        let start = self.sweep.window_start();
        self.sweep.put_window(acc.window.knots().values(), &points);
        self.removed += acc.removed;
        self.bound += acc.bound;
        let latest = Latest {
            start,
            raw: raw.to_vec(),
            fresh: extremes(raw, hd).norm,
            settled: extremes(&points, hd).norm,
        };
        let after = self.sweep.extremes();
        // |P|_max of the new curve: the latest window's points divided as they are.
        let norm = if latest.settled < after.norm {
            after.norm.max(latest.fresh)
        } else {
            let n = raw.len() / hd;
            self.sweep.norm_outside(start, n).max(latest.fresh)
        };
        let shrank = norm < self.norm;
        self.norm = norm;
        self.latest = Some(latest);
        if after.weight > before.weight || shrank || after.bad < before.bad {
            return Ok(Some(Some(0)));
        }
        let n_new = points.len() / hd;
        let window_norm = extremes(&points, hd).norm;
        if acc.old_norm <= window_norm.max(self.sweep.after_window(n_new).norm) {
            return Ok(Some(None));
        }
        // F shrank for the windows holding the largest point behind, if any.
        let behind = self.sweep.before_window();
        let p = self.sweep.degree();
        Ok(Some(Some(if acc.old_norm <= behind.norm {
            self.sweep.first_copy(behind.at.saturating_sub(p + 2))
        } else {
            0
        })))
    }

    /// The curve made from the last removal (or the curve itself if none).
    fn finish(self, curve: &Nurbs) -> Result<NurbsRemoval> {
        let Some(latest) = self.latest else {
            return Ok(NurbsRemoval {
                curve: curve.clone(),
                removed: 0,
                bound: 0.0,
            });
        };
        let h = self.sweep.finish()?;
        let (hd, p) = (self.hd, h.degree());
        let mut control = h.control_points().to_vec();
        control[latest.start * hd..latest.start * hd + latest.raw.len()]
            .copy_from_slice(&latest.raw);
        let h = BSpline::new(
            KnotVector::new(h.knots().values().to_vec())?,
            control,
            hd,
            p,
        )?;
        Ok(NurbsRemoval {
            curve: Nurbs::from_homogeneous(h)?,
            removed: self.removed,
            bound: self.bound,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The clamped NURBS curve of degree `p` on uniform knots through `(point, weight)`s.
    fn nurbs(p: usize, pts: impl Iterator<Item = ([f64; 2], f64)>) -> Nurbs {
        let (control, weights): (Vec<[f64; 2]>, Vec<f64>) = pts.unzip();
        let knots = KnotVector::clamped(control.len(), p).unwrap();
        Nurbs::new(knots, control.concat(), 2, weights, p).unwrap()
    }

    /// `c` refined with `extra` knots between its own, its points then moved by
    /// about `eps` (so that some removals pass a tolerance and others do not).
    fn refined(c: &Nurbs, extra: usize, eps: f64) -> Nurbs {
        let (a, b) = c.domain();
        let knots: Vec<f64> = (0..extra)
            .map(|k| a + (b - a) * (k as f64 + 0.5 + 0.3 * (k as f64).sin()) / extra as f64)
            .collect();
        let r = c.refine(&knots).unwrap();
        let control: Vec<f64> = r
            .control_points()
            .iter()
            .enumerate()
            .map(|(i, x)| x + eps * (i as f64 * 1.7).sin())
            .collect();
        let p = r.degree();
        Nurbs::new(r.knots().clone(), control, 2, r.weights().to_vec(), p).unwrap()
    }

    #[test]
    fn the_sweep_removes_what_the_restarting_loop_removes() {
        let n = 40;
        let x = |i: usize| i as f64;
        let wavy = |i: usize| 1.0 + 0.4 * (x(i) / 2.0).sin();
        let bases: Vec<(&str, Nurbs)> = vec![
            // The bench's band, norms growing along the curve (the largest at the end).
            (
                "band",
                nurbs(3, (0..n).map(|i| ([x(i), (x(i) / 3.0).sin()], wavy(i)))),
            ),
            // Norms shrinking along the curve (the largest at the start).
            (
                "shrinking",
                nurbs(3, (0..n).map(|i| ([x(n - i), (x(i) / 2.5).cos()], wavy(i)))),
            ),
            // The largest norm inside, where removals change the points.
            (
                "bump",
                nurbs(
                    3,
                    (0..n).map(|i| {
                        let t = x(i) / x(n);
                        ([40.0 * (3.0 * t).sin(), 40.0 * (2.0 * t).sin()], wavy(i))
                    }),
                ),
            ),
            // Unit weights (a B-spline), quadratic.
            (
                "unit",
                nurbs(
                    2,
                    (0..n).map(|i| ([(x(i) / 3.0).cos(), (x(i) / 3.0).sin()], 1.0)),
                ),
            ),
            // Weights varying fast, the smallest inside.
            (
                "weights",
                nurbs(
                    3,
                    (0..n).map(|i| ([x(i), (x(i) / 4.0).sin()], 0.5 + (x(i) * 0.37).cos().abs())),
                ),
            ),
            (
                "circle",
                Nurbs::circle([1.0, -2.0], 3.0)
                    .unwrap()
                    .clamped_form()
                    .unwrap(),
            ),
        ];
        let mut total = 0;
        for (name, base) in &bases {
            for eps in [0.0, 1e-7, 1e-4] {
                let c = refined(base, 200, eps);
                for tol in [0.0, 1e-9, 1e-6, 1e-4, 1e-2, 10.0] {
                    let new = c.simplify(tol).unwrap();
                    let old = c.simplify_restarting(tol).unwrap();
                    assert_eq!(new, old, "{name}, eps {eps}, tol {tol}");
                    total += new.removed;
                }
            }
        }
        assert!(total > 1000, "only {total} removals: the cases test little");
    }
}
