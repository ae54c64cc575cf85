//! Test-only access to the kernel switch of the core (`knotwork::force`): the tests
//! force each evaluation kernel in turn, and the portable lanes, on any machine.
//! Private (`knotwork._core._force_kernel`), not part of the public API.

use knotwork::force::{self, Kernel};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Forces `kernel` ("auto", "power", "bernstein" or "deboor") and, with `portable`,
/// the lane kernels without AVX2, for every curve from now on.
#[pyfunction]
#[pyo3(signature = (kernel, portable = false))]
fn _force_kernel(kernel: &str, portable: bool) -> PyResult<()> {
    let k = Kernel::from_name(kernel).ok_or_else(|| {
        PyValueError::new_err(format!(
            "kernel must be one of 'auto', 'power', 'bernstein', 'deboor', got {kernel:?}"
        ))
    })?;
    force::set(k, portable);
    Ok(())
}

/// The kernel forced now and whether the portable lanes are: `(name, portable)`.
#[pyfunction]
fn _forced_kernel() -> (&'static str, bool) {
    (force::kernel().name(), force::portable())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_force_kernel, m)?)?;
    m.add_function(wrap_pyfunction!(_forced_kernel, m)?)?;
    Ok(())
}
