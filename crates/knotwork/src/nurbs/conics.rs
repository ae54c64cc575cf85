//! Exact conics as rational quadratic NURBS curves (The NURBS Book, ch. 7).
//!
//! A circular arc of sweep `dtheta <= 90°` is the rational quadratic Bezier curve with
//! end points on the circle, the middle point at the intersection of the end tangents
//! and the weights `(1, cos(dtheta / 2), 1)` (The NURBS Book, sec. 7.5). A7.1 joins
//! `1 .. 4` such arcs with double interior knots. An ellipse is an affine image of a
//! circle, and an affine map acts on the control points with the weights unchanged, so
//! the same construction on the unit circle mapped by `(a, b) -> O + a X + b Y` gives
//! `C(theta) = O + cos(theta) X + sin(theta) Y` exactly, for any vectors `X`, `Y`.

use std::f64::consts::{FRAC_PI_2, TAU};

use super::Nurbs;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;

impl Nurbs {
    /// The elliptic arc `C(theta) = O + cos(theta) X + sin(theta) Y` for `theta` from
    /// `start` to `end` (radians), as a clamped rational quadratic on `[0, 1]`: A7.1.
    ///
    /// `center`, `x_axis` and `y_axis` share one dimension `>= 2`; `X` and `Y` must be
    /// linearly independent (conjugate semi-diameters of the ellipse; a circle of radius
    /// `r` when they are perpendicular of length `r`). The sweep `end - start` may be
    /// negative (clockwise, from `X` away from `Y`) and at most `2 pi` in size: A7.1
    /// instead adds 360° to an end below the start, which loses the clockwise arcs (pass
    /// `end + 2 pi` for its behaviour). The number of segments is A7.1's, one per started
    /// quarter turn; a whole turn has its control points at exact quarter turns, so that it
    /// closes exactly.
    pub fn elliptic_arc(
        center: &[f64],
        x_axis: &[f64],
        y_axis: &[f64],
        start: f64,
        end: f64,
    ) -> Result<Nurbs> {
        let d = center.len();
        crate::validate::finite("center", crate::ErrorKind::Parameter, center)?;
        crate::validate::finite("x_axis", crate::ErrorKind::Parameter, x_axis)?;
        crate::validate::finite("y_axis", crate::ErrorKind::Parameter, y_axis)?;
        for (argument, v) in [("x_axis", x_axis), ("y_axis", y_axis)] {
            if v.len() != d {
                return Err(Error::LengthMismatch {
                    argument,
                    expected: d,
                    got: v.len(),
                });
            }
        }
        if d < 2 {
            return Err(Error::Dimension {
                argument: "center",
                min: 2,
                got: d,
                purpose: "for a conic",
                kind: ErrorKind::Shape,
            });
        }
        let (xx, yy, xy) = (
            dot(x_axis, x_axis),
            dot(y_axis, y_axis),
            dot(x_axis, y_axis),
        );
        let gram = xx * yy - xy * xy;
        if gram.is_nan() || gram <= 1e-24 * xx * yy {
            return Err(Error::AxesDependent {
                x: x_axis.to_vec(),
                y: y_axis.to_vec(),
                rule: crate::error::ConicAxes::Dependent,
            });
        }
        crate::validate::finite("start", crate::ErrorKind::Parameter, &[start])?;
        crate::validate::finite("end", crate::ErrorKind::Parameter, &[end])?;
        let sweep = end - start;
        let full = (sweep.abs() - TAU).abs() <= 4.0 * f64::EPSILON * TAU;
        if sweep == 0.0 || (sweep.abs() > TAU && !full) {
            return Err(Error::BadSweep { start, end, sweep });
        }
        // A7.1: one segment per started quarter turn (a little slack for rounding).
        let narcs = if full {
            4
        } else {
            ((sweep.abs() / FRAC_PI_2) * (1.0 - 1e-12)).ceil().max(1.0) as usize
        };
        let unit = unit_arc(start, end, narcs, full);
        let mut control = Vec::with_capacity(unit.len() / 2 * d);
        for ab in unit.chunks_exact(2) {
            control.extend((0..d).map(|c| center[c] + ab[0] * x_axis[c] + ab[1] * y_axis[c]));
        }
        let w1 = if full {
            std::f64::consts::FRAC_1_SQRT_2
        } else {
            (0.5 * sweep / narcs as f64).cos()
        };
        let weights: Vec<f64> = (0..=2 * narcs)
            .map(|i| if i % 2 == 1 { w1 } else { 1.0 })
            .collect();
        let mut knots = vec![0.0; 3];
        for k in 1..narcs {
            let t = k as f64 / narcs as f64;
            knots.extend([t, t]);
        }
        knots.extend([1.0; 3]);
        Nurbs::new(KnotVector::new(knots)?, control, d, weights, 2)
    }

