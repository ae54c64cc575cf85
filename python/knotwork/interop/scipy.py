"""scipy curves to and from knotwork: ``scipy.interpolate.BSpline``, ``tck`` tuples
(``splrep``, ``splprep``), and the piecewise polynomials ``PPoly`` and ``BPoly``.

scipy's ``BSpline(t, c, k)`` is knotwork's layout: all ``n + k + 1`` knots, coefficients
``(n, ...)``, domain ``[t[k], t[n]]``; coefficients past ``n``, which scipy ignores
(``splrep`` pads ``c`` to ``len(t)``), are dropped. ``extrapolate='periodic'`` marks a
closed curve (knotwork checks that its coefficients and knot spacing wrap);
``extrapolate`` True or False is an evaluation choice, which knotwork makes per call
(``curve(u, extrapolate=True)`` continues the end pieces as scipy does). A tck carries no
such flag (``splrep(..., per=True)`` neither): :func:`from_tck` takes ``periodic``.
scipy has no rational spline: a rational NURBS curve is refused
(:class:`~knotwork.WeightError`). ``BPoly`` pieces are Bezier curves on their
intervals: :func:`to_bpoly` writes the Bezier control points as they are, and
:func:`from_bpoly` makes the B-spline whose breakpoints all have multiplicity
``k + 1`` (exact, as it stands; ``remove_knot`` or ``simplify`` then joins the pieces
that meet smoothly). ``PPoly`` goes through scipy's own change of basis
(``BPoly.from_power_basis``, ``PPoly.from_bernstein_basis``), exact up to rounding.

Examples
--------
>>> import numpy as np
>>> from scipy.interpolate import make_interp_spline
>>> from knotwork import BSpline
>>> x = np.linspace(0, 1, 7)
>>> spl = make_interp_spline(x, np.c_[np.cos(3 * x), np.sin(3 * x)], k=3)
>>> c = BSpline.from_scipy(spl)
>>> c.degree, c.dim, c.domain
(3, 2, (0.0, 1.0))
>>> u = np.linspace(0, 1, 50)
>>> bool(np.abs(c(u) - spl(u)).max() < 1e-15)
True
>>> bool(np.abs(c.to_scipy()(u) - c(u)).max() < 1e-15)
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal, Union

import numpy as np

from .._arrays import Floats, as_degree, as_vector
from ..errors import KnotError, ParameterError, ShapeError
from . import SplineParts, curve_parts, peer_module

if TYPE_CHECKING:
    from ..curves.base import Curve

__all__ = [
    "from_bpoly",
    "from_ppoly",
    "from_scipy",
    "from_tck",
    "to_bpoly",
    "to_ppoly",
    "to_scipy",
    "to_tck",
]

Extrapolate = Union[bool, Literal["periodic"], None]


def _interpolate() -> Any:
    return peer_module("scipy.interpolate", "scipy")


def _coefficients(c: Any, n: int, source: str) -> Floats:
    """The first ``n`` coefficients, ``(n,)`` or ``(n, dim)``; scipy ignores the rest."""
    array = np.asarray(c)
    if array.ndim not in (1, 2) or len(array) < n:
        raise ShapeError(
            f"{source} must have coefficients of shape (n,) or (n, dim) with n = {n}: "
            f"got {array.shape} (knotwork curves have points, not arrays of them)",
            argument="c",
            rule="peer_shape",
            value=array.shape,
        )
    return array[:n]


def from_scipy(spl: Any) -> SplineParts:
    """The parts of a ``scipy.interpolate.BSpline`` (``make_interp_spline``,
    ``make_lsq_spline``, ``make_smoothing_spline`` give one); ``extrapolate='periodic'``
    makes a closed curve.

    Parameters
    ----------
    spl : scipy.interpolate.BSpline
        Coefficients ``(n,)`` (a scalar curve) or ``(n, dim)``; those past ``n``, which
        scipy ignores, are dropped.

    Returns
    -------
    SplineParts
        ``t``, the first ``n`` coefficients and ``k``; no weights (scipy has none).

    Raises
    ------
    ShapeError
        Coefficients of more axes (rule ``peer_shape``).
    TypeError
        Another object.
    """
    si = _interpolate()
    if not isinstance(spl, si.BSpline):
        raise TypeError(f"spl must be a scipy.interpolate.BSpline, got {type(spl).__name__}")
    t, k = np.asarray(spl.t, dtype=float), int(spl.k)
    c = _coefficients(spl.c, len(t) - k - 1, "the scipy BSpline")
    return SplineParts(t, c, k, None, isinstance(spl.extrapolate, str))


def from_tck(tck: Any, *, periodic: bool = False) -> SplineParts:
    """The parts of a tck tuple: ``splrep``'s ``(t, c, k)`` (``c`` padded to ``len(t)``)
    or ``splprep``'s ``(t, [c_x, c_y, ...], k)``, a curve of that many coordinates.

    Parameters
    ----------
    tck : tuple
        ``(t, c, k)``.
    periodic : bool, optional
        Mark the curve closed: ``splrep(..., per=True)``'s tck is one (a tck has no flag).

    Returns
    -------
    SplineParts

    Raises
    ------
    ShapeError
        Not a triple (rule ``triple``), or coefficients of another shape (``peer_shape``).
    DegreeError
        ``k`` is no non-negative integer (argument ``k``).
    KnotError
        ``t`` too short for ``k`` (rule ``knot_count``).
    """
    try:
        t, c, k = tck
    except (TypeError, ValueError):
        raise ShapeError(
            f"tck must be a triple (t, c, k), got {type(tck).__name__}",
            argument="tck",
            rule="triple",
            value=repr(tck)[:80],
        ) from None
    k = as_degree(k, "k")
    t = as_vector(t, "t", KnotError)
    n = len(t) - k - 1
    if n < k + 1:
        raise KnotError(
            f"the tck's t must hold at least 2 k + 2 = {2 * k + 2} knots, got {len(t)}",
            argument="t",
            rule="knot_count",
            value=len(t),
        )
    if isinstance(c, (list, tuple)) and c and np.ndim(c[0]) == 1:  # splprep's: per axis
        c = np.stack([_coefficients(as_vector(ci, "c", ShapeError), n, "the tck") for ci in c], 1)
    return SplineParts(t, _coefficients(c, n, "the tck"), k, None, periodic)


def _polynomial(curve: Curve) -> SplineParts:
    return curve_parts(curve).polynomial("the curve (scipy holds no rational spline)")


def to_scipy(curve: Curve, *, extrapolate: Extrapolate = None) -> Any:
    """The curve as a ``scipy.interpolate.BSpline``; ``extrapolate`` is ``'periodic'``
    for a closed curve and True for the others unless given.

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
        A polynomial curve (a NURBS curve with all weights equal converts).
    extrapolate : bool or 'periodic', optional

    Returns
    -------
    scipy.interpolate.BSpline

    Raises
    ------
    WeightError
        A rational curve (rule ``polynomial``: scipy holds no weights).
    ParameterError
        ``'periodic'`` for an open curve (``periodic_curve``), or another value
        (``one_of``).
    """
    if not (extrapolate is None or isinstance(extrapolate, bool) or extrapolate == "periodic"):
        # scipy's constructor would read any other value as a bool
        raise ParameterError(
            f"extrapolate must be None, True, False or 'periodic', got {extrapolate!r}",
            argument="extrapolate",
            rule="one_of",
            value=repr(extrapolate),
        )
    parts = _polynomial(curve)
    if extrapolate is None:
        extrapolate = "periodic" if parts.periodic else True
    if extrapolate == "periodic" and not parts.periodic:
        raise ParameterError(
            "extrapolate='periodic' needs a closed (periodic) curve: its coefficients "
            "and knot spacing must wrap (BSpline.closed, or periodic=True)",
            argument="extrapolate",
            rule="periodic_curve",
            value="periodic",
        )
    c = np.array(parts.control_points)  # a writeable copy: scipy's own
    return _interpolate().BSpline(np.array(parts.knots), c, parts.degree, extrapolate=extrapolate)


def to_tck(curve: Curve) -> tuple[Floats, Any, int]:
    """The curve as a tck: ``splrep``'s layout for a scalar curve (``c`` padded with
    zeros to ``len(t)``), ``splprep``'s for the others (a list of ``dim`` coefficient
    arrays). A tck has no periodic flag: a closed curve goes out as its knots and
    coefficients (``splev`` extrapolates it instead of wrapping)."""
    parts = _polynomial(curve)
    t, c = np.array(parts.knots), np.array(parts.control_points)
    if c.ndim == 1:
        return t, np.concatenate([c, np.zeros(len(t) - len(c))]), parts.degree
    return t, [c[:, j].copy() for j in range(c.shape[1])], parts.degree


def to_bpoly(curve: Curve) -> Any:
    """The curve as a ``scipy.interpolate.BPoly``: on each non-empty knot span, the
    Bezier control points of that piece (``to_beziers``) as they are."""
    pieces = curve.to_beziers() if hasattr(curve, "to_beziers") else [curve]
    _polynomial(curve)
    c = np.stack([np.asarray(b.control_points) for b in pieces], axis=1)
    x = np.asarray(getattr(curve, "breakpoints", [0.0, 1.0]), dtype=float)
    periodic = bool(getattr(curve, "periodic", False))
    return _interpolate().BPoly(c, x, extrapolate="periodic" if periodic else True)


def to_ppoly(curve: Curve) -> Any:
    """The curve as a ``scipy.interpolate.PPoly`` (scipy's ``from_bernstein_basis`` of
    :func:`to_bpoly`)."""
    return _interpolate().PPoly.from_bernstein_basis(to_bpoly(curve))


def from_bpoly(bp: Any) -> SplineParts:
    """The B-spline of a ``scipy.interpolate.BPoly``: knots the breakpoints, each
    ``k + 1`` times, control points the pieces' coefficients one after the other (the
    same function, jumps included)."""
    si = _interpolate()
    if not isinstance(bp, si.BPoly):
        raise TypeError(f"bp must be a scipy.interpolate.BPoly, got {type(bp).__name__}")
    return _pieces(bp, "the BPoly")


def from_ppoly(pp: Any) -> SplineParts:
    """The B-spline of a ``scipy.interpolate.PPoly``, through scipy's
    ``BPoly.from_power_basis`` (rounding in the change of basis only)."""
    si = _interpolate()
    if not isinstance(pp, si.PPoly):
        raise TypeError(f"pp must be a scipy.interpolate.PPoly, got {type(pp).__name__}")
    bp = si.BPoly.from_power_basis(pp, extrapolate=pp.extrapolate)
    return _pieces(bp, "the PPoly")


def _pieces(bp: Any, source: str) -> SplineParts:
    x, c = np.asarray(bp.x, dtype=float), np.asarray(bp.c)
    if c.ndim not in (2, 3):
        raise ShapeError(
            f"{source} must have coefficients of shape (k + 1, m) or (k + 1, m, dim): got "
            f"{c.shape}",
            argument="c",
            rule="peer_shape",
            value=c.shape,
        )
    if not np.all(np.diff(x) > 0):
        raise KnotError(
            f"{source} must have increasing breakpoints (x[0] < x[1] < ...): "
            f"got {x[:4].tolist()}...",
            argument="x",
            rule="increasing",
            value=tuple(float(v) for v in x[:4]),
        )
    if isinstance(bp.extrapolate, str):
        raise ParameterError(
            f"{source} extrapolates periodically: knotwork's closed curves repeat their "
            "first control points, which a piecewise polynomial does not; make it with "
            "extrapolate=True or False",
            argument="extrapolate",
            rule="peer_periodic",
            value="periodic",
        )
    p = c.shape[0] - 1
    points = np.swapaxes(c, 0, 1).reshape(c.shape[0] * c.shape[1], *c.shape[2:])
    return SplineParts(np.repeat(x, p + 1), points, p, None, False)
