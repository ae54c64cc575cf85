//! Conversions between numpy arrays and the core's flat buffers, and error mapping.

use knotwork::Value;
use numpy::{
    PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::{PyAnyMethods, PyDict, PyFloat, PyInt, PyTuple};

/// Maps a core error onto the `knotwork.errors` class of its kind, with the argument,
/// the rule and the offending value as the exception's `.argument`, `.rule`, `.value`.
pub(crate) fn core_err(py: Python<'_>, e: knotwork::Error) -> PyErr {
    let value: PyResult<Py<PyAny>> = match e.value() {
        Value::Float(x) => Ok(PyFloat::new(py, x).into_any().unbind()),
        Value::Count(n) => Ok(PyInt::new(py, n).into_any().unbind()),
        Value::Pair(a, b) => PyTuple::new(py, [a, b]).map(|t| t.into_any().unbind()),
        Value::Floats(v) => PyTuple::new(py, v).map(|t| t.into_any().unbind()),
        _ => Ok(py.None()),
    };
    let value = value.unwrap_or_else(|_| py.None());
    typed_err(
        py,
        e.kind().class_name(),
        e.to_string(),
        e.argument(),
        e.rule(),
        value,
    )
}

/// An exception of class `class` of `knotwork.errors` (a `ValueError` if that module
/// cannot be imported) with `message` and the attributes `argument`, `rule`, `value`.
pub(crate) fn typed_err(
    py: Python<'_>,
    class: &str,
    message: String,
    argument: &str,
    rule: &str,
    value: Py<PyAny>,
) -> PyErr {
    let made = (|| -> PyResult<PyErr> {
        let cls = py.import("knotwork.errors")?.getattr(class)?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("argument", argument)?;
        kwargs.set_item("rule", rule)?;
        kwargs.set_item("value", value)?;
        Ok(PyErr::from_value(
            cls.call((message.clone(),), Some(&kwargs))?,
        ))
    })();
    made.unwrap_or_else(|_| pyo3::exceptions::PyValueError::new_err(message))
}

pub(crate) fn shape_err(py: Python<'_>, argument: &str) -> PyErr {
    typed_err(
        py,
        "ShapeError",
        format!("{argument} must be a C-contiguous, aligned float64 array (knotwork's Python layer makes one)"),
        argument,
        "layout",
        py.None(),
    )
}

/// The shape `(nu + 1, m, n)` of the derivatives `0 ..= nu`, checked against the size
/// limit before anything is allocated (no wrapped `nu + 1`, no abort).
pub(crate) fn derivatives_shape(
    py: Python<'_>,
    nu: usize,
    m: usize,
    n: usize,
) -> PyResult<[usize; 3]> {
    let k = nu.saturating_add(1);
    knotwork::validate::values_for("nu", nu, "the number of values", &[k, m, n])
        .map_err(|e| core_err(py, e))?;
    if k == usize::MAX {
        // Only reached when m * n == 0: no values, but a count that does not fit.
        let e = knotwork::validate::values_for("nu", nu, "the number of values", &[k, 2]);
        return Err(core_err(py, e.unwrap_err()));
    }
    Ok([k, m, n])
}

/// Borrowing a one-dimensional float array as a slice.
pub(crate) trait Floats {
    fn floats(&self, argument: &str) -> PyResult<&[f64]>;
}

impl Floats for PyReadonlyArray1<'_, f64> {
    fn floats(&self, argument: &str) -> PyResult<&[f64]> {
        self.as_slice().map_err(|_| shape_err(self.py(), argument))
    }
}

/// A `(n, dim)` array as a flat row-major vector and its dimension.
pub(crate) fn points(a: &PyReadonlyArray2<'_, f64>) -> PyResult<(Vec<f64>, usize)> {
    let dim = a.shape()[1];
    let flat = a
        .as_slice()
        .map_err(|_| shape_err(a.py(), "control_points"))?;
    Ok((flat.to_vec(), dim))
}

/// The affine map `x -> matrix x + offset` of `transformed`: the matrix row-major with
/// its row count (the result's dimension), and the offset.
pub(crate) fn affine<'a>(
    matrix: &'a PyReadonlyArray2<'_, f64>,
    offset: &'a PyReadonlyArray1<'_, f64>,
) -> PyResult<(&'a [f64], usize, &'a [f64])> {
    let m = matrix
        .as_slice()
        .map_err(|_| shape_err(matrix.py(), "matrix"))?;
    Ok((m, matrix.shape()[0], offset.floats("offset")?))
}

pub(crate) fn array1(py: Python<'_>, v: Vec<f64>) -> Bound<'_, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

pub(crate) fn array2(
    py: Python<'_>,
    v: Vec<f64>,
    rows: usize,
    cols: usize,
) -> PyResult<Bound<'_, PyArray2<f64>>> {
    PyArray1::from_vec(py, v).reshape([rows, cols])
}

pub(crate) fn array3(
    py: Python<'_>,
    v: Vec<f64>,
    shape: [usize; 3],
) -> PyResult<Bound<'_, PyArray3<f64>>> {
    PyArray1::from_vec(py, v).reshape(shape)
}

/// A new numpy array of `shape`, filled by `fill` with the interpreter released.
///
/// The array comes from numpy's allocator (zeroed; large ones are backed by huge pages
/// where the system allows), so a million-point result does not take a page fault per
/// 4 KiB as a fresh Rust `Vec` would, and it is handed to Python without a copy.
pub(crate) fn computed<'py, D, S>(
    py: Python<'py>,
    shape: S,
    fill: impl FnOnce(&mut [f64]) -> knotwork::Result<()> + Send,
) -> PyResult<Bound<'py, numpy::PyArray<f64, D>>>
where
    D: numpy::ndarray::Dimension,
    S: numpy::ndarray::IntoDimension<Dim = D>,
{
    let out = numpy::PyArray::<f64, D>::zeros(py, shape, false);
    fill_into(py, &mut out.readwrite(), fill)?;
    Ok(out)
}

/// Runs `fill` on the caller's buffer `out` (C-contiguous, its shape checked by the
/// Python layer) with the GIL released.
pub(crate) fn fill_into<D: numpy::ndarray::Dimension>(
    py: Python<'_>,
    out: &mut numpy::PyReadwriteArray<'_, f64, D>,
    fill: impl FnOnce(&mut [f64]) -> knotwork::Result<()> + Send,
) -> PyResult<()> {
    let buffer = out.as_slice_mut().map_err(|_| shape_err(py, "out"))?;
    py.detach(|| fill(buffer)).map_err(|e| core_err(py, e))
}

/// [`fill_into`] for a method of the parameters `u`: runs `fill(u, out)` once `u` is
/// read as floats.
pub(crate) fn fill_at<D: numpy::ndarray::Dimension>(
    py: Python<'_>,
    u: &numpy::PyReadonlyArray1<'_, f64>,
    out: &mut numpy::PyReadwriteArray<'_, f64, D>,
    fill: impl FnOnce(&[f64], &mut [f64]) -> knotwork::Result<()> + Send,
) -> PyResult<()> {
    let us = u.floats("u")?;
    fill_into(py, out, |o| fill(us, o))
}
