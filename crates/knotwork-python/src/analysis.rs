//! Binding of the core's analysis on splines: antiderivatives and integrals (more
//! follow: roots, automatic-knot smoothing). The Python layer (`knotwork.curves.
//! _analysis`) checks the arguments and resolves the string options; here the core
//! runs and its result becomes numpy.

use crate::convert::{array1, core_err, typed_err};
use crate::{wrap_bspline, PyBSpline};
use knotwork::bspline::Extrapolate;
use numpy::PyArray1;
use pyo3::prelude::*;

/// `"no"`, `"yes"` or `"periodic"` as the core's [`Extrapolate`].
fn extrapolation(py: Python<'_>, name: &str) -> PyResult<Extrapolate> {
    match name {
        "no" => Ok(Extrapolate::No),
        "yes" => Ok(Extrapolate::Yes),
        "periodic" => Ok(Extrapolate::Periodic),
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
    /// The `order`-th antiderivative (de Boor's knot-difference sum).
    fn antiderivative(&self, py: Python<'_>, order: usize) -> PyResult<Self> {
        wrap_bspline(py, self.inner.antiderivative(order))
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
}
