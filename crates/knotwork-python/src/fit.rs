//! Binding of `knotwork::fit`: interpolation, least squares, fitting to a tolerance,
//! smoothing and Bezier fits. The Python layer (`knotwork.fit`) checks shapes and
//! resolves the string options; here the arrays become slices and the core runs
//! without the GIL.

use crate::convert::{array1, core_err, shape_err, Floats};
use crate::{PyBSpline, PyBezier};
use knotwork::fit::{
    self, BezierFit, EndCondition, Interpolation, Knots, LeastSquares, Parameters, Parametrization,
    Penalty, Smoothing,
};
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// A `(n, dim)` array as a borrowed flat slice and its dimension.
pub(crate) fn data<'a>(a: &'a PyReadonlyArray2<'_, f64>) -> PyResult<(&'a [f64], usize)> {
    let dim = a.shape()[1];
    let flat = a.as_slice().map_err(|_| shape_err(a.py(), "points"))?;
    Ok((flat, dim))
}

pub(crate) fn vec1(
    a: &Option<PyReadonlyArray1<'_, f64>>,
    argument: &str,
) -> PyResult<Option<Vec<f64>>> {
    a.as_ref()
        .map(|x| x.floats(argument).map(<[f64]>::to_vec))
        .transpose()
}

/// The parameters: `"chord"`, `"centripetal"`, `"uniform"`, or `"given"` with `values`.
pub(crate) fn parameters(
    py: Python<'_>,
    method: &str,
    values: &Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<Parameters> {
    if method == "given" {
        let v = vec1(values, "parametrization")?.ok_or_else(|| shape_err(py, "parametrization"))?;
        return Ok(Parameters::Given(v));
    }
    Parametrization::from_name(method)
        .map(Parameters::Method)
        .map_err(|e| core_err(py, e))
}

/// Parameters of the points (`closed`: one more, the return to the first point).
#[pyfunction]
#[pyo3(signature = (points, parametrization, closed=false))]
fn fit_parameters<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'_, f64>,
    parametrization: &str,
    closed: bool,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (q, dim) = data(&points)?;
    let m = Parametrization::from_name(parametrization).map_err(|e| core_err(py, e))?;
    let u = if closed {
        fit::closed_parameters(q, dim, m)
    } else {
        fit::parameters(q, dim, m)
    };
    Ok(array1(py, u.map_err(|e| core_err(py, e))?))
}

