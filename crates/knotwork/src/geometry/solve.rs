//! Roots of one coordinate of a B-spline: the parameters where `P_c(u) = value`, with
//! their multiplicities, and the extrema of a coordinate.
//!
//! Each non-empty span is one Bezier segment (A5.6), whose Bernstein coefficients of
//! `P_c - value` go to the subdivision root finder of [`super::roots`] (Lane &
//! Riesenfeld's variation-diminishing bound; roots where the sign changes). A root of
//! multiplicity `mu` is a simple root of the `(mu - 1)`-th derivative where all lower
//! derivatives vanish within their rounding: so the derivatives are searched from the
//! highest down, each root kept at the highest level where it is found, which gives
//! its multiplicity and its most accurate location; the sign-change roots of lower
//! levels inside the zone where the function cannot be told from zero,
//! `|h| <= (mu! tol / |f^(mu)(r)|)^(1/mu)`, are that same root. At a knot where the
//! spline jumps across `value` (a discontinuity), the knot is a root too, as scipy's
//! `PPoly.roots(discontinuity=True)` reports it.

use super::roots::{derivative, eval, sign_change_roots};
use crate::error::{Error, ErrorKind, Result};
use crate::BSpline;

/// A root of `P_c(u) = value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The parameter.
    pub u: f64,
    /// Its multiplicity (the first derivative of `P_c` that does not vanish there);
    /// `0` for a jump across `value` at a knot.
    pub multiplicity: usize,
}

impl BSpline {
    /// The parameters in the domain where coordinate `coordinate` equals `value`,
    /// increasing, with multiplicities (see the module documentation). Fails if the
    /// coordinate equals `value` on a whole span ([`Error::LiesAlong`]: infinitely
    /// many roots), or `coordinate >= dim`, or `value` is not finite.
    pub fn solve(&self, value: f64, coordinate: usize) -> Result<Vec<Root>> {
        self.check_coordinate(coordinate)?;
        crate::validate::finite("value", ErrorKind::Parameter, &[value])?;
        let segments = self.to_beziers()?;
        let (d, p) = (self.dim(), self.degree());
        let scale = self
            .control_points()
            .iter()
            .skip(coordinate)
            .step_by(d)
            .fold(value.abs(), |m, &x| m.max(x.abs()));
        let tol0 = 16.0 * (p + 1) as f64 * f64::EPSILON * scale;
        let mut roots: Vec<Root> = Vec::new();
        let mut previous_end: Option<f64> = None;
        for seg in &segments {
            let c: Vec<f64> = seg
                .curve
                .control_points()
                .iter()
                .skip(coordinate)
                .step_by(d)
                .map(|&x| x - value)
                .collect();
            if c.iter().all(|&x| x.abs() <= tol0) {
                return Err(Error::LiesAlong {
                    what: "value asked for",
                    start: seg.start,
                    end: seg.end,
                    tol: tol0,
                });
            }
            let first = c[0];
            if let Some(before) = previous_end {
                // A jump across the value at the knot between the spans.
                if before * first < 0.0 && before.abs() > tol0 && first.abs() > tol0 {
                    roots.push(Root {
                        u: seg.start,
                        multiplicity: 0,
                    });
                }
            }
            previous_end = Some(c[c.len() - 1]);
            for (t, mu) in segment_roots(&c, tol0) {
                let u = if t <= 0.0 {
                    seg.start
                } else if t >= 1.0 {
                    seg.end
                } else {
                    seg.start + t * (seg.end - seg.start)
                };
                roots.push(Root {
                    u,
                    multiplicity: mu,
                });
            }
        }
        Ok(merge(roots))
    }

    /// The roots of a scalar spline (`dim = 1`): [`BSpline::solve`] of `0`.
    pub fn roots(&self) -> Result<Vec<Root>> {
        if self.dim() != 1 {
            return Err(Error::DimensionNot {
                argument: "curve",
                allowed: &[1],
                got: self.dim(),
                purpose: "for roots (a scalar spline; solve(value, coordinate) for a curve)",
            });
        }
        self.solve(0.0, 0)
    }

    /// The parameters of the local extrema of coordinate `coordinate` on the domain:
    /// both ends, the roots of its derivative where the derivative changes sign (odd
    /// multiplicity, or a jump across zero) and the knots where the spline itself
    /// jumps, increasing. A closed curve has no ends.
    pub fn extrema(&self, coordinate: usize) -> Result<Vec<f64>> {
        self.check_coordinate(coordinate)?;
        let (a, b) = self.domain();
        let mut out = Vec::new();
        if !self.is_periodic() {
            out.push(a);
        }
        if self.degree() >= 1 {
            let derivative = self.derivative(1)?;
            let changes = match derivative.solve(0.0, coordinate) {
                Ok(r) => r,
                // A constant stretch: every point there is an extremum; its ends are
                // reported by the derivative's sign changes around it.
                Err(Error::LiesAlong { .. }) => Vec::new(),
                Err(e) => return Err(e),
            };
            out.extend(
                changes
                    .iter()
                    .filter(|r| r.multiplicity % 2 == 1 || r.multiplicity == 0)
                    .map(|r| r.u)
                    .filter(|&u| u > a && u < b),
            );
        }
        // Where the spline itself jumps (a knot of multiplicity degree + 1), its values
        // on either side are candidates too.
        let p = self.degree();
        out.extend(
            self.knots()
                .distinct()
                .into_iter()
                .filter(|&(v, mult)| mult > p && v > a && v < b)
                .map(|(v, _)| v),
        );
        if !self.is_periodic() {
            out.push(b);
        }
        out.sort_by(f64::total_cmp);
        out.dedup();
        Ok(out)
    }

