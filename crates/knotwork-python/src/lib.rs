//! The PyO3 binding of the knotwork core: numpy arrays in and out, core errors mapped
//! onto `knotwork.errors`, the interpreter released around every loop over points.
//!
//! Nothing here computes: each method converts its arguments, calls the core and
//! converts the result. The Python package (`python/knotwork`) shapes and checks the
//! arrays first (C-contiguous float64, ranks), so the binding only sees flat buffers.
//!
//! Each capability adds its methods in a module of its own (`#[pymethods]` blocks are
//! merged by pyo3's `multiple-pymethods`).

mod analysis;
mod buffers;
mod convert;
mod fit;
mod geometry;
mod kernels;
mod nurbs;
mod ops;
mod package;
mod surface;

use convert::{array1, array2, array3, computed, core_err, derivatives_shape, points, Floats};
use knotwork::{basis, BSpline, Bezier, KnotDomain, KnotVector};
use numpy::{PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

/// A validated knot vector (see `knotwork.KnotVector`).
#[pyclass(frozen, module = "knotwork._core", name = "KnotVectorCore")]
#[derive(Clone)]
pub(crate) struct PyKnotVector {
    pub(crate) inner: KnotVector,
}

#[pymethods]
impl PyKnotVector {
    #[new]
    fn new(py: Python<'_>, values: PyReadonlyArray1<'_, f64>) -> PyResult<Self> {
        let v = values.floats("knots")?.to_vec();
        Ok(PyKnotVector {
            inner: KnotVector::new(v).map_err(|e| core_err(py, e))?,
        })
    }

    #[staticmethod]
    fn clamped(py: Python<'_>, n_control: usize, degree: usize) -> PyResult<Self> {
        wrap_knots(py, KnotVector::clamped(n_control, degree))
    }

    #[staticmethod]
    fn unclamped(py: Python<'_>, n_control: usize, degree: usize) -> PyResult<Self> {
        wrap_knots(py, KnotVector::unclamped(n_control, degree))
    }

    #[staticmethod]
    fn closed(py: Python<'_>, n_points: usize, degree: usize) -> PyResult<Self> {
        wrap_knots(py, KnotVector::closed(n_points, degree))
    }

    fn mapped_to(&self, py: Python<'_>, degree: usize, start: f64, end: f64) -> PyResult<Self> {
        wrap_knots(py, self.inner.mapped_to(degree, start, end))
    }

    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, self.inner.values().to_vec())
    }

    fn multiplicity(&self, u: f64) -> usize {
        self.inner.multiplicity(u)
    }

    fn span(&self, py: Python<'_>, u: f64, degree: usize) -> PyResult<usize> {
        self.inner.span(u, degree).map_err(|e| core_err(py, e))
    }

    fn full_span(&self, py: Python<'_>, u: f64) -> PyResult<usize> {
        self.inner.full_span(u).map_err(|e| core_err(py, e))
    }

    fn distinct(&self) -> Vec<(f64, usize)> {
        self.inner.distinct()
    }

    fn domain(&self, py: Python<'_>, degree: usize) -> PyResult<(f64, f64)> {
        self.inner.domain(degree).map_err(|e| core_err(py, e))
    }

    fn check_for(&self, py: Python<'_>, degree: usize, n_control: usize) -> PyResult<()> {
        self.inner
            .check_for(degree, n_control)
            .map_err(|e| core_err(py, e))
    }

    /// Dense basis functions and derivatives `(nu + 1, len(u), n_basis)` anywhere
    /// in the knot range.
    fn basis<'py>(
        &self,
        py: Python<'py>,
        degree: usize,
        u: PyReadonlyArray1<'_, f64>,
        nu: usize,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let us = u.floats("u")?;
        let n = self.inner.n_basis(degree).map_err(|e| core_err(py, e))?;
        let kv = &self.inner;
        computed(py, derivatives_shape(py, nu, us.len(), n)?, |out| {
            basis::dense_derivatives_into(kv, degree, us, nu, out)
        })
    }

    /// Sparse basis: first index `(len(u),)` and values `(nu + 1, len(u), degree + 1)`;
    /// with `extrapolate`, the end spans continue outside the domain.
    #[allow(clippy::type_complexity)]
    #[pyo3(signature = (degree, u, nu, extrapolate=false))]
    fn basis_sparse<'py>(
        &self,
        py: Python<'py>,
        degree: usize,
        u: PyReadonlyArray1<'_, f64>,
        nu: usize,
        extrapolate: bool,
    ) -> PyResult<(Bound<'py, PyArray1<usize>>, Bound<'py, PyArray3<f64>>)> {
        let us = u.floats("u")?;
        // The degree first (it bounds the row length), then the result's size.
        self.inner.n_basis(degree).map_err(|e| core_err(py, e))?;
        let shape = derivatives_shape(py, nu, us.len(), degree + 1)?;
        let mut first = vec![0usize; us.len()];
        let mut values = vec![0.0; shape.iter().product()];
        let kv = &self.inner;
        let rows = if extrapolate {
            basis::sparse_extrapolated_into
        } else {
            basis::sparse_into
        };
        py.detach(|| rows(kv, degree, us, nu, &mut first, &mut values))
            .map_err(|e| core_err(py, e))?;
        Ok((PyArray1::from_vec(py, first), array3(py, values, shape)?))
    }

    /// `N_{index,degree}(u)` for every `u` (A2.4).
    fn basis_function<'py>(
        &self,
        py: Python<'py>,
        degree: usize,
        index: usize,
        u: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let us = u.floats("u")?;
        let out: Result<Vec<f64>, _> = us
            .iter()
            .map(|&x| basis::one(&self.inner, degree, index, x))
            .collect();
        Ok(array1(py, out.map_err(|e| core_err(py, e))?))
    }

    /// The triangular scheme at `u`: `(span, [(degree, first, values), ...])`.
    fn triangle(&self, py: Python<'_>, degree: usize, u: f64) -> PyResult<(usize, TriangleRows)> {
        let (span, rows) = basis::triangle(&self.inner, degree, u).map_err(|e| core_err(py, e))?;
        Ok((
            span,
            rows.into_iter()
                .map(|r| (r.degree, r.first, r.values))
                .collect(),
        ))
    }
}

