//! Antiderivatives and definite integrals of B-splines.
//!
//! The antiderivative of a B-spline is a B-spline of one degree more on the knots with
//! one more copy of each end knot, by the knot-difference sum (de Boor, *A Practical
//! Guide to Splines*, rev. ed. 2001, ch. X, eq. (31); the same formula as FITPACK's
//! `splantider` and scipy's `BSpline.antiderivative`):
//!
//! `int_{t_0}^{x} sum_i c_i N_{i,p} = sum_i Q_i N_{i,p+1}(x)`,
//! `Q_0 = 0`, `Q_{i+1} = Q_i + c_i (t_{i+p+1} - t_i) / (p + 1)`,
//!
//! since `int N_{i,p} = (t_{i+p+1} - t_i) / (p + 1)` and `N_{j,p+1}` on the extended
//! knots sums the tails of the `N_{i,p}`. A definite integral is the difference of the
//! antiderivative's values at the ends; over a periodic range it is a whole number of
//! periods plus the remainder, wrapped into one period (scipy's `extrapolate='periodic'`).

use super::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;
use crate::options::{Extrapolate, ExtrapolateIntegral};
use crate::validate;

impl BSpline {
    /// The `nu`-th antiderivative, of degree `degree + nu`, on the knots with
    /// `nu` more copies of each end knot; it vanishes at the first knot (de Boor,
    /// *A Practical Guide to Splines*, ch. X, eq. (31)). Its domain is the curve's; a
    /// closed curve's antiderivative is not closed (it grows by the integral over a
    /// period each period). `nu = 0` is the curve itself.
    pub fn antiderivative(&self, nu: usize) -> Result<BSpline> {
        validate::max_degree("nu", nu, self.degree.saturating_add(nu))?;
        validate::sum(
            "nu",
            nu,
            "the number of knots",
            &[self.knots.len(), nu.saturating_mul(2)],
        )?;
        if nu == 0 {
            return Ok(self.clone());
        }
        let mut curve = self.one_antiderivative()?;
        for _ in 1..nu {
            curve = curve.one_antiderivative()?;
        }
        Ok(curve)
    }

    fn one_antiderivative(&self) -> Result<BSpline> {
        let (p, d, n) = (self.degree, self.dim, self.n_control());
        let t = self.knots.values();
        // The running sums of c_i (t_{i+p+1} - t_i), each divided by p + 1 afterwards
        // (scipy's order of operations, so that both round alike).
        let mut control = vec![0.0; (n + 1) * d];
        let mut sum = vec![0.0; d];
        let order = (p + 1) as f64;
        for i in 0..n {
            let dt = t[i + p + 1] - t[i];
            for c in 0..d {
                sum[c] += self.control[i * d + c] * dt;
                control[(i + 1) * d + c] = sum[c] / order;
            }
        }
        if let Some(&value) = control.iter().find(|v| !v.is_finite()) {
            return Err(Error::Unrepresentable {
                argument: "control_points",
                what: "must give an antiderivative whose coefficients fit float64",
                value,
                kind: ErrorKind::ControlPoint,
            });
        }
        let mut knots = Vec::with_capacity(t.len() + 2);
        knots.push(t[0]);
        knots.extend_from_slice(t);
        knots.push(t[t.len() - 1]);
        BSpline::new(KnotVector::new(knots)?, control, d, p + 1)
    }

    /// `int_a^b P(u) du`, one value per coordinate; `a > b` gives the negative of
    /// `int_b^a`. Ends outside the domain are a [`Error::OutOfDomain`] unless
    /// `extrapolate` says how to continue the curve there; a closed curve is periodic
    /// whatever `extrapolate` says (scipy's `BSpline.integrate`, whose default clips
    /// the ends to the domain instead: knotwork does not repair silently).
    pub fn integral(&self, a: f64, b: f64, extrapolate: ExtrapolateIntegral) -> Result<Vec<f64>> {
        for (argument, x) in [("a", a), ("b", b)] {
            validate::finite(argument, ErrorKind::Parameter, &[x])?;
        }
        let mode = if self.periodic {
            ExtrapolateIntegral::Periodic
        } else {
            extrapolate
        };
        if mode == ExtrapolateIntegral::No {
            let (lo, hi) = self.domain();
            for (argument, x) in [("a", a), ("b", b)] {
                validate::in_domain(argument, x, lo, hi).map_err(Error::offering_extrapolation)?;
            }
        }
        let (a, b, sign) = if b < a { (b, a, -1.0) } else { (a, b, 1.0) };
        let f = self.antiderivative(1)?;
        let mut total = match mode {
            ExtrapolateIntegral::Periodic => f.periodic_difference(a, b)?,
            _ => f.difference(&[a, b])?,
        };
        for v in &mut total {
            *v *= sign;
        }
        if let Some(&value) = total.iter().find(|v| !v.is_finite()) {
            return Err(Error::Unrepresentable {
                argument: "(a, b)",
                what: "must give an integral that fits float64",
                value,
                kind: ErrorKind::Parameter,
            });
        }
        Ok(total)
    }

    /// `sum_k F(x[2k+1]) - F(x[2k])` for this antiderivative `F`, extrapolated.
    fn difference(&self, x: &[f64]) -> Result<Vec<f64>> {
        let d = self.dim;
        let mut values = vec![0.0; x.len() * d];
        self.evaluate_into(x, &mut values, Extrapolate::Yes)?;
        let mut out = vec![0.0; d];
        for pair in values.chunks_exact(2 * d) {
            for c in 0..d {
                out[c] += pair[d + c] - pair[c];
            }
        }
        Ok(out)
    }

