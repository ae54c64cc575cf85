//! Degree elevation and reduction of Bezier curves.

use super::Bezier;
use crate::error::{Error, Result};

impl Bezier {
    /// The same curve as a Bezier curve of degree `n + times` (The NURBS Book, eq. (5.36)):
    /// `Q_i = (i / (n+1)) P_{i-1} + (1 - i / (n+1)) P_i`, applied `times` times.
    ///
    /// A degree above [`crate::validate::MAX_DEGREE`] is refused before any work.
    pub fn elevate(&self, times: usize) -> Result<Bezier> {
        crate::validate::max_degree("times", times, self.degree().saturating_add(times))?;
        let mut c = self.clone();
        for _ in 0..times {
            c = c.elevate_once();
        }
        Ok(c)
    }

    fn elevate_once(&self) -> Bezier {
        let (d, n1) = (self.dim, self.n_control());
        let p = &self.control;
        let mut q = Vec::with_capacity((n1 + 1) * d);
        q.extend_from_slice(&p[..d]);
        for i in 1..n1 {
            let a = i as f64 / n1 as f64;
            for c in 0..d {
                q.push(a * p[(i - 1) * d + c] + (1.0 - a) * p[i * d + c]);
            }
        }
        q.extend_from_slice(&p[(n1 - 1) * d..]);
        Bezier { control: q, dim: d }
    }

    /// A Bezier curve of degree `n - 1` close to this one, and a bound on their distance
    /// `max_u |P(u) - Q(u)|`, refused (an error with the bound) when it exceeds `tol`.
    ///
    /// The control points follow The NURBS Book, sec. 5.6, eqs. (5.41)-(5.44): solved
    /// from both ends of the elevation formula and met in the middle, ends kept. The bound
    /// is computed, not estimated: `Q` elevated back to degree `n` differs from `P` by a
    /// Bezier curve whose control points are the differences, and a Bezier curve lies in
    /// the convex hull of its control points, so the distance is at most the largest
    /// difference.
    pub fn reduce(&self, tol: f64) -> Result<(Bezier, f64)> {
        crate::validate::tolerance(tol, crate::validate::Infinite::Refused)?;
        let p = self.degree();
        if p == 0 {
            return Err(Error::DegreeTooLow {
                argument: "curve",
                degree: 0,
                min: 1,
                purpose: "to be reduced",
            });
        }
        let d = self.dim;
        let pts = &self.control;
        let mut q = vec![0.0; p * d];
        q[..d].copy_from_slice(&pts[..d]);
        q[(p - 1) * d..].copy_from_slice(&pts[p * d..]);
        let r = (p - 1) / 2;
        let alpha = |i: usize| i as f64 / p as f64;
        // From the left: P_i = a_i Q_{i-1} + (1 - a_i) Q_i.
        let left_end = if p.is_multiple_of(2) {
            r
        } else {
            r.saturating_sub(1)
        };
        for i in 1..=left_end.min(p.saturating_sub(2)) {
            let a = alpha(i);
            for c in 0..d {
                q[i * d + c] = (pts[i * d + c] - a * q[(i - 1) * d + c]) / (1.0 - a);
            }
        }
        // From the right: P_{i+1} = a_{i+1} Q_i + (1 - a_{i+1}) Q_{i+1}.
        for i in ((r + 1)..p.saturating_sub(1)).rev() {
            let a = alpha(i + 1);
            for c in 0..d {
                q[i * d + c] = (pts[(i + 1) * d + c] - (1.0 - a) * q[(i + 1) * d + c]) / a;
            }
        }
        if p % 2 == 1 && p >= 3 {
            // Odd degree: Q_r from both sides, averaged.
            let (al, ar) = (alpha(r), alpha(r + 1));
            for c in 0..d {
                let from_left = (pts[r * d + c] - al * q[(r - 1) * d + c]) / (1.0 - al);
                let from_right = (pts[(r + 1) * d + c] - (1.0 - ar) * q[(r + 1) * d + c]) / ar;
                q[r * d + c] = 0.5 * (from_left + from_right);
            }
        }
        let reduced = Bezier { control: q, dim: d };
        let back = reduced.elevate(1)?;
        let bound = pts
            .chunks_exact(d)
            .zip(back.control.chunks_exact(d))
            .map(|(a, b)| crate::bspline::distance(a, b))
            .fold(0.0, f64::max);
        if bound.is_nan() || bound > tol {
            return Err(Error::ReductionExceedsTol {
                degree: Some(p),
                bound,
                tol,
            });
        }
        Ok((reduced, bound))
    }
}
