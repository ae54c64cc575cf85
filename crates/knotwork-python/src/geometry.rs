//! Binding of the geometric queries (`knotwork::geometry`).
//!
//! The same methods on `BSplineCore`, `BezierCore` and `NURBSCore` (one macro, a
//! `#[pymethods]` block each): arrays in, arrays out, the interpreter released around the work. The
//! Python package (`knotwork._geometry`) checks shapes and tolerances first.

use knotwork::geometry::{CurveGeometry, CurveIntersection, Overlap, ParamCurve};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use crate::convert::{array1, array2, core_err, Floats};
use crate::nurbs::PyNurbs;
use crate::{PyBSpline, PyBezier};

type Arr1<'py> = Bound<'py, PyArray1<f64>>;
type Arr2<'py> = Bound<'py, PyArray2<f64>>;
type Index1<'py> = Bound<'py, PyArray1<i64>>;

/// Calls `f` with the core curve held by a `BSplineCore`, `BezierCore` or `NURBSCore`.
fn with_curve<R>(
    other: &Bound<'_, PyAny>,
    f: impl FnOnce(&(dyn ParamCurve + Sync)) -> R,
) -> PyResult<R> {
    if let Ok(b) = other.cast::<PyBSpline>() {
        return Ok(f(&b.get().inner));
    }
    if let Ok(b) = other.cast::<PyBezier>() {
        return Ok(f(&b.get().inner));
    }
    if let Ok(b) = other.cast::<PyNurbs>() {
        return Ok(f(&b.get().inner));
    }
    Err(PyTypeError::new_err(format!(
        "other must be a knotwork curve (BSplineCore, BezierCore or NURBSCore), got {}",
        other.get_type().name()?
    )))
}

/// `(u, v, points)` arrays of curve intersections.
fn intersections<'py>(
    py: Python<'py>,
    hits: Vec<CurveIntersection>,
    dim: usize,
) -> PyResult<(Arr1<'py>, Arr1<'py>, Arr2<'py>)> {
    let n = hits.len();
    let u = hits.iter().map(|h| h.u).collect();
    let v = hits.iter().map(|h| h.v).collect();
    let p = hits.into_iter().flat_map(|h| h.point).collect();
    Ok((array1(py, u), array1(py, v), array2(py, p, n, dim)?))
}

/// The `(k, 4)` array of shared stretches, rows `(u0, u1, v0, v1)`.
fn stretches<'py>(py: Python<'py>, shared: Vec<Overlap>) -> PyResult<Arr2<'py>> {
    let n = shared.len();
    let flat = shared
        .into_iter()
        .flat_map(|o| [o.u.0, o.u.1, o.v.0, o.v.1])
        .collect();
    array2(py, flat, n, 4)
}

fn indices(py: Python<'_>, idx: Vec<usize>) -> Index1<'_> {
    PyArray1::from_vec(py, idx.into_iter().map(|i| i as i64).collect())
}

fn flat2<'a>(a: &'a PyReadonlyArray2<'_, f64>, argument: &str) -> PyResult<(&'a [f64], usize)> {
    let dim = a.shape()[1];
    let flat = a.as_slice().map_err(|_| {
        pyo3::exceptions::PyValueError::new_err(format!(
            "{argument} must be a C-contiguous float64 array"
        ))
    })?;
    Ok((flat, dim))
}

/// `query(u)` with the interpreter released: `(len(u),)` when `columns == 0`, else
/// `(len(u), columns)`.
fn pointwise<'py>(
    py: Python<'py>,
    u: PyReadonlyArray1<'_, f64>,
    columns: usize,
    query: impl FnOnce(&[f64]) -> knotwork::Result<Vec<f64>> + Send,
) -> PyResult<Bound<'py, PyAny>> {
    let us = u.floats("u")?;
    let out = py.detach(|| query(us)).map_err(|e| core_err(py, e))?;
    if columns == 0 {
        return Ok(array1(py, out).into_any());
    }
    Ok(array2(py, out, us.len(), columns)?.into_any())
}

