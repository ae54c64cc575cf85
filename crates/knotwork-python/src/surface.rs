//! Binding of tensor-product surfaces (`knotwork::surface`): the control net in as a
//! `(n_u, n_v, dim)` array, values out as flat arrays that the Python layer shapes.

use crate::convert::{computed, core_err, fill_into, shape_err, Floats};
use crate::PyKnotVector;
use knotwork::surface::{check_order, Direction, Net, Surface};
use numpy::{
    PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyReadonlyArray3, PyReadwriteArray1, PyUntypedArrayMethods,
};
use pyo3::prelude::*;

/// A B-spline or NURBS surface (see `knotwork.BSplineSurface`, `knotwork.NURBSSurface`).
#[pyclass(frozen, module = "knotwork._core", name = "SurfaceCore")]
pub(crate) struct PySurface {
    pub(crate) inner: Surface,
}

fn wrap(py: Python<'_>, r: knotwork::Result<Surface>) -> PyResult<PySurface> {
    r.map(|inner| PySurface { inner })
        .map_err(|e| core_err(py, e))
}

/// The net's values and shape.
fn net(py: Python<'_>, a: &PyReadonlyArray3<'_, f64>) -> PyResult<Net> {
    let s = a.shape();
    let flat = a.as_slice().map_err(|_| shape_err(py, "control_net"))?;
    Net::new(flat.to_vec(), s[0], s[1], s[2]).map_err(|e| core_err(py, e))
}

/// The size of `(points, order + 1, order + 1, dim)`, checked before allocating.
fn values_len(py: Python<'_>, s: &Surface, points: usize, order: usize) -> PyResult<usize> {
    check_order(order).map_err(|e| core_err(py, e))?;
    let k = order + 1;
    knotwork::validate::values_for(
        "u",
        points,
        "the number of values",
        &[points, k, k, s.dim()],
    )
    .map_err(|e| core_err(py, e))
}

fn direction(py: Python<'_>, name: &str) -> PyResult<Direction> {
    match name {
        "u" => Ok(Direction::U),
        "v" => Ok(Direction::V),
        _ => Err(crate::convert::typed_err(
            py,
            "ParameterError",
            format!("direction must be \"u\" or \"v\", got {name:?}"),
            "direction",
            "direction",
            name.into_pyobject(py)?.into_any().unbind(),
        )),
    }
}

#[pymethods]
impl PySurface {
    #[new]
    // The Python constructor's arguments, each a plain value.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (knots_u, knots_v, control_net, degree_u, degree_v, weights=None, periodic=(false, false)))]
    fn new(
        py: Python<'_>,
        knots_u: &PyKnotVector,
        knots_v: &PyKnotVector,
        control_net: PyReadonlyArray3<'_, f64>,
        degree_u: usize,
        degree_v: usize,
        weights: Option<PyReadonlyArray2<'_, f64>>,
        periodic: (bool, bool),
    ) -> PyResult<Self> {
        let net = net(py, &control_net)?;
        let (ku, kv) = (knots_u.inner.clone(), knots_v.inner.clone());
        let mut r = match weights {
            Some(w) => {
                let w = w.as_slice().map_err(|_| shape_err(py, "weights"))?.to_vec();
                Surface::rational(ku, kv, net, w, degree_u, degree_v)
            }
            None => Surface::new(ku, kv, net, degree_u, degree_v),
        };
        for (closed, d) in [(periodic.0, Direction::U), (periodic.1, Direction::V)] {
            if closed {
                r = r.and_then(|s| s.closed_in(d));
            }
        }
        wrap(py, r)
    }

    #[getter]
    fn control_net<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let (n_u, n_v, d) = self.inner.net().shape();
        PyArray1::from_vec(py, self.inner.net().values().to_vec()).reshape([n_u, n_v, d])
    }

    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        let (n_u, n_v, _) = self.inner.net().shape();
        self.inner
            .weights()
            .map(|w| PyArray1::from_vec(py, w.to_vec()).reshape([n_u, n_v]))
            .transpose()
    }

    fn knots(&self, py: Python<'_>, direction: &str) -> PyResult<PyKnotVector> {
        Ok(PyKnotVector {
            inner: self.inner.knots(self::direction(py, direction)?).clone(),
        })
    }

    fn degree(&self, py: Python<'_>, direction: &str) -> PyResult<usize> {
        Ok(self.inner.degree(self::direction(py, direction)?))
    }

    fn domain(&self, py: Python<'_>, direction: &str) -> PyResult<(f64, f64)> {
        Ok(self.inner.domain(self::direction(py, direction)?))
    }

    fn periodic(&self, py: Python<'_>, direction: &str) -> PyResult<bool> {
        Ok(self.inner.is_periodic(self::direction(py, direction)?))
    }

    #[getter]
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// The surface with u and v exchanged.
    fn transposed(&self) -> Self {
        PySurface {
            inner: self.inner.transposed(),
        }
    }

    /// Derivatives `k, l <= nu` on the grid `u x v`, flat
    /// `(len(u), len(v), nu + 1, nu + 1, dim)`.
    fn grid<'py>(
        &self,
        py: Python<'py>,
        u: PyReadonlyArray1<'_, f64>,
        v: PyReadonlyArray1<'_, f64>,
        nu: usize,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (us, vs) = (u.floats("u")?, v.floats("v")?);
        let s = &self.inner;
        let n = values_len(py, s, us.len().saturating_mul(vs.len()), nu)?;
        computed(py, [n], |out| s.derivatives_grid_into(us, vs, nu, out))
    }

    /// [`Self::grid`] into the caller's flat buffer.
    fn grid_into(
        &self,
        py: Python<'_>,
        u: PyReadonlyArray1<'_, f64>,
        v: PyReadonlyArray1<'_, f64>,
        nu: usize,
        mut out: PyReadwriteArray1<'_, f64>,
    ) -> PyResult<()> {
        let (us, vs) = (u.floats("u")?, v.floats("v")?);
        let s = &self.inner;
        fill_into(py, &mut out, |o| s.derivatives_grid_into(us, vs, nu, o))
    }

    /// Derivatives `k, l <= nu` at the pairs `uv` (flat `u0, v0, u1, v1, ...`), flat
    /// `(m, nu + 1, nu + 1, dim)`.
    fn pairs<'py>(
        &self,
        py: Python<'py>,
        uv: PyReadonlyArray1<'_, f64>,
        nu: usize,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let pairs = uv.floats("uv")?;
        let s = &self.inner;
        let n = values_len(py, s, pairs.len() / 2, nu)?;
        computed(py, [n], |out| s.derivatives_at_into(pairs, nu, out))
    }

    /// [`Self::pairs`] into the caller's flat buffer.
    fn pairs_into(
        &self,
        py: Python<'_>,
        uv: PyReadonlyArray1<'_, f64>,
        nu: usize,
        mut out: PyReadwriteArray1<'_, f64>,
    ) -> PyResult<()> {
        let pairs = uv.floats("uv")?;
        let s = &self.inner;
        fill_into(py, &mut out, |o| s.derivatives_at_into(pairs, nu, o))
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySurface>()?;
    m.add("MAX_SURFACE_ORDER", knotwork::surface::MAX_ORDER)?;
    Ok(())
}
