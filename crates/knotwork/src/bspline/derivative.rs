//! Curves derived from a B-spline: its derivative and its reversal.

use super::BSpline;
use crate::error::{Error, Result};
use crate::knots::KnotVector;

impl BSpline {
    /// The `nu`-th derivative as a B-spline of degree `degree - nu` (The NURBS
    /// Book, eq. (3.8) p. 97): `Q_i = p (P_{i+1} - P_i) / (t_{i+p+1} - t_{i+1})` on the
    /// knots `t_1 .. t_{m-1}`. The derivative of a degree-0 curve is the zero curve.
    ///
    /// Where a knot of multiplicity `p + 1` makes `t_{i+p+1} = t_{i+1}`, the basis
    /// function of `Q_i` has empty support: it is dropped together with one copy of the
    /// knot, which leaves every other basis function unchanged and keeps the knots valid
    /// (multiplicity at most the new degree + 1).
    pub fn derivative(&self, nu: usize) -> Result<BSpline> {
        let mut curve = self.clone();
        // Past degree + 1 steps the curve is the zero curve of degree 0, which stays itself.
        for _ in 0..nu.min(self.degree + 1) {
            curve = curve.first_derivative()?;
        }
        Ok(curve)
    }

    fn first_derivative(&self) -> Result<BSpline> {
        let (p, d) = (self.degree, self.dim);
        let t = self.knots.values();
        if p == 0 {
            let mut zero = self.clone();
            zero.control.fill(0.0);
            return Ok(zero);
        }
        // Knots t_1 .. t_{m-1}; Q_i's function has support [t_{i+1}, t_{i+p+1}].
        let mut dropped = vec![false; t.len()];
        let mut control = Vec::with_capacity(self.control.len() - d);
        for i in 0..self.n_control() - 1 {
            let span = t[i + p + 1] - t[i + 1];
            if span > 0.0 {
                let scale = p as f64 / span;
                control
                    .extend((0..d).map(|c| {
                        scale * (self.control[(i + 1) * d + c] - self.control[i * d + c])
                    }));
            } else {
                // Empty support: drop Q_i and one copy t_{i+1} of the knot.
                dropped[i + 1] = true;
            }
        }
        let knots: Vec<f64> = (1..t.len() - 1)
            .filter(|&j| !dropped[j])
            .map(|j| t[j])
            .collect();
        let kv = KnotVector::new(knots)?;
        let mut curve = BSpline::new(kv, control, d, p - 1)?;
        curve.periodic = self.periodic;
        Ok(curve)
    }

    /// The same curve traversed backwards on the same domain `[a, b]`:
    /// `Q(u) = P(a + b - u)`, with knots `a + b - t_{m-i}` and the control points reversed.
    ///
    /// Fails ([`Error::KnotsMerge`], a knot error naming the knots) where `a + b - t` rounds two
    /// distinct knots to one value (knots `1e-300` and `2e-300` on the domain `[0, 1]`
    /// both become `1`): the reversed knots would describe another curve, or none.
    pub fn reversed(&self) -> Result<BSpline> {
        let (a, b) = self.domain();
        let t = self.knots.values();
        let mut knots: Vec<f64> = t.iter().rev().map(|&x| (a + b) - x).collect();
        // a + b - b = a and a + b - a = b are exact in real arithmetic; pin them so the
        // domain is exactly the same.
        for (i, v) in knots.iter_mut().enumerate() {
            let orig = t[t.len() - 1 - i];
            if orig == a {
                *v = b;
            } else if orig == b {
                *v = a;
            }
        }
        let m = t.len() - 1;
        if let Some(i) = (1..knots.len()).find(|&i| {
            let (x, y) = (t[m - i + 1], t[m - i]);
            x != y && knots[i - 1] >= knots[i]
        }) {
            let (x, y) = (t[m - i], t[m - i + 1]);
            return Err(Error::KnotsMerge {
                operation: "reversed on its domain",
                first: x,
                second: y,
                image: knots[i],
            });
        }
        let control = reversed_points(&self.control, self.dim);
        Ok(BSpline {
            knots: KnotVector::new(knots)?,
            control,
            dim: self.dim,
            degree: self.degree,
            periodic: self.periodic,
            forms: Default::default(),
        })
    }
}

/// The points of `points` (`dim` values each) in reverse order: the control points of
/// the same curve traversed backwards.
pub(crate) fn reversed_points(points: &[f64], dim: usize) -> Vec<f64> {
    points.chunks_exact(dim).rev().flatten().copied().collect()
}

#[cfg(test)]
mod tests {
    use crate::{BSpline, KnotDomain, KnotVector};

    #[test]
    fn derivative_of_clamped_quadratic() {
        // P(u) = (1-u)^2 p0 + 2u(1-u) p1 + u^2 p2, P'(u) = 2(1-u)(p1-p0) + 2u(p2-p1).
        let c = BSpline::clamped(vec![0., 1., 4.], 1, 2, KnotDomain::Standard).unwrap();
        let d = c.derivative(1).unwrap();
        assert_eq!(d.degree(), 1);
        assert_eq!(d.control_points(), &[2.0, 6.0]);
        assert_eq!(d.point(0.5).unwrap(), vec![4.0]);
    }

    #[test]
    fn derivative_knot_count() {
        // A degree-1 curve on (0,0,1,1): P' = P1 - P0 on knots (0,1).
        let kv = KnotVector::new(vec![0., 0., 1., 1.]).unwrap();
        let d = BSpline::new(kv, vec![0., 1.], 1, 1)
            .unwrap()
            .derivative(1)
            .unwrap();
        assert_eq!(d.knots().values(), &[0., 1.]);
        assert_eq!(d.control_points(), &[1.0]);
        // A clamped cubic on 6 points: 9 knots for 5 quadratic coefficients.
        let c = BSpline::clamped(vec![0., 1., 3., 2., 5., 4.], 1, 3, KnotDomain::Standard).unwrap();
        let d2 = c.derivative(2).unwrap();
        assert_eq!(d2.degree(), 1);
        assert_eq!(d2.n_control(), 4);
    }

    #[test]
    fn derivative_drops_empty_functions() {
        // Multiplicity 3 at 1 for degree 2: a discontinuous curve; the derivative is
        // valid (multiplicity 2 for degree 1) and piecewise correct.
        let kv = KnotVector::new(vec![0., 0., 0., 1., 1., 1., 2., 2., 2.]).unwrap();
        let c = BSpline::new(kv, vec![0., 1., 2., 5., 6., 9.], 1, 2).unwrap();
        let d = c.derivative(1).unwrap();
        assert_eq!(d.knots().values(), &[0., 0., 1., 1., 2., 2.]);
        assert_eq!(d.control_points(), &[2., 2., 2., 6.]);
    }

    #[test]
    fn reversal_twice_is_identity() {
        let kv = KnotVector::new(vec![0., 0., 0.3, 0.7, 1., 1.]).unwrap();
        let c = BSpline::new(kv, vec![0., 1., 3., 2.], 1, 1).unwrap();
        // a + b - (a + b - t) rounds: the knots come back to within an ulp of the domain.
        let twice = c.reversed().unwrap().reversed().unwrap();
        assert_eq!(twice.control_points(), c.control_points());
        for (x, y) in twice.knots().values().iter().zip(c.knots().values()) {
            assert!((x - y).abs() <= f64::EPSILON, "{x} vs {y}");
        }
        let (r, o) = (
            c.reversed().unwrap().point(0.2).unwrap(),
            c.point(0.8).unwrap(),
        );
        assert!((r[0] - o[0]).abs() < 1e-14, "{r:?} vs {o:?}");
    }
}