    fn check_coordinate(&self, coordinate: usize) -> Result<()> {
        if coordinate >= self.dim() {
            return Err(Error::IndexOutOfRange {
                argument: "coordinate",
                index: coordinate,
                len: self.dim(),
            });
        }
        Ok(())
    }
}

/// The roots in `[0, 1]` of `f = sum c_i B_i` with multiplicities: `(t, mu)`.
fn segment_roots(c: &[f64], tol0: f64) -> Vec<(f64, usize)> {
    let p = c.len() - 1;
    let mut levels = vec![c.to_vec()];
    let mut tols = vec![tol0];
    for j in 1..=p {
        levels.push(derivative(&levels[j - 1]));
        // Each derivative multiplies the coefficients' rounding by about 2 (p - j + 1).
        tols.push(tols[j - 1] * 2.0 * (p - j + 1) as f64);
    }
    let mut scratch = Vec::new();
    let mut found: Vec<(f64, usize, f64)> = Vec::new(); // (t, multiplicity, zone radius)
    for j in (0..p).rev() {
        let mut candidates = Vec::new();
        if sign_change_roots(&levels[j], &mut candidates).is_err() {
            continue; // f^(j) vanishes identically: a higher level holds its roots
        }
        for t in candidates {
            if found.iter().any(|&(r, _, zone)| (t - r).abs() <= zone) {
                continue;
            }
            let vanishes = (0..j).all(|i| eval(&levels[i], t, &mut scratch).abs() <= tols[i]);
            if !vanishes {
                continue;
            }
            let mu = j + 1;
            let top = eval(&levels[mu], t, &mut scratch).abs();
            let factorial: f64 = (1..=mu).map(|i| i as f64).product();
            let zone = if top > 0.0 {
                4.0 * (factorial * tols[0] / top).powf(1.0 / mu as f64)
            } else {
                0.0
            };
            found.push((t, mu, zone.max(4.0 * f64::EPSILON)));
        }
    }
    let mut out: Vec<(f64, usize)> = found.into_iter().map(|(t, mu, _)| (t, mu)).collect();
    out.sort_by(|x, y| x.0.total_cmp(&y.0));
    out
}

/// Sorted roots with the copies at a knot shared by two spans made one (the higher
/// multiplicity kept: the spans' polynomials may vanish to different orders there).
fn merge(mut roots: Vec<Root>) -> Vec<Root> {
    roots.sort_by(|x, y| x.u.total_cmp(&y.u));
    let mut out: Vec<Root> = Vec::with_capacity(roots.len());
    for r in roots {
        match out.last_mut() {
            Some(last) if r.u == last.u => {
                last.multiplicity = last.multiplicity.max(r.multiplicity)
            }
            _ => out.push(r),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::{BSpline, KnotVector};

    fn scalar(knots: Vec<f64>, control: Vec<f64>, degree: usize) -> BSpline {
        BSpline::new(KnotVector::new(knots).unwrap(), control, 1, degree).unwrap()
    }

    #[test]
    fn double_root_is_found_once_with_multiplicity_two() {
        // (1-u)^2 - 2u(1-u) + u^2 = (1 - 2u)^2.
        let f = scalar(vec![0., 0., 0., 1., 1., 1.], vec![1., -1., 1.], 2);
        let r = f.roots().unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!((r[0].u, r[0].multiplicity), (0.5, 2));
    }

    #[test]
    fn triple_root_of_a_cubic() {
        // (2u - 1)^3 = 8u^3 - 12u^2 + 6u - 1 as a cubic Bezier: coefficients -1, 1, -1, 1.
        let f = scalar(
            vec![0., 0., 0., 0., 1., 1., 1., 1.],
            vec![-1., 1., -1., 1.],
            3,
        );
        let r = f.roots().unwrap();
        assert_eq!(r.len(), 1, "{r:?}");
        assert!(
            (r[0].u - 0.5).abs() < 1e-12 && r[0].multiplicity == 3,
            "{r:?}"
        );
    }

    #[test]
    fn jumps_and_constant_stretches() {
        let step = scalar(vec![0., 1., 2.], vec![-1., 2.], 0);
        let r = step.roots().unwrap();
        assert_eq!((r[0].u, r[0].multiplicity), (1.0, 0));
        let flat = scalar(vec![0., 0., 1., 2., 2.], vec![1., 0., 0.], 1);
        assert!(flat.roots().is_err());
        let line = scalar(vec![0., 0., 1., 1.], vec![0., 4.], 1);
        assert_eq!(line.solve(1.0, 0).unwrap()[0].u, 0.25);
        assert!(line.solve(1.0, 1).is_err());
    }
}