macro_rules! geometry_methods {
    ($class:ty) => {
        // The pointwise queries: name and the columns of its result (0: one value per u).
        geometry_methods!(@impl $class;
            /// Unit tangents `(len(u), dim)`.
            tangent, |c| ParamCurve::dim(c);
            /// Unit normals `(len(u), dim)`: left normal in 2-D, principal normal above.
            normal, |c| ParamCurve::dim(c);
            /// Binormals `(len(u), 3)` of a 3-D curve.
            binormal, |_| 3;
            /// Curvature `(len(u),)`, signed in 2-D.
            curvature, |_| 0;
            /// Torsion `(len(u),)` of a 3-D curve.
            torsion, |_| 0;
        );
    };
    (@impl $class:ty; $($(#[$doc:meta])* $name:ident, $columns:expr;)*) => {
        #[pymethods]
        impl $class {
            $(
                $(#[$doc])*
                fn $name<'py>(
                    &self,
                    py: Python<'py>,
                    u: PyReadonlyArray1<'_, f64>,
                ) -> PyResult<Bound<'py, PyAny>> {
                    let c = &self.inner;
                    pointwise(py, u, ($columns)(c), |us| c.$name(us))
                }
            )*

            /// `(length, error_estimate)` over `[u0, u1]` (the domain's ends by default).
            #[pyo3(signature = (u0, u1, tol))]
            fn arc_length(
                &self,
                py: Python<'_>,
                u0: Option<f64>,
                u1: Option<f64>,
                tol: f64,
            ) -> PyResult<(f64, f64)> {
                let c = &self.inner;
                let (a, b) = ParamCurve::domain(c);
                let range = ::knotwork::ParamRange::Between(u0.unwrap_or(a), u1.unwrap_or(b));
                let r = py
                    .detach(|| c.length(range, tol))
                    .map_err(|e| core_err(py, e))?;
                Ok((r.value, r.error))
            }

            /// Parameters at arc lengths `s` from the start.
            fn param_at_length<'py>(
                &self,
                py: Python<'py>,
                s: PyReadonlyArray1<'_, f64>,
                tol: f64,
            ) -> PyResult<Arr1<'py>> {
                let ss = s.floats("s")?;
                let c = &self.inner;
                let out = py
                    .detach(|| c.param_at_length(ss, tol))
                    .map_err(|e| core_err(py, e))?;
                Ok(array1(py, out))
            }

            /// `n` parameters at equal arc-length steps, both ends included.
            fn sample_equal_length<'py>(
                &self,
                py: Python<'py>,
                n: usize,
                tol: f64,
            ) -> PyResult<Arr1<'py>> {
                let c = &self.inner;
                let out = py
                    .detach(|| c.sample_equal_length(n, tol))
                    .map_err(|e| core_err(py, e))?;
                Ok(array1(py, out))
            }

            /// `(u, points, distance)` of the closest points to `points` `(k, dim)`.
            #[allow(clippy::type_complexity)]
            fn closest_point<'py>(
                &self,
                py: Python<'py>,
                points: PyReadonlyArray2<'_, f64>,
                tol: f64,
            ) -> PyResult<(Arr1<'py>, Arr2<'py>, Arr1<'py>)> {
                let (q, dim) = flat2(&points, "points")?;
                let c = &self.inner;
                if dim != ParamCurve::dim(c) {
                    return Err(core_err(
                        py,
                        knotwork::Error::LengthMismatch {
                            argument: "points (columns)",
                            expected: ParamCurve::dim(c),
                            got: dim,
                        },
                    ));
                }
                let r = py
                    .detach(|| c.closest_points(q, tol))
                    .map_err(|e| core_err(py, e))?;
                let n = r.u.len();
                Ok((
                    array1(py, r.u),
                    array2(py, r.points, n, dim)?,
                    array1(py, r.distance),
                ))
            }

            /// `(min, max)` of the tight bounding box.
            fn bounding_box<'py>(&self, py: Python<'py>) -> PyResult<(Arr1<'py>, Arr1<'py>)> {
                let c = &self.inner;
                let (lo, hi) = py
                    .detach(|| c.bounding_box())
                    .map_err(|e| core_err(py, e))?;
                Ok((array1(py, lo), array1(py, hi)))
            }

            /// Indices of the control points' convex hull, counter-clockwise (2-D).
            fn control_hull<'py>(&self, py: Python<'py>) -> PyResult<Index1<'py>> {
                let h = self.inner.control_hull().map_err(|e| core_err(py, e))?;
                Ok(indices(py, h))
            }

            /// Indices of the convex hull of the span's control points at `u` (2-D).
            fn span_hull<'py>(&self, py: Python<'py>, u: f64) -> PyResult<Index1<'py>> {
                let h = self.inner.span_hull(u).map_err(|e| core_err(py, e))?;
                Ok(indices(py, h))
            }

            /// `(points, u)` of a polyline within `tol` of the curve.
            fn flatten<'py>(&self, py: Python<'py>, tol: f64) -> PyResult<(Arr2<'py>, Arr1<'py>)> {
                let c = &self.inner;
                let r = py.detach(|| c.flatten(tol)).map_err(|e| core_err(py, e))?;
                let n = r.u.len();
                Ok((
                    array2(py, r.points, n, ParamCurve::dim(c))?,
                    array1(py, r.u),
                ))
            }

            /// `(u, v, points, overlaps)` of the intersections with another core curve:
            /// the isolated points, and the shared stretches as rows `(u0, u1, v0, v1)`.
            #[allow(clippy::type_complexity)]
            fn intersect<'py>(
                &self,
                py: Python<'py>,
                other: &Bound<'py, PyAny>,
                tol: f64,
            ) -> PyResult<(Arr1<'py>, Arr1<'py>, Arr2<'py>, Arr2<'py>)> {
                let c = &self.inner;
                let (hits, shared) = with_curve(other, |o| py.detach(|| c.intersections(o, tol)))?
                    .map_err(|e| core_err(py, e))?;
                let (u, v, p) = intersections(py, hits, ParamCurve::dim(c))?;
                Ok((u, v, p, stretches(py, shared)?))
            }

            /// `(u, v, points)` of the self-intersections, `u < v` (2-D).
            #[allow(clippy::type_complexity)]
            fn self_intersections<'py>(
                &self,
                py: Python<'py>,
                tol: f64,
            ) -> PyResult<(Arr1<'py>, Arr1<'py>, Arr2<'py>)> {
                let c = &self.inner;
                let hits = py
                    .detach(|| c.self_intersections(tol))
                    .map_err(|e| core_err(py, e))?;
                intersections(py, hits, ParamCurve::dim(c))
            }

            /// `(u, t, points)` of the intersections with the line `point + t direction`.
            #[allow(clippy::type_complexity)]
            fn intersect_line<'py>(
                &self,
                py: Python<'py>,
                point: PyReadonlyArray1<'_, f64>,
                direction: PyReadonlyArray1<'_, f64>,
                tol: f64,
            ) -> PyResult<(Arr1<'py>, Arr1<'py>, Arr2<'py>)> {
                let (q, dir) = (point.floats("point")?, direction.floats("direction")?);
                let c = &self.inner;
                let hits = py
                    .detach(|| c.intersect_line(q, dir, tol))
                    .map_err(|e| core_err(py, e))?;
                let n = hits.len();
                let u = hits.iter().map(|h| h.u).collect();
                let t = hits.iter().map(|h| h.t).collect();
                let p = hits.into_iter().flat_map(|h| h.point).collect();
                Ok((array1(py, u), array1(py, t), array2(py, p, n, 2)?))
            }

            /// `(u, points)` of the intersections with a plane (3-D).
            fn intersect_plane<'py>(
                &self,
                py: Python<'py>,
                point: PyReadonlyArray1<'_, f64>,
                normal: PyReadonlyArray1<'_, f64>,
                tol: f64,
            ) -> PyResult<(Arr1<'py>, Arr2<'py>)> {
                let (q, nrm) = (point.floats("point")?, normal.floats("normal")?);
                let c = &self.inner;
                let hits = py
                    .detach(|| c.intersect_plane(q, nrm, tol))
                    .map_err(|e| core_err(py, e))?;
                let n = hits.len();
                let u = hits.iter().map(|h| h.u).collect();
                let p = hits.into_iter().flat_map(|h| h.point).collect();
                Ok((array1(py, u), array2(py, p, n, 3)?))
            }
        }
    };
}

geometry_methods!(PyBSpline);
geometry_methods!(PyBezier);
geometry_methods!(PyNurbs);
