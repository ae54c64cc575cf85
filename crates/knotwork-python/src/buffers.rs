//! The methods that write into a caller's numpy buffer (`out=` in Python), the same for
//! every curve class: written once here and stamped onto each class (the crate enables
//! pyo3's `multiple-pymethods`, so a class may have several `#[pymethods]` blocks).

/// `evaluate_into(u, out, extrapolate)` on `$class`, whose `inner` curve has
/// `evaluate_into(&[f64], &mut [f64], bool)`; with `derivatives`, also
/// `derivatives_into(u, order, out, extrapolate)` from its `derivatives_into`.
/// The GIL is released while the core writes.
macro_rules! buffer_methods {
    ($class:ty) => {
        #[::pyo3::pymethods]
        impl $class {
            /// Evaluates into the caller's `(len(u), dim)` buffer.
            fn evaluate_into(
                &self,
                py: ::pyo3::Python<'_>,
                u: ::numpy::PyReadonlyArray1<'_, f64>,
                mut out: ::numpy::PyReadwriteArray2<'_, f64>,
                extrapolate: bool,
            ) -> ::pyo3::PyResult<()> {
                use $crate::convert::Floats as _;
                let us = u.floats("u")?;
                let c = &self.inner;
                $crate::convert::fill_into(py, &mut out, |o| c.evaluate_into(us, o, extrapolate))
            }
        }
    };
    ($class:ty, derivatives) => {
        $crate::buffers::buffer_methods!($class);

        #[::pyo3::pymethods]
        impl $class {
            /// Derivatives up to `order` into the caller's `(order + 1, len(u), dim)`
            /// buffer.
            fn derivatives_into(
                &self,
                py: ::pyo3::Python<'_>,
                u: ::numpy::PyReadonlyArray1<'_, f64>,
                order: usize,
                mut out: ::numpy::PyReadwriteArray3<'_, f64>,
                extrapolate: bool,
            ) -> ::pyo3::PyResult<()> {
                use $crate::convert::Floats as _;
                let us = u.floats("u")?;
                let c = &self.inner;
                $crate::convert::fill_into(py, &mut out, |o| {
                    c.derivatives_into(us, order, o, extrapolate)
                })
            }
        }
    };
}

pub(crate) use buffer_methods;
