//! Flat, row-major point buffers (their validation is [`crate::validate::points`]).

/// Checks a flat buffer of `dim`-dimensional points and returns the number of points.
pub(crate) use crate::validate::points as check_points;
