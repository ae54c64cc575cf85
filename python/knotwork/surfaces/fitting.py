"""Surfaces through, or near, a grid of points: :func:`interpolate_grid` (The NURBS
Book, A9.4) and :func:`fit_grid` (least squares, sec. 9.4.3's tensor-product
approach).

Both work direction by direction with the curve fitting of :mod:`knotwork.fit`: the
grid's rows along u, all side by side, are the points of one curve of dimension
``n_v * dim`` (so every column gets the same parameters and knots), then the control
points found are fitted along v the same way. The parameters of a direction are the
curves' (``"chord"``, ``"centripetal"``, ``"uniform"``; eq. (9.18)'s average over the
rows or columns, a column whose points all coincide left out), the knots are the
curves' defaults for those parameters.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats, as_float_array, shape_error
from ..errors import ParameterError
from ..fit import fit, interpolate, parameters
from .bspline import BSplineSurface

__all__ = ["fit_grid", "grid_parameters", "interpolate_grid"]

Parametrization = Literal["chord", "centripetal", "uniform"]


def _grid(points: ArrayLike) -> Floats:
    q = as_float_array(points, "points", ParameterError)
    if q.ndim != 3 or q.shape[0] < 2 or q.shape[1] < 2 or q.shape[2] < 1:
        raise shape_error("points", "a grid (n_u >= 2, n_v >= 2, dim)", q.shape)
    if not np.all(np.isfinite(q)):
        index = int(np.argmax(~np.isfinite(q).reshape(-1)))
        raise ParameterError(
            f"points must be finite: points.flat[{index}] = {q.reshape(-1)[index]}",
            argument="points",
            rule="finite",
            value=float(q.reshape(-1)[index]),
        )
    return q


def grid_parameters(
    points: ArrayLike, parametrization: Parametrization = "chord"
) -> tuple[Floats, Floats]:
    """The parameters ``(u_k, v_l)`` of a grid ``(n_u, n_v, dim)``: each direction's
    curve parameters of every row (or column), averaged (The NURBS Book, eq. (9.18));
    rows whose points all coincide (a pole) are left out of the average.

    Examples
    --------
    >>> from knotwork.surfaces.fitting import grid_parameters
    >>> u, v = grid_parameters([[[0, 0], [0, 1]], [[1, 0], [1, 1]], [[3, 0], [3, 1]]])
    >>> u.tolist(), v.tolist()
    ([0.0, 0.3333333333333333, 1.0], [0.0, 1.0])
    """
    q = _grid(points)
    return _averaged(q, parametrization), _averaged(q.transpose(1, 0, 2), parametrization)


def _averaged(q: Floats, parametrization: Parametrization) -> Floats:
    """The average over the columns ``q[:, j]`` of their curve parameters."""
    rows = []
    for j in range(q.shape[1]):
        column = q[:, j]
        if np.all(column == column[0]):
            continue  # a pole: every parameter would be 0/0
        rows.append(parameters(column, parametrization))
    if not rows:
        raise ParameterError(
            "points must not coincide along a whole direction: every row of the grid "
            "collapses to a point",
            argument="points",
            rule="not_coincident",
        )
    u: Floats = np.mean(rows, axis=0)
    u[0], u[-1] = 0.0, 1.0
    return u


def interpolate_grid(
    points: ArrayLike,
    degree_u: int = 3,
    degree_v: int = 3,
    *,
    parametrization: Parametrization = "chord",
) -> BSplineSurface:
    """The B-spline surface through every point of a grid: ``S(u_k, v_l) = Q_kl``
    (The NURBS Book, A9.4), on ``[0, 1]^2``.

    Parameters
    ----------
    points : array_like, shape (n_u, n_v, dim)
    degree_u, degree_v : int
        At most ``n_u - 1`` and ``n_v - 1``.
    parametrization : {"chord", "centripetal", "uniform"}
        Each direction's parameters, averaged over the rows (:func:`grid_parameters`).

    Examples
    --------
    >>> import numpy as np
    >>> from knotwork.surfaces import grid_parameters, interpolate_grid
    >>> x, y = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 2, 6), indexing="ij")
    >>> q = np.stack([x, y, np.sin(x) * y], axis=-1)
    >>> s = interpolate_grid(q, 3, 3)
    >>> u, v = grid_parameters(q)
    >>> s.shape, bool(np.allclose(s(u, v), q, rtol=0, atol=1e-14))
    ((5, 6), True)
    """
    q = _grid(points)
    u, v = grid_parameters(q, parametrization)
    n_u, n_v, dim = q.shape
    along_u = interpolate(q.reshape(n_u, n_v * dim), degree_u, parametrization=u, knots="average")
    rows = np.asarray(along_u.control_points).reshape(n_u, n_v, dim).transpose(1, 0, 2)
    along_v = interpolate(
        rows.reshape(n_v, n_u * dim), degree_v, parametrization=v, knots="average"
    )
    net = np.asarray(along_v.control_points).reshape(n_v, n_u, dim).transpose(1, 0, 2)
    return BSplineSurface(
        along_u.knots, along_v.knots, np.ascontiguousarray(net), degree_u, degree_v
    )


def fit_grid(
    points: ArrayLike,
    n_control_u: int,
    n_control_v: int,
    degree_u: int = 3,
    degree_v: int = 3,
    *,
    parametrization: Parametrization = "chord",
    fix_ends: bool = False,
) -> BSplineSurface:
    """The least-squares B-spline surface with ``(n_control_u, n_control_v)`` control
    points to a grid, on ``[0, 1]^2``.

    With ``fix_ends=False`` it minimises ``sum_kl |Q_kl - S(u_k, v_l)|^2`` exactly: on a
    grid the design matrix is the Kronecker product of the two directions' (The NURBS
    Book, sec. 9.4.3), so the least squares of the rows followed by that of the columns
    is the whole problem's solution. ``fix_ends=True`` keeps each direction's first and
    last points, as the curves' :func:`knotwork.fit.fit` does (the four corners are
    then interpolated).

    Examples
    --------
    >>> import numpy as np
    >>> from knotwork.surfaces import fit_grid
    >>> x, y = np.meshgrid(np.linspace(0, 1, 20), np.linspace(0, 1, 15), indexing="ij")
    >>> q = np.stack([x, y, np.exp(x * y)], axis=-1)
    >>> s = fit_grid(q, 6, 5)
    >>> s.shape, s.degree
    ((6, 5), (3, 3))
    """
    q = _grid(points)
    u, v = grid_parameters(q, parametrization)
    n_u, n_v, dim = q.shape
    along_u = fit(
        q.reshape(n_u, n_v * dim), n_control_u, degree_u, parametrization=u, fix_ends=fix_ends
    )
    m_u = along_u.n_control
    rows = np.asarray(along_u.control_points).reshape(m_u, n_v, dim).transpose(1, 0, 2)
    along_v = fit(
        rows.reshape(n_v, m_u * dim), n_control_v, degree_v, parametrization=v, fix_ends=fix_ends
    )
    net = np.asarray(along_v.control_points).reshape(along_v.n_control, m_u, dim).transpose(1, 0, 2)
    return BSplineSurface(
        along_u.knots, along_v.knots, np.ascontiguousarray(net), degree_u, degree_v
    )
