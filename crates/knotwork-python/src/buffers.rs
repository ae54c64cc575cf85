//! The methods that the three curve classes share, written once here and stamped onto
//! each class (the crate enables pyo3's `multiple-pymethods`, so a class may have several
//! `#[pymethods]` blocks): the `control_points`, `degree` and `dim` getters, evaluation
//! into a new array or into the caller's numpy buffer (`out=` in Python) and, for the
//! classes that have them, derivatives up to the `nu`-th.

/// Up to this many control points a one-point evaluation keeps the GIL: it takes less
/// than releasing and taking it back would (a cubic span is a few nanoseconds; a Bezier
/// curve's de Casteljau is quadratic in its degree).
pub(crate) const KEEP_GIL_UP_TO: usize = 64;

/// The shared methods on `$class`, whose `inner` curve has `control_points()`,
/// `n_control()`, `dim()`, `degree()` and `evaluate_into(&[f64], &mut [f64], bool)`;
/// with `derivatives`, also `derivatives(u, nu, extrapolate)` and
/// `derivatives_into(u, nu, out, extrapolate)` from its `derivatives_into`.
/// The GIL is released while the core computes.
macro_rules! shared_methods {
    ($class:ty) => {
        #[::pyo3::pymethods]
        impl $class {
            #[getter]
            fn control_points<'py>(
                &self,
                py: ::pyo3::Python<'py>,
            ) -> ::pyo3::PyResult<::pyo3::Bound<'py, ::numpy::PyArray2<f64>>> {
                let c = &self.inner;
                $crate::convert::array2(py, c.control_points().to_vec(), c.n_control(), c.dim())
            }

            #[getter]
            fn degree(&self) -> usize {
                self.inner.degree()
            }

            #[getter]
            fn dim(&self) -> usize {
                self.inner.dim()
            }

            /// The point at one parameter, `(dim,)`: the one-point call's short route (a
            /// float in, no array to read), through the same `evaluate_into` as a batch,
            /// so the same bits and the same errors. The GIL is kept unless the curve is
            /// long enough for one point to take a while.
            fn point<'py>(
                &self,
                py: ::pyo3::Python<'py>,
                u: f64,
                extrapolate: bool,
            ) -> ::pyo3::PyResult<::pyo3::Bound<'py, ::numpy::PyArray1<f64>>> {
                let c = &self.inner;
                let mut out = vec![0.0; c.dim()];
                let fill = |out: &mut [f64]| c.evaluate_into(&[u], out, extrapolate.into());
                let done = if c.n_control() > $crate::buffers::KEEP_GIL_UP_TO {
                    py.detach(|| fill(&mut out))
                } else {
                    fill(&mut out)
                };
                done.map_err(|e| $crate::convert::core_err(py, e))?;
                Ok(::numpy::PyArray1::from_vec(py, out))
            }

            /// The points at `u`, `(len(u), dim)`.
            fn evaluate<'py>(
                &self,
                py: ::pyo3::Python<'py>,
                u: ::numpy::PyReadonlyArray1<'_, f64>,
                extrapolate: bool,
            ) -> ::pyo3::PyResult<::pyo3::Bound<'py, ::numpy::PyArray2<f64>>> {
                use $crate::convert::Floats as _;
                let us = u.floats("u")?;
                let c = &self.inner;
                $crate::convert::computed(py, [us.len(), c.dim()], |out| {
                    c.evaluate_into(us, out, extrapolate.into())
                })
            }

            /// Evaluates into the caller's `(len(u), dim)` buffer.
            fn evaluate_into(
                &self,
                py: ::pyo3::Python<'_>,
                u: ::numpy::PyReadonlyArray1<'_, f64>,
                mut out: ::numpy::PyReadwriteArray2<'_, f64>,
                extrapolate: bool,
            ) -> ::pyo3::PyResult<()> {
                let c = &self.inner;
                $crate::convert::fill_at(py, &u, &mut out, |us, o| {
                    c.evaluate_into(us, o, extrapolate.into())
                })
            }
        }
    };
    ($class:ty, derivatives) => {
        $crate::buffers::shared_methods!($class);

        #[::pyo3::pymethods]
        impl $class {
            /// Derivatives `0 ..= nu`, `(nu + 1, len(u), dim)` (its size
            /// checked before anything is allocated).
            fn derivatives<'py>(
                &self,
                py: ::pyo3::Python<'py>,
                u: ::numpy::PyReadonlyArray1<'_, f64>,
                nu: usize,
                extrapolate: bool,
            ) -> ::pyo3::PyResult<::pyo3::Bound<'py, ::numpy::PyArray3<f64>>> {
                use $crate::convert::Floats as _;
                let us = u.floats("u")?;
                let c = &self.inner;
                let shape = $crate::convert::derivatives_shape(py, nu, us.len(), c.dim())?;
                $crate::convert::computed(py, shape, |out| {
                    c.derivatives_into(us, nu, out, extrapolate.into())
                })
            }

            /// Derivatives up to the `nu`-th into the caller's `(nu + 1, len(u), dim)`
            /// buffer.
            fn derivatives_into(
                &self,
                py: ::pyo3::Python<'_>,
                u: ::numpy::PyReadonlyArray1<'_, f64>,
                nu: usize,
                mut out: ::numpy::PyReadwriteArray3<'_, f64>,
                extrapolate: bool,
            ) -> ::pyo3::PyResult<()> {
                let c = &self.inner;
                $crate::convert::fill_at(py, &u, &mut out, |us, o| {
                    c.derivatives_into(us, nu, o, extrapolate.into())
                })
            }
        }
    };
}

pub(crate) use shared_methods;
