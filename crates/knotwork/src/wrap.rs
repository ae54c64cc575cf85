//! Periodic extrapolation of parameters: `u` wrapped into the base interval
//! `[start, end]` as scipy's `BSpline(..., extrapolate='periodic')` does,
//! `start + (u - start) mod (end - start)`, for curves that are not closed too.
//!
//! The remainder is the floored one (`rem_euclid`: `fmod`, plus the period where that
//! is negative), numpy's `%` for a positive divisor, so the wrapped parameter is
//! scipy's bit for bit. Where rounding puts `start + r` above `end` (scipy then
//! evaluates outside its base interval and answers NaN), the parameter is `end`: the
//! left limit there, which is what the exact remainder approaches.

use crate::error::{Error, ErrorKind, Result};

/// `u` wrapped into `[start, end]`; `u` must be finite (`argument`, `index` name it).
pub fn periodic(u: f64, start: f64, end: f64, argument: &'static str, index: usize) -> Result<f64> {
    if !u.is_finite() {
        return Err(Error::NonFinite {
            argument,
            index,
            value: u,
            kind: ErrorKind::Parameter,
        });
    }
    let w = start + (u - start).rem_euclid(end - start);
    Ok(w.min(end))
}

/// Every `us[i]` wrapped into `[start, end]` ([`periodic`]), written to `out`. Nothing
/// is written unless every parameter is finite and the interval is a finite,
/// non-empty one.
pub fn periodic_into(us: &[f64], start: f64, end: f64, out: &mut [f64]) -> Result<()> {
    if !(start.is_finite() && end.is_finite() && start < end) {
        return Err(Error::InvalidDomain { start, end });
    }
    if out.len() != us.len() {
        return Err(Error::LengthMismatch {
            argument: "out",
            expected: us.len(),
            got: out.len(),
        });
    }
    if let Some(i) = us.iter().position(|u| !u.is_finite()) {
        return Err(Error::NonFinite {
            argument: "u",
            index: i,
            value: us[i],
            kind: ErrorKind::Parameter,
        });
    }
    for (o, &u) in out.iter_mut().zip(us) {
        *o = periodic(u, start, end, "u", 0)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_into_the_base_interval() {
        let (a, b) = (1.0, 3.0);
        assert_eq!(periodic(5.5, a, b, "u", 0).unwrap(), 1.5);
        assert_eq!(periodic(-0.5, a, b, "u", 0).unwrap(), 1.5);
        assert_eq!(periodic(3.0, a, b, "u", 0).unwrap(), 1.0);
        assert_eq!(periodic(1.0, a, b, "u", 0).unwrap(), 1.0);
        // Just below a period multiple: the remainder rounds up to the period, and the
        // parameter is the end (the left limit), never beyond it.
        let below = f64::from_bits(5.0f64.to_bits() - 1);
        let w = periodic(below, a, b, "u", 0).unwrap();
        assert!(w <= b && w > 2.9);
    }

    #[test]
    fn refuses_non_finite() {
        let mut out = [0.0; 2];
        let e = periodic_into(&[0.0, f64::NAN], 0.0, 1.0, &mut out).unwrap_err();
        assert!(matches!(e, Error::NonFinite { index: 1, .. }));
        assert!(periodic_into(&[0.0], 1.0, 1.0, &mut out[..1]).is_err());
    }
}
