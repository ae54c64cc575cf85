//! Binding of the toolbox operations: knots, degree, split, join, transforms.

use crate::convert::{array3, core_err, Floats};
use crate::{wrap_bspline, PyBSpline, PyBezier};
use knotwork::{BSpline, Bezier, Breaks};
use numpy::{PyArray3, PyReadonlyArray1};
use pyo3::prelude::*;

/// The core's answer as the binding's class (`class` of the core curve), or its error
/// as the Python exception.
pub(crate) fn wrap<T, C>(
    py: Python<'_>,
    r: knotwork::Result<T>,
    class: impl FnOnce(T) -> C,
) -> PyResult<C> {
    r.map(class).map_err(|e| core_err(py, e))
}

/// The Python keyword `breaks=` (an array, or `None` for uniform breaks) as the core's
/// option.
pub(crate) fn breaks_of<'a>(breaks: &'a Option<PyReadonlyArray1<'_, f64>>) -> PyResult<Breaks<'a>> {
    Ok(match breaks {
        Some(b) => Breaks::At(b.floats("breaks")?),
        None => Breaks::Uniform,
    })
}

/// The toolbox operations that the curve classes share, written once and stamped onto
/// each class (pyo3's `multiple-pymethods`, as in `buffers.rs`): the class holds its
/// core curve as `inner`, whose methods of the same names return that curve. Every
/// class has `elevate` and `transformed`; with `spline`, B-splines and NURBS curves
/// also share the knot getters and operations, removal (`curve`, `removed`, `bound`),
/// split, subcurve, reversal, reparametrization and join.
macro_rules! shared_ops {
    ($class:ident) => {
        #[::pyo3::pymethods]
        impl $class {
            fn elevate(&self, py: ::pyo3::Python<'_>, times: usize) -> ::pyo3::PyResult<Self> {
                $crate::ops::wrap(py, self.inner.elevate(times), |inner| Self { inner })
            }

            /// `x -> matrix x + offset` with `matrix` of shape `(out_dim, dim)`.
            fn transformed(
                &self,
                py: ::pyo3::Python<'_>,
                matrix: ::numpy::PyReadonlyArray2<'_, f64>,
                offset: ::numpy::PyReadonlyArray1<'_, f64>,
            ) -> ::pyo3::PyResult<Self> {
                let (m, out_dim, o) = $crate::convert::affine(&matrix, &offset)?;
                $crate::ops::wrap(py, self.inner.transformed(m, out_dim, o), |inner| Self {
                    inner,
                })
            }
        }
    };
    ($class:ident, spline) => {
        $crate::ops::shared_ops!($class);

        #[::pyo3::pymethods]
        impl $class {
            #[getter]
            fn knots(&self) -> $crate::PyKnotVector {
                $crate::PyKnotVector {
                    inner: self.inner.knots().clone(),
                }
            }

            #[getter]
            fn periodic(&self) -> bool {
                self.inner.is_periodic()
            }

            #[getter]
            fn domain(&self) -> (f64, f64) {
                self.inner.domain()
            }

            fn insert_knot(
                &self,
                py: ::pyo3::Python<'_>,
                u: f64,
                times: usize,
            ) -> ::pyo3::PyResult<Self> {
                $crate::ops::wrap(py, self.inner.insert_knot(u, times), |inner| Self { inner })
            }

            fn refine(
                &self,
                py: ::pyo3::Python<'_>,
                knots: ::numpy::PyReadonlyArray1<'_, f64>,
            ) -> ::pyo3::PyResult<Self> {
                use $crate::convert::Floats as _;
                let x = knots.floats("knots")?;
                $crate::ops::wrap(py, self.inner.refine(x), |inner| Self { inner })
            }

            /// `(curve, removed, bound)`.
            fn remove_knot(
                &self,
                py: ::pyo3::Python<'_>,
                u: f64,
                times: usize,
                tol: f64,
            ) -> ::pyo3::PyResult<(Self, usize, f64)> {
                let r = self.inner.remove_knot(u, times, tol);
                let r = r.map_err(|e| $crate::convert::core_err(py, e))?;
                Ok((Self { inner: r.curve }, r.removed, r.bound))
            }

            /// `(curve, removed, bound)`.
            fn simplify(
                &self,
                py: ::pyo3::Python<'_>,
                tol: f64,
            ) -> ::pyo3::PyResult<(Self, usize, f64)> {
                let r = self.inner.simplify(tol);
                let r = r.map_err(|e| $crate::convert::core_err(py, e))?;
                Ok((Self { inner: r.curve }, r.removed, r.bound))
            }

            /// `(curve, removed, bound)`.
            fn reduce(
                &self,
                py: ::pyo3::Python<'_>,
                tol: f64,
            ) -> ::pyo3::PyResult<(Self, usize, f64)> {
                let r = self.inner.reduce(tol);
                let r = r.map_err(|e| $crate::convert::core_err(py, e))?;
                Ok((Self { inner: r.curve }, r.removed, r.bound))
            }

            fn clamped_form(&self, py: ::pyo3::Python<'_>) -> ::pyo3::PyResult<Self> {
                $crate::ops::wrap(py, self.inner.clamped_form(), |inner| Self { inner })
            }

            fn split(&self, py: ::pyo3::Python<'_>, u: f64) -> ::pyo3::PyResult<(Self, Self)> {
                let (a, b) = self
                    .inner
                    .split(u)
                    .map_err(|e| $crate::convert::core_err(py, e))?;
                Ok((Self { inner: a }, Self { inner: b }))
            }

            fn subcurve(&self, py: ::pyo3::Python<'_>, u0: f64, u1: f64) -> ::pyo3::PyResult<Self> {
                $crate::ops::wrap(py, self.inner.subcurve(u0, u1), |inner| Self { inner })
            }

            fn reversed(&self, py: ::pyo3::Python<'_>) -> ::pyo3::PyResult<Self> {
                $crate::ops::wrap(py, self.inner.reversed(), |inner| Self { inner })
            }

            fn reparametrized(
                &self,
                py: ::pyo3::Python<'_>,
                start: f64,
                end: f64,
            ) -> ::pyo3::PyResult<Self> {
                $crate::ops::wrap(py, self.inner.reparametrized(start, end), |inner| Self {
                    inner,
                })
            }

            fn join(
                &self,
                py: ::pyo3::Python<'_>,
                other: &$class,
                tol: f64,
            ) -> ::pyo3::PyResult<Self> {
                $crate::ops::wrap(py, self.inner.join(&other.inner, tol), |inner| Self {
                    inner,
                })
            }
        }
    };
}