    /// The circular arc of radius `radius > 0` about `center` from angle `start` to `end`
    /// (radians, counter-clockwise when `end > start`): A7.1, see [`Nurbs::elliptic_arc`].
    ///
    /// ```
    /// use knotwork::nurbs::Nurbs;
    /// let quarter = Nurbs::arc([0.0, 0.0], 2.0, 0.0, std::f64::consts::FRAC_PI_2)?;
    /// assert_eq!(quarter.n_control(), 3);
    /// assert_eq!(quarter.point(0.0)?, vec![2.0, 0.0]);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn arc(center: [f64; 2], radius: f64, start: f64, end: f64) -> Result<Nurbs> {
        check_radius("radius", radius)?;
        Nurbs::elliptic_arc(&center, &[radius, 0.0], &[0.0, radius], start, end)
    }

    /// The whole circle of radius `radius > 0` about `center`, starting at angle 0 and
    /// running counter-clockwise: the 9-point quadratic of The NURBS Book, sec. 7.5,
    /// control points the corners and edge midpoints of the
    /// circumscribed square, weights `1, sqrt(2)/2, ...`, knots
    /// `0,0,0, 1/4,1/4, 1/2,1/2, 3/4,3/4, 1,1,1`.
    pub fn circle(center: [f64; 2], radius: f64) -> Result<Nurbs> {
        Nurbs::arc(center, radius, 0.0, TAU)
    }

    /// The whole ellipse about `center` with semi-major axis vector `major_axis` and
    /// semi-minor radius `minor_radius > 0` (the minor axis is the major one turned by
    /// +90°): `C(theta) = O + cos(theta) A + sin(theta) B`, theta from 0 to 2 pi on `[0, 1]`.
    pub fn ellipse(center: [f64; 2], major_axis: [f64; 2], minor_radius: f64) -> Result<Nurbs> {
        crate::validate::finite("major_axis", crate::ErrorKind::Parameter, &major_axis)?;
        let a = major_axis[0].hypot(major_axis[1]);
        check_radius("|major_axis|", a)?;
        check_radius("minor_radius", minor_radius)?;
        let s = minor_radius / a;
        let minor = [-major_axis[1] * s, major_axis[0] * s];
        Nurbs::elliptic_arc(&center, &major_axis, &minor, 0.0, TAU)
    }

    /// The circular arc of radius `radius > 0` about `center` in the plane spanned by the
    /// perpendicular directions `x_axis` and `y_axis` (any dimension `>= 2`; their lengths
    /// do not matter): `C(theta) = O + r cos(theta) x + r sin(theta) y` with `x`, `y` the
    /// unit directions.
    pub fn arc_in_plane(
        center: &[f64],
        radius: f64,
        x_axis: &[f64],
        y_axis: &[f64],
        start: f64,
        end: f64,
    ) -> Result<Nurbs> {
        check_radius("radius", radius)?;
        let (x, y) = orthonormal(x_axis, y_axis)?;
        let x: Vec<f64> = x.iter().map(|v| radius * v).collect();
        let y: Vec<f64> = y.iter().map(|v| radius * v).collect();
        Nurbs::elliptic_arc(center, &x, &y, start, end)
    }

    /// The whole circle of [`Nurbs::arc_in_plane`].
    pub fn circle_in_plane(
        center: &[f64],
        radius: f64,
        x_axis: &[f64],
        y_axis: &[f64],
    ) -> Result<Nurbs> {
        Nurbs::arc_in_plane(center, radius, x_axis, y_axis, 0.0, TAU)
    }

    /// The whole ellipse with perpendicular semi-axis vectors `major_axis` and
    /// `minor_axis` (any dimension `>= 2`): `C(theta) = O + cos(theta) A + sin(theta) B`.
    pub fn ellipse_in_plane(
        center: &[f64],
        major_axis: &[f64],
        minor_axis: &[f64],
    ) -> Result<Nurbs> {
        orthonormal(major_axis, minor_axis)?;
        Nurbs::elliptic_arc(center, major_axis, minor_axis, 0.0, TAU)
    }
}

