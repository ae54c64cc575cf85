//! Binding of the core's analysis on splines: antiderivatives and integrals, roots and
//! extrema, smoothing with automatic knots. The Python layer (`knotwork.curves.
//! _analysis`) checks the arguments and resolves the string options; here the core
//! runs and its result becomes numpy.

use crate::convert::{array1, core_err, typed_err, Floats};
use crate::nurbs::PyNurbs;
use crate::{wrap_bspline, PyBSpline};
use knotwork::fit::{self, AutoKnots, Reached};
use knotwork::ExtrapolateIntegral;
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

/// `"no"`, `"yes"` or `"periodic"` as the core's [`ExtrapolateIntegral`].
fn extrapolation(py: Python<'_>, name: &str) -> PyResult<ExtrapolateIntegral> {
    match name {
        "no" => Ok(ExtrapolateIntegral::No),
        "yes" => Ok(ExtrapolateIntegral::Yes),
        "periodic" => Ok(ExtrapolateIntegral::Periodic),
        other => Err(typed_err(
            py,
            "ParameterError",
            format!("extrapolate must be False, True or 'periodic', got {other:?}"),
            "extrapolate",
            "one_of",
            other.into_pyobject(py)?.into_any().unbind(),
        )),
    }
}

#[pymethods]
impl PyBSpline {
    /// The `nu`-th antiderivative (de Boor's knot-difference sum).
    fn antiderivative(&self, py: Python<'_>, nu: usize) -> PyResult<Self> {
        wrap_bspline(py, self.inner.antiderivative(nu))
    }

    /// `int_a^b P(u) du`, one value per coordinate.
    fn integral<'py>(
        &self,
        py: Python<'py>,
        a: f64,
        b: f64,
        extrapolate: &str,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let mode = extrapolation(py, extrapolate)?;
        let v = self
            .inner
            .integral(a, b, mode)
            .map_err(|e| core_err(py, e))?;
        Ok(array1(py, v))
    }

    /// `(u, multiplicities)` where coordinate `coordinate` equals `value`.
    fn solve<'py>(
        &self,
        py: Python<'py>,
        value: f64,
        coordinate: usize,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Vec<usize>)> {
        let roots = py
            .detach(|| self.inner.solve(value, coordinate))
            .map_err(|e| core_err(py, e))?;
        let u = roots.iter().map(|r| r.u).collect();
        Ok((
            array1(py, u),
            roots.iter().map(|r| r.multiplicity).collect(),
        ))
    }

    /// The closed curve with this open curve's points, `C^continuity` at the seam.
    fn close(&self, py: Python<'_>, continuity: usize, tol: f64) -> PyResult<Self> {
        wrap_bspline(py, self.inner.close(continuity, tol))
    }

    /// FITPACK's periodic insertion (`insert(..., per=True)`) of `u`, `times` times.
    fn insert_knot_periodic(&self, py: Python<'_>, u: f64, times: usize) -> PyResult<Self> {
        wrap_bspline(py, self.inner.insert_knot_periodic(u, times))
    }

    /// The parameters of the local extrema of coordinate `coordinate`.
    fn extrema<'py>(
        &self,
        py: Python<'py>,
        coordinate: usize,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let u = py
            .detach(|| self.inner.extrema(coordinate))
            .map_err(|e| core_err(py, e))?;
        Ok(array1(py, u))
    }
}

/// Smoothing with automatic knots to the residual `s`: `(curve, rss, p, reached)`.
#[pyfunction]
#[pyo3(signature = (points, degree, s, parametrization="chord", parameters=None, weights=None, max_knots=None))]
#[allow(clippy::too_many_arguments)]
fn fit_smooth_to_residual(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    degree: usize,
    s: f64,
    parametrization: &str,
    parameters: Option<PyReadonlyArray1<'_, f64>>,
    weights: Option<PyReadonlyArray1<'_, f64>>,
    max_knots: Option<usize>,
) -> PyResult<(PyBSpline, f64, f64, &'static str)> {
    let (q, dim) = crate::fit::data(&points)?;
    let options = AutoKnots {
        parameters: crate::fit::parameters(py, parametrization, &parameters)?,
        weights: crate::fit::vec1(&weights, "weights")?,
        s,
        max_knots,
    };
    let r = py
        .detach(|| fit::smooth_to_residual(q, dim, degree, &options))
        .map_err(|e| core_err(py, e))?;
    let reached = match r.reached {
        Reached::Residual => "residual",
        Reached::Polynomial => "polynomial",
        Reached::Interpolant => "interpolant",
    };
    Ok((PyBSpline { inner: r.curve }, r.rss, r.p, reached))
}

/// The Hermite interpolant: the first `orders` derivatives at every point
/// (`derivatives` stacked order-major, `orders * n_points` rows).
#[pyfunction]
#[pyo3(signature = (points, derivatives, orders=1, parametrization="chord", parameters=None, degree=None))]
fn fit_hermite(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    derivatives: PyReadonlyArray2<'_, f64>,
    orders: usize,
    parametrization: &str,
    parameters: Option<PyReadonlyArray1<'_, f64>>,
    degree: Option<usize>,
) -> PyResult<PyBSpline> {
    let (q, dim) = crate::fit::data(&points)?;
    let (d, _) = crate::fit::data(&derivatives)?;
    let params = crate::fit::parameters(py, parametrization, &parameters)?;
    wrap_bspline(
        py,
        py.detach(|| fit::hermite_derivatives(q, dim, d, orders, &params, degree)),
    )
}

/// `u` wrapped into `[start, end]` (scipy's `extrapolate='periodic'`).
#[pyfunction]
fn wrap_periodic<'py>(
    py: Python<'py>,
    u: PyReadonlyArray1<'_, f64>,
    start: f64,
    end: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let us = u.as_slice()?;
    let mut out = vec![0.0; us.len()];
    knotwork::wrap::periodic_into(us, start, end, &mut out).map_err(|e| core_err(py, e))?;
    Ok(array1(py, out))
}

/// Registers the analysis functions on the `_core` module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(wrap_periodic, m)?)?;
    m.add_function(wrap_pyfunction!(fit_hermite, m)?)?;
    m.add_function(wrap_pyfunction!(fit_smooth_to_residual, m)?)?;
    Ok(())
}

#[pymethods]
impl PyNurbs {
    /// The circular arc from `p0` through `p1` to `p2`.
    #[staticmethod]
    fn arc_through(
        py: Python<'_>,
        p0: PyReadonlyArray1<'_, f64>,
        p1: PyReadonlyArray1<'_, f64>,
        p2: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        let (a, b, c) = (p0.floats("p0")?, p1.floats("p1")?, p2.floats("p2")?);
        knotwork::nurbs::Nurbs::arc_through(a, b, c)
            .map(|inner| PyNurbs { inner })
            .map_err(|e| core_err(py, e))
    }
}