pub(crate) use shared_ops;

shared_ops!(PyBSpline, spline);
shared_ops!(PyBezier);

#[pymethods]
impl PyBSpline {
    /// The Bezier pieces, and all their control points in one array
    /// `(pieces, degree + 1, dim)`: the Python curves share it (one array instead of one
    /// per piece, the cost of a million pieces).
    fn to_beziers<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Vec<PyBezier>, Bound<'py, PyArray3<f64>>)> {
        let segments = self.inner.to_beziers().map_err(|e| core_err(py, e))?;
        let shape = [segments.len(), self.inner.degree() + 1, self.inner.dim()];
        let mut all = Vec::with_capacity(shape.iter().product());
        for s in &segments {
            all.extend_from_slice(s.curve.control_points());
        }
        let control = array3(py, all, shape)?;
        let pieces = segments
            .into_iter()
            .map(|s| PyBezier { inner: s.curve })
            .collect();
        Ok((pieces, control))
    }

    #[staticmethod]
    #[pyo3(signature = (curves, breaks, tol))]
    fn from_beziers(
        py: Python<'_>,
        curves: Vec<PyRef<'_, PyBezier>>,
        breaks: Option<PyReadonlyArray1<'_, f64>>,
        tol: f64,
    ) -> PyResult<Self> {
        let beziers: Vec<Bezier> = curves.iter().map(|c| c.inner.clone()).collect();
        wrap_bspline(
            py,
            BSpline::from_beziers(&beziers, breaks_of(&breaks)?, tol),
        )
    }
}

#[pymethods]
impl PyBezier {
    fn reduce(&self, py: Python<'_>, tol: f64) -> PyResult<(Self, f64)> {
        let (c, bound) = self.inner.reduce(tol).map_err(|e| core_err(py, e))?;
        Ok((PyBezier { inner: c }, bound))
    }
}
