//! Binding of rational curves (`knotwork::nurbs`).

use pyo3::prelude::*;

/// Adds the NURBS classes to the module.
pub(crate) fn register(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
