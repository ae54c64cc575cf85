//! Convex hulls of control points: the notes' convex hull and strong convex hull
//! properties, drawn.
//!
//! Andrew's monotone chain (A. M. Andrew, "Another efficient algorithm for convex hulls
//! in two dimensions", Inf. Proc. Letters 9 (1979); de Berg et al., *Computational
//! Geometry*, 3rd ed., 1.1): sort by `(x, y)`, build the lower and the upper chain,
//! dropping every point that does not make a strict left turn. `O(n log n)`.

use super::{check_dim, ParamCurve};
use crate::error::Result;

/// The convex hull of 2-D points (flat, two per point): the indices of its vertices,
/// counter-clockwise, starting at the smallest `(x, y)`. Points on an edge are not
/// vertices; of equal points the first index is kept. All points on one line give the
/// two extreme ones (one, if all are equal).
pub fn convex_hull_2d(points: &[f64]) -> Vec<usize> {
    let n = points.len() / 2;
    let at = |i: usize| (points[2 * i], points[2 * i + 1]);
    let mut idx: Vec<usize> = (0..n).collect();
    idx.sort_by(|&a, &b| {
        let (pa, pb) = (at(a), at(b));
        pa.0.total_cmp(&pb.0)
            .then(pa.1.total_cmp(&pb.1))
            .then(a.cmp(&b))
    });
    idx.dedup_by(|b, a| at(*a) == at(*b));
    if idx.len() < 3 {
        return idx;
    }
    let cross = |o: usize, a: usize, b: usize| {
        let (po, pa, pb) = (at(o), at(a), at(b));
        (pa.0 - po.0) * (pb.1 - po.1) - (pa.1 - po.1) * (pb.0 - po.0)
    };
    let mut hull: Vec<usize> = Vec::with_capacity(2 * idx.len());
    for &i in &idx {
        while hull.len() >= 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], i) <= 0.0 {
            hull.pop();
        }
        hull.push(i);
    }
    let lower = hull.len() + 1;
    for &i in idx.iter().rev().skip(1) {
        while hull.len() >= lower && cross(hull[hull.len() - 2], hull[hull.len() - 1], i) <= 0.0 {
            hull.pop();
        }
        hull.push(i);
    }
    hull.pop();
    hull
}

pub(crate) fn control_hull<C: ParamCurve + ?Sized>(curve: &C) -> Result<Vec<usize>> {
    check_dim("a convex hull", curve.dim(), &[2])?;
    Ok(convex_hull_2d(curve.control_polygon()))
}

pub(crate) fn span_hull<C: ParamCurve + ?Sized>(curve: &C, u: f64) -> Result<Vec<usize>> {
    check_dim("a convex hull", curve.dim(), &[2])?;
    let range = curve.span_control(u)?;
    let first = range.start;
    let pts = &curve.control_polygon()[2 * range.start..2 * range.end];
    Ok(convex_hull_2d(pts).into_iter().map(|i| i + first).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_with_inner_and_edge_points() {
        let pts = [0., 0., 2., 0., 1., 1., 2., 2., 1., 0., 0., 2., 0., 0.];
        assert_eq!(convex_hull_2d(&pts), vec![0, 1, 3, 5]);
        assert_eq!(convex_hull_2d(&[0., 0., 1., 1., 2., 2.]), vec![0, 2]);
        assert_eq!(convex_hull_2d(&[1., 1., 1., 1.]), vec![0]);
    }
}
