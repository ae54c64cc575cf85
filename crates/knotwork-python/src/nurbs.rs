//! Binding of rational curves (`knotwork::nurbs`).

use crate::convert::{array1, array2, computed, core_err, derivatives_shape, points, Floats};
use crate::{wrap_bspline, PyBSpline, PyKnotVector};
use knotwork::nurbs::{Nurbs, RationalBezier};
use knotwork::{Error, ErrorKind, Weights};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

/// A NURBS curve (see `knotwork.NURBS`).
#[pyclass(frozen, module = "knotwork._core", name = "NURBSCore")]
pub(crate) struct PyNurbs {
    pub(crate) inner: Nurbs,
}

crate::buffers::shared_methods!(PyNurbs, derivatives);
crate::ops::shared_ops!(PyNurbs, spline);

fn wrap(py: Python<'_>, r: knotwork::Result<Nurbs>) -> PyResult<PyNurbs> {
    r.map(|inner| PyNurbs { inner })
        .map_err(|e| core_err(py, e))
}

/// The first two coordinate axes of dimension `d`, scaled to unit length.
fn default_plane(py: Python<'_>, d: usize) -> PyResult<(Vec<f64>, Vec<f64>)> {
    if d < 2 {
        return Err(core_err(
            py,
            Error::Dimension {
                argument: "center",
                min: 2,
                got: d,
                purpose: "for a conic",
                kind: ErrorKind::Shape,
            },
        ));
    }
    let (mut x, mut y) = (vec![0.0; d], vec![0.0; d]);
    x[0] = 1.0;
    y[1] = 1.0;
    Ok((x, y))
}

type Plane<'py> = Option<(PyReadonlyArray1<'py, f64>, PyReadonlyArray1<'py, f64>)>;

fn plane_axes(py: Python<'_>, d: usize, plane: &Plane<'_>) -> PyResult<(Vec<f64>, Vec<f64>)> {
    match plane {
        Some((x, y)) => Ok((x.floats("x_axis")?.to_vec(), y.floats("y_axis")?.to_vec())),
        None => default_plane(py, d),
    }
}

#[pymethods]
impl PyNurbs {
    #[new]
    fn new(
        py: Python<'_>,
        knots: &PyKnotVector,
        control_points: PyReadonlyArray2<'_, f64>,
        weights: PyReadonlyArray1<'_, f64>,
        degree: usize,
        periodic: bool,
    ) -> PyResult<Self> {
        let (control, dim) = points(&control_points)?;
        let w = weights.floats("weights")?.to_vec();
        let kv = knots.inner.clone();
        let r = if periodic {
            Nurbs::new_periodic(kv, control, dim, w, degree)
        } else {
            Nurbs::new(kv, control, dim, w, degree)
        };
        wrap(py, r)
    }

    #[staticmethod]
    fn closed(
        py: Python<'_>,
        control_points: PyReadonlyArray2<'_, f64>,
        weights: PyReadonlyArray1<'_, f64>,
        degree: usize,
    ) -> PyResult<Self> {
        let (control, dim) = points(&control_points)?;
        let w = weights.floats("weights")?.to_vec();
        wrap(py, Nurbs::closed(control, dim, w, degree))
    }

    #[staticmethod]
    #[pyo3(signature = (bspline, weights=None))]
    fn from_bspline(
        py: Python<'_>,
        bspline: &PyBSpline,
        weights: Option<PyReadonlyArray1<'_, f64>>,
    ) -> PyResult<Self> {
        let w = match weights {
            Some(w) => Weights::Given(w.floats("weights")?.to_vec()),
            None => Weights::Ones,
        };
        wrap(py, Nurbs::from_bspline(&bspline.inner, w))
    }

    /// A circle in the plane of `plane = (x_axis, y_axis)` (perpendicular directions),
    /// or of the first two coordinate axes.
    #[staticmethod]
    #[pyo3(signature = (center, radius, plane=None))]
    fn circle(
        py: Python<'_>,
        center: PyReadonlyArray1<'_, f64>,
        radius: f64,
        plane: Plane<'_>,
    ) -> PyResult<Self> {
        let c = center.floats("center")?;
        let (x, y) = plane_axes(py, c.len(), &plane)?;
        wrap(py, Nurbs::circle_in_plane(c, radius, &x, &y))
    }

    #[staticmethod]
    #[pyo3(signature = (center, radius, start, end, plane=None))]
    fn arc(
        py: Python<'_>,
        center: PyReadonlyArray1<'_, f64>,
        radius: f64,
        start: f64,
        end: f64,
        plane: Plane<'_>,
    ) -> PyResult<Self> {
        let c = center.floats("center")?;
        let (x, y) = plane_axes(py, c.len(), &plane)?;
        wrap(py, Nurbs::arc_in_plane(c, radius, &x, &y, start, end))
    }

