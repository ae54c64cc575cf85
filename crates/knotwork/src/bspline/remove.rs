//! Knot removal (The NURBS Book, A5.8, p. 185).

use super::decompose::distance;
use super::sweep::Sweep;
use super::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;

/// The result of a knot removal (or a degree reduction): the curve and how far it may
/// have moved. `C` is the curve's type: a B-spline here, a NURBS curve in
/// [`crate::nurbs::NurbsRemoval`] (whose bound is derived there).
#[derive(Debug, Clone, PartialEq)]
pub struct Removal<C = BSpline> {
    /// The new curve.
    pub curve: C,
    /// How many copies were removed.
    pub removed: usize,
    /// A bound on `max_u |C(u) - C_new(u)|`. For a B-spline, the sum of the distances
    /// met in the removal tests. Each removal's difference of the two curves is a B-spline whose coefficients are at
    /// most this large, and the basis is a partition of unity, so the curves differ by
    /// at most this much (The NURBS Book, sec. 5.4).
    pub bound: f64,
}

/// Checks a removal tolerance: finite and `>= 0`.
fn check_removal_tol(tol: f64) -> Result<()> {
    crate::validate::tolerance(tol, crate::validate::Infinite::Refused)
}

impl BSpline {
    /// Removes the interior knot `u` up to `times` times, each removal only if the curve
    /// moves by at most `tol` (Piegl & Tiller's A5.8 test). Returns how many copies went.
    pub fn remove_knot(&self, u: f64, times: usize, tol: f64) -> Result<Removal> {
        check_removal_tol(tol)?;
        if self.periodic {
            let u = self.wrap_checked(u)?;
            self.check_removable(u)?;
            let period = self.period();
            let mut removed = times;
            let mut bound: f64 = 0.0;
            let curve = self.periodic_apply(0, |ext| {
                let mut c = ext.clone();
                for shift in [-period, 0.0, period] {
                    let r = c.remove_open(u + shift, times, tol)?;
                    removed = removed.min(r.removed);
                    bound = bound.max(r.bound);
                    c = r.curve;
                }
                Ok(c)
            })?;
            // The copies that actually went (the three shifted removals may disagree, and
            // a curve with a single span keeps its knot however often it is asked).
            let removed = removed.min(self.n_control().saturating_sub(curve.n_control()));
            return Ok(Removal {
                curve,
                removed,
                bound,
            });
        }
        self.check_removable(u)?;
        self.remove_open(u, times, tol)
    }

    fn check_removable(&self, u: f64) -> Result<()> {
        crate::validate::finite("u", ErrorKind::Parameter, &[u])?;
        let (a, b) = self.domain();
        if self.knots.multiplicity(u) == 0 {
            return Err(Error::NotAKnot { u });
        }
        if !self.periodic && (u <= a || u >= b) {
            return Err(Error::NotInside {
                argument: "u",
                value: u,
                start: a,
                end: b,
                purpose: "to be removed (removing a domain end would change the domain)",
                kind: ErrorKind::Knot,
            });
        }
        Ok(())
    }