/// Rows of the triangular scheme: `(degree, first index, values)`.
type TriangleRows = Vec<(usize, usize, Vec<f64>)>;

fn wrap_knots(py: Python<'_>, r: knotwork::Result<KnotVector>) -> PyResult<PyKnotVector> {
    r.map(|inner| PyKnotVector { inner })
        .map_err(|e| core_err(py, e))
}

/// A B-spline curve (see `knotwork.BSpline`).
#[pyclass(frozen, module = "knotwork._core", name = "BSplineCore")]
pub(crate) struct PyBSpline {
    pub(crate) inner: BSpline,
}

buffers::shared_methods!(PyBSpline, derivatives);

#[pymethods]
impl PyBSpline {
    #[new]
    fn new(
        py: Python<'_>,
        knots: &PyKnotVector,
        control_points: PyReadonlyArray2<'_, f64>,
        degree: usize,
        periodic: bool,
    ) -> PyResult<Self> {
        let (control, dim) = points(&control_points)?;
        let kv = knots.inner.clone();
        let r = if periodic {
            BSpline::new_periodic(kv, control, dim, degree)
        } else {
            BSpline::new(kv, control, dim, degree)
        };
        wrap_bspline(py, r)
    }

    #[staticmethod]
    #[pyo3(signature = (control_points, degree, domain=None))]
    fn clamped(
        py: Python<'_>,
        control_points: PyReadonlyArray2<'_, f64>,
        degree: usize,
        domain: Option<(f64, f64)>,
    ) -> PyResult<Self> {
        let (control, dim) = points(&control_points)?;
        wrap_bspline(
            py,
            BSpline::clamped(control, dim, degree, knot_domain(domain)),
        )
    }

    #[staticmethod]
    #[pyo3(signature = (control_points, degree, domain=None))]
    fn unclamped(
        py: Python<'_>,
        control_points: PyReadonlyArray2<'_, f64>,
        degree: usize,
        domain: Option<(f64, f64)>,
    ) -> PyResult<Self> {
        let (control, dim) = points(&control_points)?;
        wrap_bspline(
            py,
            BSpline::unclamped(control, dim, degree, knot_domain(domain)),
        )
    }

    #[staticmethod]
    fn closed(
        py: Python<'_>,
        control_points: PyReadonlyArray2<'_, f64>,
        degree: usize,
    ) -> PyResult<Self> {
        let (control, dim) = points(&control_points)?;
        wrap_bspline(py, BSpline::closed(control, dim, degree))
    }

