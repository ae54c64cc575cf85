//! Flat, row-major point buffers (their validation is [`crate::validate::points`]).

/// Checks a flat buffer of `dim`-dimensional points and returns the number of points.
pub(crate) use crate::validate::points as check_points;

/// `a + t (b - a)` per coordinate into `out`: the division of a segment in the
/// ratio `t : 1 - t` of de Casteljau's construction.
#[inline]
pub(crate) fn lerp_into(a: &[f64], b: &[f64], t: f64, out: &mut [f64]) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x + t * (y - x);
    }
}
