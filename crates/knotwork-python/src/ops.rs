//! Binding of the toolbox operations: knots, degree, split, join, transforms.

use crate::convert::{affine, array3, core_err, Floats};
use crate::{wrap_bspline, PyBSpline, PyBezier};
use knotwork::bspline::Removal;
use knotwork::{BSpline, Bezier, Breaks};
use numpy::{PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

/// `(curve, removed, bound)` of a removal.
type RemovalTuple = (PyBSpline, usize, f64);

fn removal(r: Removal) -> RemovalTuple {
    (PyBSpline { inner: r.curve }, r.removed, r.bound)
}

#[pymethods]
impl PyBSpline {
    fn insert_knot(&self, py: Python<'_>, u: f64, times: usize) -> PyResult<Self> {
        wrap_bspline(py, self.inner.insert_knot(u, times))
    }

    fn refine(&self, py: Python<'_>, knots: PyReadonlyArray1<'_, f64>) -> PyResult<Self> {
        let x = knots.floats("knots")?;
        wrap_bspline(py, self.inner.refine(x))
    }

    fn remove_knot(
        &self,
        py: Python<'_>,
        u: f64,
        times: usize,
        tol: f64,
    ) -> PyResult<RemovalTuple> {
        self.inner
            .remove_knot(u, times, tol)
            .map(removal)
            .map_err(|e| core_err(py, e))
    }

    fn simplify(&self, py: Python<'_>, tol: f64) -> PyResult<RemovalTuple> {
        self.inner
            .simplify(tol)
            .map(removal)
            .map_err(|e| core_err(py, e))
    }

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
        let b = match &breaks {
            Some(a) => Breaks::At(a.floats("breaks")?),
            None => Breaks::Uniform,
        };
        wrap_bspline(py, BSpline::from_beziers(&beziers, b, tol))
    }

    fn elevate(&self, py: Python<'_>, times: usize) -> PyResult<Self> {
        wrap_bspline(py, self.inner.elevate(times))
    }

    fn reduce(&self, py: Python<'_>, tol: f64) -> PyResult<RemovalTuple> {
        self.inner
            .reduce(tol)
            .map(removal)
            .map_err(|e| core_err(py, e))
    }

    fn split(&self, py: Python<'_>, u: f64) -> PyResult<(Self, Self)> {
        let (a, b) = self.inner.split(u).map_err(|e| core_err(py, e))?;
        Ok((PyBSpline { inner: a }, PyBSpline { inner: b }))
    }

    fn subcurve(&self, py: Python<'_>, u0: f64, u1: f64) -> PyResult<Self> {
        wrap_bspline(py, self.inner.subcurve(u0, u1))
    }

    fn reparametrized(&self, py: Python<'_>, start: f64, end: f64) -> PyResult<Self> {
        wrap_bspline(py, self.inner.reparametrized(start, end))
    }

    fn join(&self, py: Python<'_>, other: &PyBSpline, tol: f64) -> PyResult<Self> {
        wrap_bspline(py, self.inner.join(&other.inner, tol))
    }

    fn clamped_form(&self, py: Python<'_>) -> PyResult<Self> {
        wrap_bspline(py, self.inner.clamped_form())
    }

    fn transformed(
        &self,
        py: Python<'_>,
        matrix: PyReadonlyArray2<'_, f64>,
        offset: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        let (m, out_dim, o) = affine(&matrix, &offset)?;
        wrap_bspline(py, self.inner.transformed(m, out_dim, o))
    }
}

#[pymethods]
impl PyBezier {
    fn elevate(&self, py: Python<'_>, times: usize) -> PyResult<Self> {
        self.inner
            .elevate(times)
            .map(|inner| PyBezier { inner })
            .map_err(|e| core_err(py, e))
    }

    fn reduce(&self, py: Python<'_>, tol: f64) -> PyResult<(Self, f64)> {
        let (c, bound) = self.inner.reduce(tol).map_err(|e| core_err(py, e))?;
        Ok((PyBezier { inner: c }, bound))
    }

    fn transformed(
        &self,
        py: Python<'_>,
        matrix: PyReadonlyArray2<'_, f64>,
        offset: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        let (m, out_dim, o) = affine(&matrix, &offset)?;
        self.inner
            .transformed(m, out_dim, o)
            .map(|inner| PyBezier { inner })
            .map_err(|e| core_err(py, e))
    }
}