    fn derivative(&self, py: Python<'_>, nu: usize) -> PyResult<Self> {
        wrap_bspline(py, self.inner.derivative(nu))
    }

    /// `(span, u, levels)`: every level of de Boor's algorithm at `u`.
    #[allow(clippy::type_complexity)]
    fn de_boor<'py>(
        &self,
        py: Python<'py>,
        u: f64,
    ) -> PyResult<(usize, f64, Vec<Bound<'py, PyArray2<f64>>>)> {
        let net = self.inner.de_boor(u).map_err(|e| core_err(py, e))?;
        let d = self.inner.dim();
        let levels = net
            .levels
            .into_iter()
            .map(|l| {
                let rows = l.len() / d;
                array2(py, l, rows, d)
            })
            .collect::<PyResult<_>>()?;
        Ok((net.span, net.u, levels))
    }
}

/// The Python keyword `domain=(start, end)` (or `None`) as the core's option.
fn knot_domain(domain: Option<(f64, f64)>) -> KnotDomain {
    domain.map_or(KnotDomain::Standard, |(a, b)| KnotDomain::Interval(a, b))
}

pub(crate) fn wrap_bspline(py: Python<'_>, r: knotwork::Result<BSpline>) -> PyResult<PyBSpline> {
    r.map(|inner| PyBSpline { inner })
        .map_err(|e| core_err(py, e))
}

/// A Bezier curve (see `knotwork.Bezier`).
#[pyclass(frozen, module = "knotwork._core", name = "BezierCore")]
pub(crate) struct PyBezier {
    pub(crate) inner: Bezier,
}

buffers::shared_methods!(PyBezier, derivatives);

#[pymethods]
impl PyBezier {
    #[new]
    fn new(py: Python<'_>, control_points: PyReadonlyArray2<'_, f64>) -> PyResult<Self> {
        let (control, dim) = points(&control_points)?;
        Bezier::new(control, dim)
            .map(|inner| PyBezier { inner })
            .map_err(|e| core_err(py, e))
    }

    fn de_casteljau<'py>(
        &self,
        py: Python<'py>,
        u: f64,
        extrapolate: bool,
    ) -> PyResult<Vec<Bound<'py, PyArray2<f64>>>> {
        let d = self.inner.dim();
        self.inner
            .de_casteljau(u, extrapolate.into())
            .map_err(|e| core_err(py, e))?
            .into_iter()
            .map(|l| {
                let rows = l.len() / d;
                array2(py, l, rows, d)
            })
            .collect()
    }

    fn split(&self, py: Python<'_>, u: f64) -> PyResult<(Self, Self)> {
        let (a, b) = self.inner.split(u).map_err(|e| core_err(py, e))?;
        Ok((PyBezier { inner: a }, PyBezier { inner: b }))
    }

    fn derivative(&self, py: Python<'_>, nu: usize) -> PyResult<Self> {
        let inner = self.inner.derivative(nu).map_err(|e| core_err(py, e))?;
        Ok(PyBezier { inner })
    }

    fn reversed(&self) -> Self {
        PyBezier {
            inner: self.inner.reversed(),
        }
    }

    fn to_bspline(&self) -> PyBSpline {
        PyBSpline {
            inner: self.inner.to_bspline(),
        }
    }
}

/// Limits the parallel kernels to `n` threads (0: one per core).
#[pyfunction]
fn set_num_threads(n: usize) {
    knotwork::threads::set_num_threads(n);
}

/// The number of threads the parallel kernels use.
#[pyfunction]
fn get_num_threads() -> usize {
    knotwork::threads::num_threads()
}

/// The compiled core of knotwork.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyKnotVector>()?;
    m.add_class::<PyBSpline>()?;
    m.add_class::<PyBezier>()?;
    nurbs::register(m)?;
    fit::register(m)?;
    analysis::register(m)?;
    package::register(m)?;
    kernels::register(m)?;
    surface::register(m)?;
    m.add("PARALLEL_MIN", knotwork::bspline::PARALLEL_MIN)?;
    m.add("MAX_DEGREE", knotwork::validate::MAX_DEGREE)?;
    m.add("MAX_VALUES", knotwork::validate::MAX_VALUES)?;
    m.add_function(wrap_pyfunction!(set_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(get_num_threads, m)?)?;
    Ok(())
}
