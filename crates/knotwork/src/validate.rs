//! Every check of the input that the curve types share, each rule once.
//!
//! A constructor or operation calls these before it allocates or writes anything, so
//! that a bad input fails at once, with the typed [`Error`] that names the argument,
//! the rule and the value, and a failed call changes nothing.
//!
//! Sizes are checked against stated limits before anything is allocated: a request
//! that would need more memory than a machine has (a refinement by 1e12 knots, a
//! degree elevation by 1e9) fails at once instead of aborting on allocation or
//! running for hours.

use crate::error::{Error, ErrorKind, Result};

/// The highest degree any curve may have. Evaluation costs `O(degree^2)` per point
/// and the Bernstein coefficients of degree 1030 already overflow `f64`, so no
/// useful curve comes near it; a larger degree (a degree elevation by `10^5`, a
/// Bezier curve on a million points) fails at once instead of running for hours.
pub const MAX_DEGREE: usize = 1 << 12;

/// The largest number of `f64` values one result or work array may hold
/// (2^30 values, 8 GiB): anything larger fails with [`Error::TooLarge`] before it
/// is allocated.
pub const MAX_VALUES: usize = 1 << 30;

/// Every value of `argument` is finite; `kind` is the class of the argument.
pub fn finite(argument: &'static str, kind: ErrorKind, values: &[f64]) -> Result<()> {
    // One pass without a branch per value; the position only on failure.
    if values.iter().fold(true, |ok, v| ok & v.is_finite()) {
        return Ok(());
    }
    let index = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
    Err(Error::NonFinite {
        argument,
        index,
        value: values[index],
        kind,
    })
}

/// The end point `end` of one curve and the start `start` of the next meet within
/// `tol` (the distance without overflow), the rule for joining curves end to start;
/// `index` names the later curve of a list.
pub fn meet(
    argument: &'static str,
    index: Option<usize>,
    end: &[f64],
    start: &[f64],
    tol: f64,
) -> Result<()> {
    let gap = crate::geometry::dist(end, start);
    if gap.is_nan() || gap > tol {
        return Err(Error::Gap {
            argument,
            index,
            end: end.to_vec(),
            start: start.to_vec(),
            gap,
            tol,
        });
    }
    Ok(())
}

/// How sorted values must be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// Each value at least the one before (knots, which may repeat).
    NonDecreasing,
    /// Each value above the one before (breaks, parameters that must not repeat).
    Increasing,
}

/// The values of `argument` are in `order`.
pub fn sorted(argument: &'static str, kind: ErrorKind, values: &[f64], order: Order) -> Result<()> {
    let strict = order == Order::Increasing;
    let bad = |i: &usize| {
        let (a, b) = (values[*i - 1], values[*i]);
        if strict {
            b <= a
        } else {
            b < a
        }
    };
    match (1..values.len()).find(bad) {
        Some(index) => Err(Error::Unsorted {
            argument,
            index,
            value: values[index],
            previous: values[index - 1],
            strict,
            kind,
        }),
        None => Ok(()),
    }
}

/// `degree + 1 <= n_control` (the notes' `k <= n + 1`) and `degree <= MAX_DEGREE`.
pub fn degree(degree: usize, n_control: usize) -> Result<()> {
    max_degree("degree", degree, degree)?;
    if n_control < degree + 1 {
        return Err(Error::DegreeTooHigh { degree, n_control });
    }
    Ok(())
}

/// `degree <= MAX_DEGREE` for the degree that `argument = value` would produce.
pub fn max_degree(argument: &'static str, value: usize, degree: usize) -> Result<()> {
    if degree > MAX_DEGREE {
        return Err(Error::TooLarge {
            argument,
            value,
            what: "the degree",
            needed: degree,
            limit: MAX_DEGREE,
            kind: ErrorKind::Degree,
        });
    }
    Ok(())
}

/// The number of `f64` values `factors` multiply to, if it is at most [`MAX_VALUES`];
/// else [`Error::TooLarge`] naming `argument = value` (checked arithmetic: no
/// product wraps around).
pub fn values_for(
    argument: &'static str,
    value: usize,
    what: &'static str,
    factors: &[usize],
) -> Result<usize> {
    let needed = factors
        .iter()
        .try_fold(1usize, |acc, &f| acc.checked_mul(f));
    match needed {
        Some(n) if n <= MAX_VALUES => Ok(n),
        other => Err(Error::TooLarge {
            argument,
            value,
            what,
            needed: other.unwrap_or(usize::MAX),
            limit: MAX_VALUES,
            kind: ErrorKind::Parameter,
        }),
    }
}

/// `a + b`, or [`Error::TooLarge`] naming `argument = value` where it overflows.
pub fn sum(
    argument: &'static str,
    value: usize,
    what: &'static str,
    terms: &[usize],
) -> Result<usize> {
    let total = terms.iter().try_fold(0usize, |acc, &t| acc.checked_add(t));
    match total {
        Some(n) => values_for(argument, value, what, &[n]),
        None => values_for(argument, value, what, &[usize::MAX, 2]),
    }
}