/// End conditions `[(order, value), ...]` as the core's.
fn ends(list: Vec<(usize, PyReadonlyArray1<'_, f64>)>) -> PyResult<Vec<EndCondition>> {
    list.into_iter()
        .map(|(order, v)| {
            Ok(EndCondition::new(
                order,
                v.floats("end_derivatives")?.to_vec(),
            ))
        })
        .collect()
}

/// Global interpolation (A9.1 and its variants).
#[pyfunction]
#[pyo3(signature = (
    points, degree, parametrization="chord", parameters=None, knots_kind="auto", knots=None,
    start=Vec::new(), end=Vec::new(), closed=false
))]
#[allow(clippy::too_many_arguments)]
fn fit_interpolate(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    degree: usize,
    parametrization: &str,
    parameters: Option<PyReadonlyArray1<'_, f64>>,
    knots_kind: &str,
    knots: Option<PyReadonlyArray1<'_, f64>>,
    start: Vec<(usize, PyReadonlyArray1<'_, f64>)>,
    end: Vec<(usize, PyReadonlyArray1<'_, f64>)>,
    closed: bool,
) -> PyResult<PyBSpline> {
    let (q, dim) = data(&points)?;
    let knots = match knots_kind {
        "auto" => Knots::Auto,
        "average" => Knots::Average,
        "not-a-knot" => Knots::NotAKnot,
        _ => Knots::Given(vec1(&knots, "knots")?.ok_or_else(|| shape_err(py, "knots"))?),
    };
    let options = Interpolation {
        parameters: self::parameters(py, parametrization, &parameters)?,
        knots,
        start: ends(start)?,
        end: ends(end)?,
        closed,
    };
    let r = py.detach(|| fit::interpolate(q, dim, degree, &options));
    crate::wrap_bspline(py, r)
}

/// Weighted least squares with optional fixed ends and end tangents.
#[pyfunction]
#[pyo3(signature = (
    points, n_control, degree, parametrization="chord", parameters=None, weights=None,
    fix_ends=true, start_tangent=None, end_tangent=None, knots=None
))]
#[allow(clippy::too_many_arguments)]
fn fit_least_squares(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    n_control: usize,
    degree: usize,
    parametrization: &str,
    parameters: Option<PyReadonlyArray1<'_, f64>>,
    weights: Option<PyReadonlyArray1<'_, f64>>,
    fix_ends: bool,
    start_tangent: Option<PyReadonlyArray1<'_, f64>>,
    end_tangent: Option<PyReadonlyArray1<'_, f64>>,
    knots: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<PyBSpline> {
    let (q, dim) = data(&points)?;
    let options = LeastSquares {
        parameters: self::parameters(py, parametrization, &parameters)?,
        weights: vec1(&weights, "weights")?,
        fix_ends,
        start_tangent: vec1(&start_tangent, "end_tangents")?,
        end_tangent: vec1(&end_tangent, "end_tangents")?,
        knots: vec1(&knots, "knots")?,
    };
    let r = py.detach(|| fit::least_squares(q, dim, n_control, degree, &options));
    crate::wrap_bspline(py, r)
}

/// Least squares with knots added until within `tol`: `(curve, max_error)`.
#[pyfunction]
#[pyo3(signature = (points, tol, degree, parametrization="chord", parameters=None))]
fn fit_tolerance(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    tol: f64,
    degree: usize,
    parametrization: &str,
    parameters: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<(PyBSpline, f64)> {
    let (q, dim) = data(&points)?;
    let params = self::parameters(py, parametrization, &parameters)?;
    let r = py
        .detach(|| fit::fit_tolerance(q, dim, tol, degree, &params))
        .map_err(|e| core_err(py, e))?;
    Ok((PyBSpline { inner: r.curve }, r.max_error))
}

/// Penalised least squares: `(curve, lam, gcv, dof, rss)`.
#[pyfunction]
#[pyo3(signature = (
    points, degree, n_control=None, parametrization="chord", parameters=None, weights=None,
    lam=None, penalty="difference"
))]
#[allow(clippy::too_many_arguments)]
fn fit_smooth(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    degree: usize,
    n_control: Option<usize>,
    parametrization: &str,
    parameters: Option<PyReadonlyArray1<'_, f64>>,
    weights: Option<PyReadonlyArray1<'_, f64>>,
    lam: Option<f64>,
    penalty: &str,
) -> PyResult<(PyBSpline, f64, f64, f64, f64)> {
    let (q, dim) = data(&points)?;
    let penalty = match penalty {
        "second-derivative" => Penalty::SecondDerivative,
        _ => Penalty::Difference(2),
    };
    let options = Smoothing {
        parameters: self::parameters(py, parametrization, &parameters)?,
        weights: vec1(&weights, "weights")?,
        n_control,
        penalty,
        lam,
    };
    let s = py
        .detach(|| fit::smooth(q, dim, degree, &options))
        .map_err(|e| core_err(py, e))?;
    Ok((PyBSpline { inner: s.curve }, s.lam, s.gcv, s.dof, s.rss))
}

/// A least-squares Bezier curve of the given degree.
#[pyfunction]
#[pyo3(signature = (points, degree, parametrization="chord", parameters=None, weights=None, fix_ends=true))]
fn fit_bezier(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    degree: usize,
    parametrization: &str,
    parameters: Option<PyReadonlyArray1<'_, f64>>,
    weights: Option<PyReadonlyArray1<'_, f64>>,
    fix_ends: bool,
) -> PyResult<PyBezier> {
    let (q, dim) = data(&points)?;
    let options = BezierFit {
        parameters: self::parameters(py, parametrization, &parameters)?,
        weights: vec1(&weights, "weights")?,
        fix_ends,
    };
    py.detach(|| fit::fit_bezier(q, dim, degree, &options))
        .map(|inner| PyBezier { inner })
        .map_err(|e| core_err(py, e))
}

/// Registers the fitting functions on the `_core` module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(fit_parameters, m)?)?;
    m.add_function(wrap_pyfunction!(fit_interpolate, m)?)?;
    m.add_function(wrap_pyfunction!(fit_least_squares, m)?)?;
    m.add_function(wrap_pyfunction!(fit_tolerance, m)?)?;
    m.add_function(wrap_pyfunction!(fit_smooth, m)?)?;
    m.add_function(wrap_pyfunction!(fit_bezier, m)?)?;
    Ok(())
}