    /// A5.8 on a non-periodic curve.
    pub(crate) fn remove_open(&self, u: f64, num: usize, tol: f64) -> Result<Removal> {
        let (p, d) = (self.degree, self.dim);
        let t = self.knots.values();
        let s = self.knots.multiplicity(u);
        let r = t.iter().rposition(|&x| x == u).expect("u is a knot");
        let n = self.n_control() - 1;
        let m = n + p + 1;
        let ord = p + 1;
        let mut pw = self.control.clone();
        let mut temp = vec![0.0; (2 * p + 2) * d];
        let (mut first, mut last) = (r as isize - p as isize, r as isize - s as isize);
        let mut removed = 0;
        let mut bound: f64 = 0.0;
        let pt = |v: &[f64], i: usize| -> Vec<f64> { v[i * d..(i + 1) * d].to_vec() };
        while removed < num.min(s) {
            let tt = removed as isize;
            let off = first - 1;
            temp[..d].copy_from_slice(&pw[(off as usize) * d..][..d]);
            let top = (last + 1 - off) as usize;
            temp[top * d..(top + 1) * d].copy_from_slice(&pw[(last as usize + 1) * d..][..d]);
            let (mut i, mut j) = (first, last);
            let (mut ii, mut jj) = (1isize, last - off);
            while j - i > tt {
                let (iu, ju) = (i as usize, j as usize);
                let alfi = (u - t[iu]) / (t[iu + ord + tt as usize] - t[iu]);
                let alfj = (u - t[ju - tt as usize]) / (t[ju + ord] - t[ju - tt as usize]);
                for c in 0..d {
                    temp[ii as usize * d + c] =
                        (pw[iu * d + c] - (1.0 - alfi) * temp[(ii as usize - 1) * d + c]) / alfi;
                    temp[jj as usize * d + c] =
                        (pw[ju * d + c] - alfj * temp[(jj as usize + 1) * d + c]) / (1.0 - alfj);
                }
                i += 1;
                ii += 1;
                j -= 1;
                jj -= 1;
            }
            let dist = if j - i < tt {
                distance(&pt(&temp, ii as usize - 1), &pt(&temp, jj as usize + 1))
            } else {
                let iu = i as usize;
                let alfi = (u - t[iu]) / (t[iu + ord + tt as usize] - t[iu]);
                let blend: Vec<f64> = (0..d)
                    .map(|c| {
                        alfi * temp[(ii as usize + tt as usize + 1) * d + c]
                            + (1.0 - alfi) * temp[(ii as usize - 1) * d + c]
                    })
                    .collect();
                distance(&pt(&pw, iu), &blend)
            };
            // The deviations of successive removals add up; stop before they pass tol.
            if dist.is_nan() || bound + dist > tol {
                break;
            }
            bound += dist;
            let (mut i, mut j) = (first, last);
            while j - i > tt {
                let (iu, ju) = (i as usize, j as usize);
                let (si, sj) = ((i - off) as usize, (j - off) as usize);
                pw[iu * d..(iu + 1) * d].copy_from_slice(&temp[si * d..(si + 1) * d]);
                pw[ju * d..(ju + 1) * d].copy_from_slice(&temp[sj * d..(sj + 1) * d]);
                i += 1;
                j -= 1;
            }
            first -= 1;
            last += 1;
            removed += 1;
        }
        if removed == 0 {
            return Ok(Removal {
                curve: self.clone(),
                removed,
                bound,
            });
        }
        let tr = removed;
        let mut knots = t.to_vec();
        knots[r + 1 - tr..=m - tr].copy_from_slice(&t[r + 1..=m]);
        knots.truncate(m + 1 - tr);
        let fout = (2 * r - s - p) / 2;
        let (mut i, mut j) = (fout, fout);
        for k in 1..tr {
            if k % 2 == 1 {
                i += 1;
            } else {
                j -= 1;
            }
        }
        for k in i + 1..=n {
            pw.copy_within(k * d..(k + 1) * d, j * d);
            j += 1;
        }
        pw.truncate((n + 1 - tr) * d);
        let curve = BSpline::new(KnotVector::new(knots)?, pw, d, p)?;
        Ok(Removal {
            curve,
            removed,
            bound,
        })
    }

    /// Removes every knot that can go while the curve moves by at most `tol` in all,
    /// interior knots in turn, each as often as it can (the bounds add up): after each
    /// success the knots are tried again from the first.
    ///
    /// Only knots near a removal see a changed curve (A5.8 is local), and the others
    /// failed before with a larger share of `tol`, so an open curve retries only from
    /// `3p + 5` knots before the last removal, on a [`Sweep`]: the same removals in
    /// `O(n p^2)` instead of `O(n^2)`.
    pub fn simplify(&self, tol: f64) -> Result<Removal> {
        check_removal_tol(tol)?;
        if self.periodic {
            return self.simplify_periodic(tol);
        }
        let (a, b) = self.domain();
        let p = self.degree;
        let mut sweep = Sweep::new(self);
        let (mut removed, mut bound) = (0, 0.0);
        let mut i = 0;
        while i < sweep.n_knots() {
            let u = sweep.knot(i);
            let r = sweep.last_copy(i);
            if u <= a || u >= b {
                i = r + 1;
                continue;
            }
            let (gone, step) = sweep.remove(r, usize::MAX, tol - bound)?;
            if gone == 0 {
                i = r + 1;
                continue;
            }
            removed += gone;
            bound += step;
            // Retry every knot whose removal test reads what this one changed.
            i = sweep.first_copy(r.saturating_sub(gone + 3 * p + 5));
        }
        Ok(Removal {
            curve: sweep.finish()?,
            removed,
            bound,
        })
    }

    /// [`Self::simplify`] of a closed curve: each removal through the periodic extension.
    fn simplify_periodic(&self, tol: f64) -> Result<Removal> {
        let interior = |c: &BSpline| {
            let (a, b) = c.domain();
            let knots = c.knots.distinct().into_iter().map(|(u, _)| u);
            knots.filter(|u| (a..b).contains(u)).collect()
        };
        remove_greedily(self.clone(), interior, |c, u, bound| {
            c.remove_knot(u, usize::MAX, tol - bound)
        })
    }
}
/// Knot removal as the definition of `simplify` reads: again and again the first of
/// `candidates(curve)` that `remove(curve, u, bound so far)` takes out, until none goes
/// (`O(n)` tests per removal). The answer is the last curve, all the knots removed and
/// the sum of the bounds. B-splines and NURBS curves share it.
pub(crate) fn remove_greedily<C>(
    curve: C,
    candidates: impl Fn(&C) -> Vec<f64>,
    mut remove: impl FnMut(&C, f64, f64) -> Result<Removal<C>>,
) -> Result<Removal<C>> {
    let (mut curve, mut removed, mut bound) = (curve, 0, 0.0);
    'again: loop {
        for u in candidates(&curve) {
            let r = remove(&curve, u, bound)?;
            if r.removed > 0 {
                removed += r.removed;
                bound += r.bound;
                curve = r.curve;
                continue 'again;
            }
        }
        return Ok(Removal {
            curve,
            removed,
            bound,
        });
    }
}