/// A flat buffer of `dim`-dimensional points, non-empty and finite; returns the
/// number of points.
pub fn points(argument: &'static str, values: &[f64], dim: usize) -> Result<usize> {
    if dim == 0 {
        return Err(Error::ZeroDimension);
    }
    if values.is_empty() {
        return Err(Error::EmptyControlPoints);
    }
    if !values.len().is_multiple_of(dim) {
        return Err(Error::Ragged {
            argument,
            len: values.len(),
            dim,
        });
    }
    finite(argument, ErrorKind::ControlPoint, values)?;
    Ok(values.len() / dim)
}

/// One finite, positive weight per control point.
pub fn weights(weights: &[f64], n_control: usize) -> Result<()> {
    if weights.len() != n_control {
        return Err(Error::WeightCount {
            n_control,
            got: weights.len(),
        });
    }
    finite("weights", ErrorKind::Weight, weights)?;
    positive_weights(weights)
}

/// Every weight is positive (finite ones; see [`weights`]).
pub fn positive_weights(weights: &[f64]) -> Result<()> {
    match weights.iter().position(|&w| w <= 0.0 || w.is_nan()) {
        Some(index) => Err(Error::WeightNotPositive {
            index,
            value: weights[index],
        }),
        None => Ok(()),
    }
}

/// `u` is finite and in `[a, b]`.
pub fn in_domain(argument: &'static str, u: f64, a: f64, b: f64) -> Result<()> {
    if !u.is_finite() {
        return Err(Error::NonFinite {
            argument,
            index: 0,
            value: u,
            kind: ErrorKind::Parameter,
        });
    }
    if u < a || u > b {
        return Err(Error::OutOfDomain {
            argument,
            u,
            start: a,
            end: b,
            extrapolable: false,
        });
    }
    Ok(())
}

/// Whether a tolerance may be infinite.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Infinite {
    /// `tol = inf` is accepted (a join that accepts any gap).
    Allowed,
    /// `tol` must be finite.
    Refused,
}

/// An absolute tolerance `tol`: `>= 0`, and finite unless `infinite` is
/// [`Infinite::Allowed`]. A NaN would compare false with every distance and so accept
/// anything: it is refused.
pub fn tolerance(tol: f64, infinite: Infinite) -> Result<()> {
    if !(tol >= 0.0 && (infinite == Infinite::Allowed || tol.is_finite())) {
        return Err(Error::NotPositive {
            argument: "tol",
            value: tol,
            zero_allowed: true,
        });
    }
    Ok(())
}

/// A domain `(start, end)` with finite `start < end`.
pub fn domain(start: f64, end: f64) -> Result<()> {
    if !(start.is_finite() && end.is_finite() && start < end) {
        return Err(Error::InvalidDomain { start, end });
    }
    Ok(())
}

/// A vector of `len` zeros, or [`Error::TooLarge`] naming `argument = value` when
/// `len` is above [`MAX_VALUES`] or the allocation fails (never an abort).
pub fn zeros(
    argument: &'static str,
    value: usize,
    what: &'static str,
    len: usize,
) -> Result<Vec<f64>> {
    values_for(argument, value, what, &[len])?;
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| Error::TooLarge {
        argument,
        value,
        what,
        needed: len,
        limit: MAX_VALUES,
        kind: ErrorKind::Parameter,
    })?;
    v.resize(len, 0.0);
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_checked_without_wrapping() {
        assert_eq!(
            values_for("n", 3, "the number of values", &[3, 4]).unwrap(),
            12
        );
        let e = values_for("n", usize::MAX, "the number of values", &[usize::MAX, 2]).unwrap_err();
        assert_eq!(e.rule(), "size_limit");
        assert!(e
            .to_string()
            .starts_with(&format!("n = {} is too large", usize::MAX)));
        assert!(sum("n", 1, "the number of knots", &[usize::MAX, 1]).is_err());
        assert!(zeros("n", MAX_VALUES + 1, "the number of values", MAX_VALUES + 1).is_err());
    }

    #[test]
    fn each_rule_names_its_argument_and_value() {
        let e = sorted(
            "breaks",
            ErrorKind::Knot,
            &[0.0, 1.0, 1.0],
            Order::Increasing,
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "breaks must be strictly increasing: breaks[2] = 1 = breaks[1] = 1"
        );
        assert_eq!(
            (e.argument(), e.rule(), e.kind()),
            ("breaks", "increasing", ErrorKind::Knot)
        );
        let e = weights(&[1.0, -0.5], 2).unwrap_err();
        assert_eq!(e.value(), crate::error::Value::Float(-0.5));
        assert_eq!(e.rule(), "positive");
        assert_eq!(
            degree(MAX_DEGREE + 1, usize::MAX).unwrap_err().kind(),
            ErrorKind::Degree
        );
    }
}
