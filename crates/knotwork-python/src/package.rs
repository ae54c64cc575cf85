//! What the Python package needs of the binding beyond the curve classes: its version
//! (the one source: the workspace's `version` in Cargo.toml, which maturin also writes
//! into the wheel's metadata), and the convex hull of any 2-D points, by the core's
//! `geometry::convex_hull_2d` (Andrew's monotone chain), so that Python draws and checks
//! hulls of point sets that are no curve's control polygon without a hull of its own.

use numpy::{PyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::convert::{shape_err, typed_err};

/// Indices of the convex hull of `points` `(n, 2)`, counter-clockwise from the smallest
/// `(x, y)`; points on an edge are not vertices, of equal points the first is kept.
#[pyfunction]
fn convex_hull_2d<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<i64>>> {
    let dim = points.shape()[1];
    if dim != 2 {
        let message = format!("points must be (n, 2) for a plane hull, got dimension {dim}");
        return Err(typed_err(
            py,
            "ShapeError",
            message,
            "points",
            "dimension",
            py.None(),
        ));
    }
    let flat = points.as_slice().map_err(|_| shape_err(py, "points"))?;
    let hull = py.detach(|| knotwork::geometry::convex_hull_2d(flat));
    Ok(PyArray1::from_vec(
        py,
        hull.into_iter().map(|i| i as i64).collect(),
    ))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(convex_hull_2d, m)?)
}
