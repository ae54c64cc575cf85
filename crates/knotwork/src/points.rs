//! Flat, row-major point buffers: validation shared by every curve type.

use crate::error::{check_finite, Error, Result};

/// Checks a flat buffer of `dim`-dimensional points and returns the number of points.
pub(crate) fn check_points(argument: &'static str, values: &[f64], dim: usize) -> Result<usize> {
    if dim == 0 {
        return Err(Error::ZeroDimension);
    }
    if values.is_empty() {
        return Err(Error::EmptyControlPoints);
    }
    if values.len() % dim != 0 {
        return Err(Error::Ragged {
            argument,
            len: values.len(),
            dim,
        });
    }
    check_finite(argument, values)?;
    Ok(values.len() / dim)
}

/// `a + t (b - a)` per coordinate into `out`: the division of a segment in the
/// ratio `t : 1 - t` of de Casteljau's construction.
#[inline]
pub(crate) fn lerp_into(a: &[f64], b: &[f64], t: f64, out: &mut [f64]) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x + t * (y - x);
    }
}