    /// `int_a^b` of the periodic continuation whose antiderivative is `self`, `a <= b`:
    /// whole periods, then the remainder from `a` wrapped into the domain (the same
    /// steps as scipy's `BSpline.integrate` with `extrapolate='periodic'`).
    fn periodic_difference(&self, a: f64, b: f64) -> Result<Vec<f64>> {
        let (ts, te) = self.domain();
        let period = te - ts;
        let interval = b - a;
        let n_periods = (interval / period).floor();
        let left = interval - n_periods * period;
        let mut total = vec![0.0; self.dim];
        if n_periods > 0.0 {
            let whole = self.difference(&[ts, te])?;
            for (t, w) in total.iter_mut().zip(whole) {
                *t = w * n_periods;
            }
        }
        let a = ts + (a - ts).rem_euclid(period);
        let b = a + left;
        let rest = if b <= te {
            self.difference(&[a, b])?
        } else {
            self.difference(&[a, te, ts, ts + b - te])?
        };
        for (t, r) in total.iter_mut().zip(rest) {
            *t += r;
        }
        Ok(total)
    }
}

#[cfg(test)]
mod tests {
    use crate::{BSpline, ExtrapolateIntegral, KnotDomain, KnotVector};

    fn line(knots: Vec<f64>, control: Vec<f64>, degree: usize) -> BSpline {
        BSpline::new(KnotVector::new(knots).unwrap(), control, 1, degree).unwrap()
    }

    #[test]
    fn basis_integrals_are_knot_differences() {
        // The notes' degree-1 exercise (0,0,1,2,3,3): int N_i = (t_{i+2} - t_i) / 2,
        // so 1/2, 1, 1, 1/2; the antiderivative's coefficients are their running sums.
        let c = line(vec![0., 0., 1., 2., 3., 3.], vec![1., 1., 1., 1.], 1);
        let f = c.antiderivative(1).unwrap();
        assert_eq!(f.degree(), 2);
        assert_eq!(f.knots().values(), &[0., 0., 0., 1., 2., 3., 3., 3.]);
        assert_eq!(f.control_points(), &[0., 0.5, 1.5, 2.5, 3.0]);
        // The constant 1 integrates to the length of the domain.
        assert_eq!(
            c.integral(0., 3., ExtrapolateIntegral::No).unwrap(),
            vec![3.0]
        );
        assert_eq!(
            c.integral(3., 0., ExtrapolateIntegral::No).unwrap(),
            vec![-3.0]
        );
    }

    #[test]
    fn quadratic_bezier_integral_is_exact() {
        // P(u) = (1-u)^2 * 0 + 2u(1-u) * 1 + u^2 * 4 = 2u + 2u^2: int_0^1 = 1 + 2/3.
        let c = BSpline::clamped(vec![0., 1., 4.], 1, 2, KnotDomain::Standard).unwrap();
        let v = c.integral(0., 1., ExtrapolateIntegral::No).unwrap()[0];
        assert!((v - 5.0 / 3.0).abs() < 1e-15, "{v}");
        // Extrapolated: int_0^2 (2u + 2u^2) = 4 + 16/3.
        let e = c.integral(0., 2., ExtrapolateIntegral::Yes).unwrap()[0];
        assert!((e - (4.0 + 16.0 / 3.0)).abs() < 1e-14, "{e}");
        assert!(c.integral(0., 2., ExtrapolateIntegral::No).is_err());
    }

    #[test]
    fn periodic_range_counts_whole_periods() {
        // A closed linear curve on 0, 1 (period 2): a triangle wave of mean 1/2.
        let c = BSpline::closed(vec![0., 1.], 1, 1).unwrap();
        let one = c.integral(0., 2., ExtrapolateIntegral::No).unwrap()[0];
        assert!((one - 1.0).abs() < 1e-15);
        let many = c.integral(-3., 7., ExtrapolateIntegral::No).unwrap()[0];
        assert!((many - 5.0).abs() < 1e-14, "{many}");
        // int_{0.5}^{2.5}: one period from any start.
        let shifted = c.integral(0.5, 2.5, ExtrapolateIntegral::No).unwrap()[0];
        assert!((shifted - 1.0).abs() < 1e-15, "{shifted}");
    }

    #[test]
    fn antiderivative_differentiates_back() {
        let c = line(
            vec![0., 0., 0., 0.3, 0.3, 0.8, 1., 1., 1.],
            vec![1., -2., 3., 0.5, 4., 2.],
            2,
        );
        let back = c.antiderivative(2).unwrap().derivative(2).unwrap();
        for &u in &[0.0, 0.1, 0.3, 0.55, 0.9, 1.0] {
            let (x, y) = (c.point(u).unwrap()[0], back.point(u).unwrap()[0]);
            assert!((x - y).abs() < 1e-12, "{u}: {x} vs {y}");
        }
    }

    #[test]
    fn overflow_is_an_error_not_inf() {
        let c = line(vec![0., 0., 1e300, 1e300], vec![1e300, 1e300], 1);
        assert!(c.antiderivative(1).is_err());
    }
}
