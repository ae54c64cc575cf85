//! The circular arc through three points.

use super::Nurbs;
use crate::error::{Error, ErrorKind, Result};
use crate::validate;

impl Nurbs {
    /// The circular arc from `p0` through `p1` to `p2` (any dimension `>= 2`, the
    /// plane the points span), exactly, as [`Nurbs::arc_in_plane`] draws it: the
    /// centre is the circumcentre `c = p0 + alpha u + beta v` (`u = p1 - p0`,
    /// `v = p2 - p0`) from `2 (c - p0) . u = |u|^2`, `2 (c - p0) . v = |v|^2`; the arc
    /// starts at `p0` and turns towards `p1`, reaching `p2` after it.
    ///
    /// Fails ([`Error::Collinear`]) where the points lie on one line (or two coincide):
    /// no circle passes through them.
    ///
    /// ```
    /// use knotwork::nurbs::Nurbs;
    /// let arc = Nurbs::arc_through(&[1.0, 0.0], &[0.0, 1.0], &[-1.0, 0.0])?;
    /// let top = arc.point(0.5)?;
    /// assert!((top[0]).abs() < 1e-15 && (top[1] - 1.0).abs() < 1e-15);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn arc_through(p0: &[f64], p1: &[f64], p2: &[f64]) -> Result<Nurbs> {
        let d = p0.len();
        for (argument, p) in [("p0", p0), ("p1", p1), ("p2", p2)] {
            if p.len() != d || d < 2 {
                return Err(Error::DimensionMismatch {
                    argument,
                    expected: d.max(2),
                    got: p.len(),
                    purpose: "like p0 (two or more coordinates)",
                });
            }
            validate::finite(argument, ErrorKind::Parameter, p)?;
        }
        let sub =
            |a: &[f64], b: &[f64]| -> Vec<f64> { a.iter().zip(b).map(|(x, y)| x - y).collect() };
        let dot = |a: &[f64], b: &[f64]| -> f64 { a.iter().zip(b).map(|(x, y)| x * y).sum() };
        let (u, v) = (sub(p1, p0), sub(p2, p0));
        let (uu, vv, uv) = (dot(&u, &u), dot(&v, &v), dot(&u, &v));
        let det = uu * vv - uv * uv;
        // Collinear (or coincident) within rounding: the sine of the angle at p0 is tiny.
        if det <= 1e-24 * uu * vv || det.is_nan() || uu == 0.0 || vv == 0.0 {
            return Err(Error::Collinear { point: p1.to_vec() });
        }
        let alpha = 0.5 * vv * (uu - uv) / det;
        let beta = 0.5 * uu * (vv - uv) / det;
        let center: Vec<f64> = (0..d).map(|i| p0[i] + alpha * u[i] + beta * v[i]).collect();
        let x = sub(p0, &center);
        let radius = dot(&x, &x).sqrt();
        let unit = |w: &[f64]| -> Vec<f64> {
            let n = dot(w, w).sqrt();
            w.iter().map(|c| c / n).collect()
        };
        let xh = unit(&x);
        let w1 = sub(p1, &center);
        let w2 = sub(p2, &center);
        // y: towards p1 from the x axis (from p2, turned away, if p1 is opposite p0).
        let along = |w: &[f64]| -> Vec<f64> {
            let s = dot(w, &xh);
            w.iter().zip(&xh).map(|(a, b)| a - s * b).collect()
        };
        let mut y = along(&w1);
        if dot(&y, &y).sqrt() <= 1e-12 * radius {
            y = along(&w2).iter().map(|c| -c).collect();
        }
        let yh = unit(&y);
        let angle = |w: &[f64]| {
            let t = dot(w, &yh).atan2(dot(w, &xh));
            if t <= 0.0 {
                t + std::f64::consts::TAU
            } else {
                t
            }
        };
        let (t1, t2) = (angle(&w1), angle(&w2));
        let yh = if t2 < t1 {
            // p2 comes before p1 turning this way: turn the other way.
            yh.iter().map(|c| -c).collect()
        } else {
            yh
        };
        let end = if t2 < t1 {
            std::f64::consts::TAU - t2
        } else {
            t2
        };
        Nurbs::arc_in_plane(&center, radius, &xh, &yh, 0.0, end)
    }
}

#[cfg(test)]
mod tests {
    use crate::nurbs::Nurbs;

    #[test]
    fn arc_passes_through_its_three_points() {
        for (p0, p1, p2) in [
            ([3.0, 1.0], [1.0, 3.0], [-1.0, 1.0]),
            ([3.0, 1.0], [1.0, -1.0], [-1.0, 1.0]),
            ([2.0, 0.0], [0.0, -2.0], [0.0, 2.0]),
        ] {
            let arc = Nurbs::arc_through(&p0, &p1, &p2).unwrap();
            let (a, b) = arc.domain();
            let start = arc.point(a).unwrap();
            let end = arc.point(b).unwrap();
            for (x, y) in start.iter().zip(&p0).chain(end.iter().zip(&p2)) {
                assert!((x - y).abs() < 1e-13, "{start:?} {end:?}");
            }
        }
        assert!(Nurbs::arc_through(&[0.0, 0.0], &[1.0, 1.0], &[2.0, 2.0]).is_err());
    }
}