/// The control points of the unit-circle arc in the `(cos, sin)` frame, flat pairs,
/// `2 narcs + 1` of them: ends `(cos t, sin t)` at `t_k = start + k dtheta`, middles
/// `(cos m, sin m) / cos(dtheta / 2)` at the mid angles (the intersection of the end
/// tangents). For a whole turn, the quarter turns are exact: `(c, s) -> (-s, c)`, and the
/// middle of the quarter from `(c, s)` is `(c - s, s + c)`.
fn unit_arc(start: f64, end: f64, narcs: usize, full: bool) -> Vec<f64> {
    let mut out = Vec::with_capacity(4 * narcs + 2);
    if full {
        let sign = if end > start { 1.0 } else { -1.0 };
        let (mut c, mut s) = (start.cos(), start.sin());
        if start == 0.0 {
            (c, s) = (1.0, 0.0);
        }
        for _ in 0..4 {
            out.extend([c, s]);
            // The corner of the circumscribed square: (c, s) + (turned by 90°).
            let (tc, ts) = (-sign * s, sign * c);
            out.extend([c + tc, s + ts]);
            (c, s) = (tc, ts);
        }
        out.extend([out[0], out[1]]);
        return out;
    }
    let dtheta = (end - start) / narcs as f64;
    let half = 0.5 * dtheta;
    let inv = 1.0 / half.cos();
    for k in 0..narcs {
        let t = start + k as f64 * dtheta;
        out.extend([t.cos(), t.sin()]);
        let m = t + half;
        out.extend([m.cos() * inv, m.sin() * inv]);
    }
    out.extend([end.cos(), end.sin()]);
    out
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn check_radius(argument: &'static str, r: f64) -> Result<()> {
    if !(r.is_finite() && r > 0.0) {
        return Err(Error::NotPositive {
            argument,
            value: r,
            zero_allowed: false,
        });
    }
    Ok(())
}

/// The unit directions of two perpendicular, non-zero vectors (perpendicular to
/// `1e-12` in the cosine of their angle), else an error.
fn orthonormal(x: &[f64], y: &[f64]) -> Result<(Vec<f64>, Vec<f64>)> {
    crate::validate::finite("x_axis", crate::ErrorKind::Parameter, x)?;
    crate::validate::finite("y_axis", crate::ErrorKind::Parameter, y)?;
    if x.len() != y.len() {
        return Err(Error::LengthMismatch {
            argument: "y_axis",
            expected: x.len(),
            got: y.len(),
        });
    }
    let (nx, ny) = (dot(x, x).sqrt(), dot(y, y).sqrt());
    if !(nx > 0.0 && ny > 0.0) {
        return Err(Error::AxesDependent {
            x: x.to_vec(),
            y: y.to_vec(),
            rule: crate::error::ConicAxes::Zero,
        });
    }
    let cos = dot(x, y) / (nx * ny);
    if cos.abs() > 1e-12 {
        return Err(Error::AxesDependent {
            x: x.to_vec(),
            y: y.to_vec(),
            rule: crate::error::ConicAxes::NotPerpendicular(cos),
        });
    }
    Ok((
        x.iter().map(|v| v / nx).collect(),
        y.iter().map(|v| v / ny).collect(),
    ))
}