    /// The 2-D ellipse with semi-major axis vector `major_axis` and minor radius.
    #[staticmethod]
    fn ellipse(
        py: Python<'_>,
        center: PyReadonlyArray1<'_, f64>,
        major_axis: PyReadonlyArray1<'_, f64>,
        minor_radius: f64,
    ) -> PyResult<Self> {
        let pair = |a: &[f64], argument: &'static str| -> PyResult<[f64; 2]> {
            <[f64; 2]>::try_from(a).map_err(|_| {
                core_err(
                    py,
                    Error::DimensionNot { argument, allowed: &[2], got: a.len(), purpose: "for an ellipse with a scalar minor radius (pass the minor axis as a vector)" },
                )
            })
        };
        let c = pair(center.floats("center")?, "center")?;
        let a = pair(major_axis.floats("major_axis")?, "major_axis")?;
        wrap(py, Nurbs::ellipse(c, a, minor_radius))
    }

    #[staticmethod]
    fn ellipse_in_plane(
        py: Python<'_>,
        center: PyReadonlyArray1<'_, f64>,
        major_axis: PyReadonlyArray1<'_, f64>,
        minor_axis: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        wrap(
            py,
            Nurbs::ellipse_in_plane(
                center.floats("center")?,
                major_axis.floats("major_axis")?,
                minor_axis.floats("minor_axis")?,
            ),
        )
    }

    #[staticmethod]
    fn elliptic_arc(
        py: Python<'_>,
        center: PyReadonlyArray1<'_, f64>,
        x_axis: PyReadonlyArray1<'_, f64>,
        y_axis: PyReadonlyArray1<'_, f64>,
        start: f64,
        end: f64,
    ) -> PyResult<Self> {
        wrap(
            py,
            Nurbs::elliptic_arc(
                center.floats("center")?,
                x_axis.floats("x_axis")?,
                y_axis.floats("y_axis")?,
                start,
                end,
            ),
        )
    }

    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, self.inner.weights().to_vec())
    }

    /// The homogeneous B-spline on `(w_i P_i, w_i)`.
    fn homogeneous(&self) -> PyBSpline {
        PyBSpline {
            inner: self.inner.homogeneous().clone(),
        }
    }

    fn is_polynomial(&self) -> bool {
        self.inner.is_polynomial()
    }

    fn to_bspline(&self, py: Python<'_>) -> PyResult<PyBSpline> {
        wrap_bspline(py, self.inner.to_bspline())
    }

    /// `[(start, end, segment)]`, each segment a NURBS curve on Bezier knots `[0, 1]`.
    fn to_beziers(&self, py: Python<'_>) -> PyResult<Vec<(f64, f64, Self)>> {
        let segments = self.inner.to_beziers().map_err(|e| core_err(py, e))?;
        Ok(segments
            .into_iter()
            .map(|s| {
                (
                    s.start,
                    s.end,
                    PyNurbs {
                        inner: s.curve.to_nurbs(),
                    },
                )
            })
            .collect())
    }

    /// Joins single-segment curves (rational Bezier curves) into one NURBS curve.
    #[staticmethod]
    #[pyo3(signature = (curves, breaks, tol))]
    fn from_beziers(
        py: Python<'_>,
        curves: Vec<PyRef<'_, PyNurbs>>,
        breaks: Option<PyReadonlyArray1<'_, f64>>,
        tol: f64,
    ) -> PyResult<Self> {
        let mut beziers: Vec<RationalBezier> = Vec::with_capacity(curves.len());
        for (i, c) in curves.iter().enumerate() {
            let mut segments = c.inner.to_beziers().map_err(|e| core_err(py, e))?;
            if segments.len() != 1 {
                return Err(core_err(
                    py,
                    Error::NotOneSegment {
                        index: i,
                        segments: segments.len(),
                    },
                ));
            }
            beziers.push(segments.remove(0).curve);
        }
        let b = crate::ops::breaks_of(&breaks)?;
        wrap(py, Nurbs::from_beziers(&beziers, b, tol))
    }
}

/// Adds the NURBS classes to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyNurbs>()?;
    Ok(())
}

/// The rational constructions (`knotwork::nurbs::net`).
#[pymethods]
impl PyNurbs {
    /// `(span, u, levels, homogeneous)`: every level of the rational de Boor net at
    /// `u`, projected `(rows, dim)` and homogeneous `(rows, dim + 1)`.
    #[allow(clippy::type_complexity)]
    fn de_boor<'py>(
        &self,
        py: Python<'py>,
        u: f64,
    ) -> PyResult<(
        usize,
        f64,
        Vec<Bound<'py, PyArray2<f64>>>,
        Vec<Bound<'py, PyArray2<f64>>>,
    )> {
        let net = self.inner.de_boor(u).map_err(|e| core_err(py, e))?;
        let d = self.inner.dim();
        let levels = rows(py, net.levels, d)?;
        let homogeneous = rows(py, net.homogeneous, d + 1)?;
        Ok((net.span, net.u, levels, homogeneous))
    }

    /// The rational basis `R_{i,p}(u)`, `(len(u), n_control)`, anywhere in the knot
    /// range (its size checked before anything is allocated).
    fn rational_basis<'py>(
        &self,
        py: Python<'py>,
        u: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let us = u.floats("u")?;
        let c = &self.inner;
        let [_, m, n] = derivatives_shape(py, 0, us.len(), c.n_control())?;
        computed(py, [m, n], |out| c.rational_basis_into(us, out))
    }
}

/// Flat levels of `width` values per point as `(rows, width)` arrays.
fn rows(
    py: Python<'_>,
    levels: Vec<Vec<f64>>,
    width: usize,
) -> PyResult<Vec<Bound<'_, PyArray2<f64>>>> {
    levels
        .into_iter()
        .map(|l| {
            let n = l.len() / width;
            array2(py, l, n, width)
        })
        .collect()
}
