"""Curves through and near data points: interpolation, least squares, smoothing.

Every function takes data points ``(n_points, dim)`` (or ``(n_points,)`` for a scalar
curve), assigns them parameters and solves a banded system in the Rust core
(``knotwork::fit``): ``O(n p^2)`` for ``n`` points of degree ``p``, without the GIL. A
singular or ill-conditioned system raises a :class:`~knotwork.CurveError` that names
the cause (duplicate parameters, the Schoenberg-Whitney condition, too few points for
the degree) with the condition estimate; it never returns a silently wrong curve.

Examples
--------
>>> import numpy as np
>>> from knotwork.fit import interpolate, parameters
>>> points = [[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]]
>>> curve = interpolate(points)
>>> bool(np.allclose(curve(parameters(points)), points, atol=1e-12))
True
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Literal, NamedTuple, TypedDict, Union, cast, overload

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._arrays import (
    Floats,
    as_count,
    as_degree,
    as_finite_scalar,
    as_flag,
    as_float_array,
    as_points,
    as_vector,
    require_shape,
)
from ..errors import DegreeError, ParameterError, ShapeError
from .base import Curve

if TYPE_CHECKING:
    # Only for the annotations: the curve modules import this one (their fitting
    # methods are these functions), so the results are made through Curve._wrap_as.
    from typing import Unpack

    from .bezier import Bezier
    from .bspline import BSpline

__all__ = [
    "ResidualFit",
    "SmoothingFit",
    "ToleranceFit",
    "fit",
    "fit_bezier",
    "fit_tolerance",
    "hermite",
    "interpolate",
    "parameters",
    "smooth",
    "smooth_to_residual",
]

ParametrizationLike = Union[Literal["chord", "centripetal", "uniform"], ArrayLike]
"""``"chord"``, ``"centripetal"``, ``"uniform"`` or one parameter per point."""

_METHODS = ("chord", "centripetal", "uniform")


# The keyword options of the smoothing functions, typed once for their two overloads
# each (one per result shape): ``**options: Unpack[...]`` checks each option by name
# and type as the implementation's own keyword-only parameters would.
class _Weighted(TypedDict, total=False):
    parametrization: ParametrizationLike
    weights: ArrayLike | None


class _Smoothed(_Weighted, total=False):
    lam: float | None
    penalty: Literal["difference", "second-derivative"]


class _ResidualSmoothed(_Weighted, total=False):
    max_knots: int | None


def _bspline(core: _core.BSplineCore, scalar: bool) -> BSpline:
    return cast("BSpline", Curve._wrap_as("BSpline", core, scalar))


class ToleranceFit(NamedTuple):
    """The result of :func:`fit_tolerance` with ``full_output=True``."""

    curve: BSpline
    """The curve."""
    max_error: float
    """The largest distance ``|C(u_k) - Q_k|`` reached, at most ``tol``."""


class SmoothingFit(NamedTuple):
    """The result of :func:`smooth` with ``full_output=True``."""

    curve: BSpline
    """The curve."""
    lam: float
    """The smoothing parameter used (given, or chosen by GCV)."""
    gcv: float
    """The generalised cross-validation score ``n RSS / (dim (n - dof)^2)``."""
    dof: float
    """The effective degrees of freedom: the trace of the hat matrix."""
    rss: float
    """The weighted residual sum of squares ``sum_k w_k |Q_k - C(u_k)|^2``."""


def _data(points: ArrayLike) -> tuple[Floats, bool]:
    """Data points as ``(n, dim)`` float64, and whether they were scalars ``(n,)``."""
    return as_points(points, "points", ParameterError)


def _parametrization(value: ParametrizationLike) -> tuple[str, Floats | None]:
    """The core's method name and, for given parameters, the array."""
    expected = '"chord", "centripetal", "uniform" or an array of parameters'
    return _named_or_given(value, "parametrization", _METHODS, expected, "method")


def _named_or_given(
    value: Any, argument: str, names: tuple[str, ...], expected: str, rule: str
) -> tuple[str, Floats | None]:
    """``(value, None)`` for one of the core's ``names``, else ``("given", the numbers)``;
    another string is a ParameterError saying what was ``expected``."""
    if isinstance(value, str):
        if value not in names:
            raise ParameterError(
                f"{argument} must be {expected}, got {value!r}",
                argument=argument,
                rule=rule,
                value=value,
            )
        return value, None
    return "given", np.ascontiguousarray(as_vector(value, argument, ParameterError))


def _check_choice(
    value: Any, names: tuple[str, ...], argument: str, expected: str, subject: str = ""
) -> None:
    """A ParameterError (rule ``"choice"``) unless ``value`` is one of ``names``: "``subject``
    (the argument by default) must be ``expected``, got ``value``"."""
    if value not in names:
        raise ParameterError(
            f"{subject or argument} must be {expected}, got {value!r}",
            argument=argument,
            rule="choice",
            value=repr(value),
        )


def _vector(value: ArrayLike, dim: int, scalar: bool, argument: str) -> Floats:
    """One derivative vector of dimension ``dim`` (a number for a scalar curve)."""
    v = as_float_array(value, argument, ParameterError)
    want = 0 if scalar else 1
    if v.ndim != want or (not scalar and v.shape[0] != dim):
        shape = "a number" if scalar else f"shape ({dim},)"
        raise ShapeError(
            f"{argument} must be {shape} like the points, got shape {v.shape}",
            argument=argument,
            rule="shape",
            value=v.shape,
        )
    return np.ascontiguousarray(v.reshape(dim))


def _pair(value: Any, argument: str) -> tuple[Any, Any]:
    """``(start, end)``."""
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise ParameterError(
            f"{argument} must be a pair (start, end), got {value!r}",
            argument=argument,
            rule="pair",
            value=repr(value),
        )
    return value[0], value[1]


def _end_conditions(value: Any, dim: int, scalar: bool) -> tuple[list[Any], list[Any]]:
    """``(start, end)`` derivatives as the core's ``[(order, value), ...]`` lists."""
    out: list[list[Any]] = []
    for side in _pair(value, "end_derivatives"):
        if side is None:
            out.append([])
            continue
        d = as_float_array(side, "end_derivatives", ParameterError)
        single = d.ndim == (0 if scalar else 1)
        if single:
            out.append([(1, _vector(d, dim, scalar, "end_derivatives"))])
            continue
        if d.ndim != (1 if scalar else 2) or (not scalar and d.shape[1] != dim):
            raise ShapeError(
                "end_derivatives must give each end as None, the first derivative "
                f"{'(a number)' if scalar else f'({dim},)'} or the derivatives of orders 1..k "
                f"{'(k,)' if scalar else f'(k, {dim})'}, got shape {d.shape}",
                argument="end_derivatives",
                rule="shape",
                value=d.shape,
            )
        rows = d.reshape(-1, dim)
        out.append([(k + 1, np.ascontiguousarray(rows[k])) for k in range(len(rows))])
    return out[0], out[1]


def parameters(
    points: ArrayLike,
    parametrization: Literal["chord", "centripetal", "uniform"] = "chord",
    *,
    closed: bool = False,
) -> Floats:
    """The parameters ``0 = u_0 <= ... <= u_m = 1`` that the fits assign to ``points``.

    The NURBS Book, section 9.2.1: ``"uniform"`` (eq. 9.3), ``"chord"`` length
    (eqs. 9.4-9.5, the default) or ``"centripetal"`` (eq. 9.6, better at sharp turns).
    With ``closed=True`` one more value, ``1``, where the closed curve returns to the
    first point (the closing chord counts).

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
    parametrization : {"chord", "centripetal", "uniform"}
    closed : bool

    Returns
    -------
    ndarray, shape (n_points,) or (n_points + 1,)

    Examples
    --------
    >>> parameters([[0, 0], [3, 4], [3, 5]]).tolist()
    [0.0, 0.8333333333333334, 1.0]
    >>> parameters([[0, 0], [1, 0], [1, 1], [0, 1]], closed=True).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    """
    q, _ = _data(points)
    method, u = _parametrization(parametrization)
    if u is not None:
        raise ParameterError(
            'parametrization must be "chord", "centripetal" or "uniform" here',
            argument="parametrization",
            rule="method",
        )
    return _core.fit_parameters(q, method, as_flag(closed, "closed"))


def interpolate(
    points: ArrayLike,
    degree: int = 3,
    *,
    parametrization: ParametrizationLike = "chord",
    knots: Literal["average", "not-a-knot"] | ArrayLike | None = None,
    end_derivatives: tuple[ArrayLike | None, ArrayLike | None] | None = None,
    bc_type: BcType | tuple[BcEnd, BcEnd] | None = None,
    closed: bool = False,
) -> BSpline:
    """The B-spline of degree ``degree`` through every point: ``C(u_k) = Q_k``.

    The NURBS Book's A9.1 with a banded LU solve: parameters ``u_k``, knots, then the
    collocation system ``sum_j N_{j,p}(u_k) P_j = Q_k`` (plus the end-derivative rows).
    The curve is clamped on ``[u_0, u_m]`` (``[0, 1]`` for computed parameters).

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
        The data. Consecutive equal points are an error with ``"chord"`` and
        ``"centripetal"`` parameters (they would get the same parameter).
    degree : int
        Any degree ``>= 0``; ``n_points + n_end_derivatives >= degree + 1`` for an open
        curve; a closed one takes any degree on two or more points.
    parametrization : {"chord", "centripetal", "uniform"} or array_like
        How parameters are assigned, or the parameters themselves (strictly
        increasing; for a closed curve one more, where it returns to the first point).
    knots : None, "average", "not-a-knot" or array_like
        ``None``: averaging (eq. 9.8), except that the classic spline with knots at the
        data is used when the end conditions number ``degree - 1``, split evenly
        between the ends (the complete cubic of A9.2; scipy's knots). Degree 0: the
        knots at the midpoints between parameters (the nearest-neighbour interpolant).
        ``"average"``: eq. 9.8 always (with end derivatives over the parameters with
        each end repeated once per derivative, section 9.2.2). ``"not-a-knot"``: de
        Boor's not-a-knot knots (scipy's default). An array: these knots, which must
        satisfy the Schoenberg-Whitney condition for the parameters.
    end_derivatives : (start, end), optional
        Each ``None``, the first derivative ``(dim,)`` (a number for a scalar curve), or
        the derivatives of orders ``1 .. k`` as ``(k, dim)`` (``(k,)``), with respect to
        the curve's parameter. With automatic knots at most ``degree - 1`` per end.
    bc_type : {"natural", "clamped"} or (start, end), optional
        A name for both ends (cubics): zero second derivatives (``"natural"``) or zero
        first derivatives (``"clamped"``), as in scipy. Or one condition per end, as
        scipy's ``make_interp_spline`` takes them, for any degree: each ``None``,
        ``"natural"``, ``"clamped"`` or a list of ``(order, value)`` pairs (``value`` a
        number for a scalar curve, else ``(dim,)``), e.g. ``("natural", [(1, 0.0)])``.
        When the conditions number ``degree - 1`` in all, split evenly between the
        ends (at most one more at one of them), the knots are at the data (scipy's
        choice), so the curve is scipy's; otherwise the averaged knots.
    closed : bool
        A closed (periodic) curve through the points and back to the first, ``C^(p-1)``
        everywhere; its knots follow the cyclic parameters, so a cyclic shift of the
        points gives the same curve, shifted in parameter. Pass each point once.

    Returns
    -------
    BSpline

    Raises
    ------
    DegreeError
        Too few points for the degree.
    KnotError
        Knots that violate the Schoenberg-Whitney condition.
    ParameterError
        Non-finite data, duplicate parameters, an ill-conditioned system (with its
        condition estimate).

    Examples
    --------
    >>> import numpy as np
    >>> q = np.array([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], dtype=float)
    >>> c = interpolate(q, 3)
    >>> bool(np.allclose(c(parameters(q)), q, atol=1e-12))
    True
    >>> c.knots.round(4).tolist()
    [0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0]
    >>> nat = interpolate(q, bc_type="natural")
    >>> bool(abs(nat.derivatives(0.0, 2)[2]).max() < 1e-10)
    True
    >>> ring = interpolate([[1, 0], [0, 1], [-1, 0], [0, -1]], closed=True)
    >>> ring.periodic, bool(np.allclose(ring(0.25), [0, 1]))
    (True, True)
    """
    q, scalar = _data(points)
    p = as_degree(degree)
    dim = q.shape[1]
    method, u = _parametrization(parametrization)
    kind, t = _knots(knots)
    start: list[Any] = []
    end: list[Any] = []
    if bc_type is not None and end_derivatives is not None:
        raise ParameterError(
            "pass either bc_type or end_derivatives, not both",
            argument="bc_type",
            rule="exclusive",
        )
    if isinstance(bc_type, (tuple, list)):
        start, end = (_bc_end(side, dim, scalar) for side in _pair(bc_type, "bc_type"))
    elif bc_type is not None:
        _check_choice(bc_type, ("natural", "clamped"), "bc_type", '"natural", "clamped" or None')
        if p != 3:
            raise DegreeError(
                f"bc_type={bc_type!r} is for cubics (degree 3), got degree {p}; pass "
                "end_derivatives or one condition per end, bc_type=(start, end)",
                argument="bc_type",
                rule="cubic",
                value=p,
            )
        order = 2 if bc_type == "natural" else 1
        start = [(order, np.zeros(dim))]
        end = [(order, np.zeros(dim))]
    elif end_derivatives is not None:
        start, end = _end_conditions(end_derivatives, dim, scalar)
    core = _core.fit_interpolate(q, p, method, u, kind, t, start, end, as_flag(closed, "closed"))
    return _bspline(core, scalar)


#: A name for the end conditions of both ends of a cubic interpolant.
BcType = Literal["natural", "clamped"]
#: One end's conditions: a name, ``None`` or ``[(order, value), ...]``.
BcEnd = Union[Literal["natural", "clamped"], Sequence[tuple[int, ArrayLike]], None]


def _bc_end(side: Any, dim: int, scalar: bool) -> list[Any]:
    """One end of a ``bc_type`` pair as the core's ``[(order, value), ...]``."""
    if side is None:
        return []
    if isinstance(side, str):
        expected = '"natural", "clamped", None or a list of (order, value) pairs'
        _check_choice(side, ("natural", "clamped"), "bc_type", expected, "each end of bc_type")
        return [(2 if side == "natural" else 1, np.zeros(dim))]
    out = []
    for item in side:
        order, value = _pair(item, "bc_type")
        out.append((as_count(order, "bc_type"), _vector(value, dim, scalar, "bc_type")))
    return out


def _knots(value: Any) -> tuple[str, Floats | None]:
    if value is None:
        return "auto", None
    expected = 'None, "average", "not-a-knot" or an array'
    return _named_or_given(value, "knots", ("average", "not-a-knot"), expected, "choice")


def _weights(value: ArrayLike | None) -> Floats | None:
    if value is None:
        return None
    w = as_vector(value, "weights", ParameterError)
    return np.ascontiguousarray(w)


def fit(
    points: ArrayLike,
    n_control: int,
    degree: int = 3,
    *,
    parametrization: ParametrizationLike = "chord",
    weights: ArrayLike | None = None,
    fix_ends: bool = True,
    end_tangents: tuple[ArrayLike | None, ArrayLike | None] | None = None,
    knots: ArrayLike | None = None,
) -> BSpline:
    """The least-squares B-spline with ``n_control`` control points.

    Minimises ``sum_k w_k |Q_k - C(u_k)|^2`` (The NURBS Book, section 9.4.1, weighted
    and constrained as in A9.6) by Givens QR of the banded design matrix, ``O(n p^2)``.
    The default knots average resampled parameters, which keeps the Schoenberg-Whitney
    condition (a well-posed system) for any ``n_control <= n_points``.

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
    n_control : int
        ``degree + 1 <= n_control <= n_points``.
    degree : int
    parametrization : {"chord", "centripetal", "uniform"} or array_like
        As for :func:`interpolate` (given parameters need only be non-decreasing).
    weights : array_like, shape (n_points,), optional
        Non-negative weights ``w_k`` (scipy's ``make_lsq_spline`` takes ``sqrt(w)``).
    fix_ends : bool
        Interpolate the first and the last point exactly.
    end_tangents : (start, end), optional
        Each ``None`` or the derivative ``C'`` at that end ``(dim,)`` (with respect to
        the parameter; a unit tangent times the polygon's length is natural for chord
        parameters). Needs ``fix_ends``.
    knots : array_like, optional
        ``n_control + degree + 1`` knots instead of the default.

    Returns
    -------
    BSpline
        ``n_control`` control points minimising the (weighted) squared distances.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.linspace(0, 1, 50)
    >>> c = fit(np.c_[x, x**2], 6)
    >>> c.n_control, c(0.0).tolist(), c(1.0).tolist()
    (6, [0.0, 0.0], [1.0, 1.0])
    >>> c = fit(np.c_[x, x**2], 6, end_tangents=([1.0, 0.0], None))
    >>> c.derivatives(0.0, 1)[1].round(12).tolist()
    [1.0, 0.0]
    """
    q, scalar = _data(points)
    dim = q.shape[1]
    method, u = _parametrization(parametrization)
    start = end = None
    if end_tangents is not None:
        a, b = _pair(end_tangents, "end_tangents")
        start = None if a is None else _vector(a, dim, scalar, "end_tangents")
        end = None if b is None else _vector(b, dim, scalar, "end_tangents")
    t = None
    if knots is not None:
        kind, t = _knots(knots)
        if kind != "given":
            raise ParameterError(
                "knots of a least-squares fit must be None or an array",
                argument="knots",
                rule="array",
            )
    core = _core.fit_least_squares(
        q,
        as_count(n_control, "n_control"),
        as_degree(degree),
        method,
        u,
        _weights(weights),
        as_flag(fix_ends, "fix_ends"),
        start,
        end,
        t,
    )
    return _bspline(core, scalar)


@overload
def fit_tolerance(
    points: ArrayLike,
    tol: float,
    degree: int = 3,
    *,
    parametrization: ParametrizationLike = "chord",
    full_output: Literal[False] = False,
) -> BSpline: ...
@overload
def fit_tolerance(
    points: ArrayLike,
    tol: float,
    degree: int = 3,
    *,
    parametrization: ParametrizationLike = "chord",
    full_output: Literal[True],
) -> ToleranceFit: ...
def fit_tolerance(
    points: ArrayLike,
    tol: float,
    degree: int = 3,
    *,
    parametrization: ParametrizationLike = "chord",
    full_output: bool = False,
) -> BSpline | ToleranceFit:
    """A least-squares B-spline within ``tol`` of every point, with few control points.

    Starting from one Bezier segment, every knot span whose largest error exceeds
    ``tol`` is split at the median of its parameters and the least-squares fit (ends
    fixed) repeated, until ``max_k |C(u_k) - Q_k| <= tol`` (distances at the points'
    parameters: an upper bound on the distance to the curve). Each round is one banded
    fit; the number of spans can double per round.

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
    tol : float
        Positive.
    degree : int
    parametrization : {"chord", "centripetal", "uniform"} or array_like
    full_output : bool
        Return a :class:`ToleranceFit` ``(curve, max_error)``.

    Returns
    -------
    BSpline or ToleranceFit

    Examples
    --------
    >>> import numpy as np
    >>> x = np.linspace(0, 6, 300)
    >>> curve, err = fit_tolerance(np.c_[x, np.sin(x)], 1e-4, full_output=True)
    >>> err <= 1e-4, curve.n_control < 40
    (True, True)
    """
    q, scalar = _data(points)
    method, u = _parametrization(parametrization)
    core, err = _core.fit_tolerance(q, as_finite_scalar(tol, "tol"), as_degree(degree), method, u)
    curve = _bspline(core, scalar)
    return ToleranceFit(curve, float(err)) if full_output else curve


@overload
def smooth(
    points: ArrayLike,
    n_control: int | None = None,
    degree: int = 3,
    *,
    full_output: Literal[False] = False,
    **options: Unpack[_Smoothed],
) -> BSpline: ...
@overload
def smooth(
    points: ArrayLike,
    n_control: int | None = None,
    degree: int = 3,
    *,
    full_output: Literal[True],
    **options: Unpack[_Smoothed],
) -> SmoothingFit: ...
def smooth(
    points: ArrayLike,
    n_control: int | None = None,
    degree: int = 3,
    *,
    parametrization: ParametrizationLike = "chord",
    weights: ArrayLike | None = None,
    lam: float | None = None,
    penalty: Literal["difference", "second-derivative"] = "difference",
    full_output: bool = False,
) -> BSpline | SmoothingFit:
    """A smoothing B-spline: least squares plus ``lam`` times a roughness penalty.

    Minimises ``sum_k w_k |Q_k - C(u_k)|^2 + lam * R(C)`` with ``R`` the squared second
    differences of the control points (``"difference"``: P-splines, Eilers & Marx 1996;
    divided differences at the clamped ends, so that straight lines traversed uniformly
    cost nothing) or ``integral |C''(u)|^2 du`` (``"second-derivative"``: the smoothing
    spline). ``lam=None`` chooses ``lam`` by generalised cross-validation, one value
    for all coordinates. Everything is banded QR, ``O(n p^2)`` per ``lam``.

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
    n_control : int, optional
        Default: ``"second-derivative"`` puts a knot at every distinct parameter (the
        classic smoothing spline: with ``weights`` and ``lam`` it is scipy's
        ``make_smoothing_spline``), ``"difference"`` uses ``min(n_points // 4, 100)``
        control points on uniform knots. Given, the knots are uniform.
    degree : int
        ``>= 1`` (``>= 2`` for ``"second-derivative"``).
    parametrization : {"chord", "centripetal", "uniform"} or array_like
    weights : array_like, shape (n_points,), optional
    lam : float, optional
        ``>= 0``, in the units of the parametrisation (``[0, 1]`` by default).
    penalty : {"difference", "second-derivative"}
    full_output : bool
        Return a :class:`SmoothingFit` ``(curve, lam, gcv, dof, rss)``.

    Returns
    -------
    BSpline or SmoothingFit

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> x = np.linspace(0, 1, 200)
    >>> y = np.sin(6 * x) + rng.normal(scale=0.1, size=200)
    >>> s = smooth(y, parametrization=x, full_output=True)
    >>> bool(s.lam > 0), bool(4 < s.dof < 20)
    (True, True)
    >>> bool(np.abs(s.curve(x) - np.sin(6 * x)).max() < 0.1)
    True
    """
    q, scalar = _data(points)
    method, u = _parametrization(parametrization)
    _check_choice(
        penalty,
        ("difference", "second-derivative"),
        "penalty",
        '"difference" or "second-derivative"',
    )
    n = None if n_control is None else as_count(n_control, "n_control")
    lam_value = None if lam is None else as_finite_scalar(lam, "lam")
    core, lam_used, gcv, dof, rss = _core.fit_smooth(
        q, as_degree(degree), n, method, u, _weights(weights), lam_value, penalty
    )
    curve = _bspline(core, scalar)
    result = SmoothingFit(curve, float(lam_used), float(gcv), float(dof), float(rss))
    return result if full_output else curve


def fit_bezier(
    points: ArrayLike,
    degree: int,
    *,
    parametrization: ParametrizationLike = "chord",
    weights: ArrayLike | None = None,
    fix_ends: bool = True,
) -> Bezier:
    """The least-squares Bezier curve of degree ``degree``.

    A Bezier curve is a B-spline with a single span, so this is :func:`fit` with
    ``degree + 1`` control points: Givens QR of the Bernstein design matrix (never its
    ill-conditioned normal equations). Given parameters are mapped onto ``[0, 1]``.

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
        At least ``degree + 1`` points.
    degree : int
    parametrization : {"chord", "centripetal", "uniform"} or array_like
    weights : array_like, shape (n_points,), optional
    fix_ends : bool
        Interpolate the first and the last point.

    Returns
    -------
    Bezier

    Examples
    --------
    >>> import numpy as np
    >>> from knotwork import Bezier
    >>> u = np.linspace(0, 1, 20)
    >>> points = Bezier([[0, 0], [1, 2], [3, 0]])(u)
    >>> fit_bezier(points, 2, parametrization=u).control_points.round(12).tolist()
    [[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]]
    """
    q, scalar = _data(points)
    method, u = _parametrization(parametrization)
    core = _core.fit_bezier(
        q, as_degree(degree), method, u, _weights(weights), as_flag(fix_ends, "fix_ends")
    )
    return cast("Bezier", Curve._wrap_as("Bezier", core, scalar))


class ResidualFit(NamedTuple):
    """The result of :func:`smooth_to_residual` with ``full_output=True``."""

    curve: BSpline
    """The curve."""
    rss: float
    """Its weighted residual sum of squares ``sum_k w_k |Q_k - C(u_k)|^2``."""
    p: float
    """The smoothing parameter of the last step (``inf`` for a least-squares spline)."""
    reached: Literal["residual", "polynomial", "interpolant"]
    """``"residual"``: ``rss`` is ``s`` within ``0.001 s``; ``"polynomial"``: the
    least-squares polynomial already has ``rss <= s``; ``"interpolant"``: every point
    is a knot (``s = 0``, or ``s`` below what fewer knots reach)."""


@overload
def smooth_to_residual(
    points: ArrayLike,
    s: float,
    degree: int = 3,
    *,
    full_output: Literal[True],
    **options: Unpack[_ResidualSmoothed],
) -> ResidualFit: ...
@overload
def smooth_to_residual(
    points: ArrayLike,
    s: float,
    degree: int = 3,
    *,
    full_output: Literal[False] = False,
    **options: Unpack[_ResidualSmoothed],
) -> BSpline: ...
def smooth_to_residual(
    points: ArrayLike,
    s: float,
    degree: int = 3,
    *,
    parametrization: ParametrizationLike = "chord",
    weights: ArrayLike | None = None,
    max_knots: int | None = None,
    full_output: bool = False,
) -> BSpline | ResidualFit:
    """A smoothing B-spline whose knots are chosen for a residual ``s``.

    FITPACK's algorithm (Dierckx, *Curve and Surface Fitting with Splines*, 1993,
    ch. 5; ``curfit`` / ``parcur``, scipy's ``splrep`` / ``splprep`` and
    ``make_splrep`` / ``make_splprep`` with ``s > 0``) in knotwork's own code: knots
    are added at data points where the least-squares residual is largest until it
    falls below ``s``, then the spline on those knots with the least jumps of its
    ``degree``-th derivative whose residual ``sum_k w_k |Q_k - C(u_k)|^2`` is ``s``
    (within ``0.001 s``) is returned. ``s = 0`` interpolates. Weights multiply the
    squared residuals: FITPACK's ``w`` is their square root.

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
    s : float
        The residual sum of squares to reach, ``>= 0``. For noise of standard
        deviation ``sigma``, ``n_points * sigma**2`` is the usual choice.
    degree : int
        ``>= 1``.
    parametrization : {"chord", "centripetal", "uniform"} or array_like
        Given parameters play the role of scipy's ``x`` (``splrep``) or ``u``
        (``splprep``).
    weights : array_like, shape (n_points,), optional
    max_knots : int, optional
        The most knots allowed (FITPACK's ``nest``); reaching it first is a
        :class:`~knotwork.errors.ParameterError` (rule ``"reachable"``).
    full_output : bool
        Return a :class:`ResidualFit` ``(curve, rss, p, reached)``.

    Returns
    -------
    BSpline or ResidualFit

    Raises
    ------
    ParameterError
        ``s`` negative or not finite, or not reached with ``max_knots`` knots.
    KnotError
        Parameters that leave a basis function without data (repeated parameters
        with ``s`` small enough to need a knot between them).

    Examples
    --------
    Noise of standard deviation 0.05 at 200 points: ``s = 200 * 0.05**2``.

    >>> import numpy as np
    >>> x = np.linspace(0, 1, 200)
    >>> y = np.sin(6 * x) + 0.05 * np.random.default_rng(1).standard_normal(200)
    >>> fit = smooth_to_residual(y, 200 * 0.05**2, parametrization=x, full_output=True)
    >>> fit.reached, bool(abs(fit.rss - 0.5) <= 0.0005), len(fit.curve.knots) < 20
    ('residual', True, True)
    >>> bool(np.abs(fit.curve(x) - np.sin(6 * x)).max() < 0.05)
    True
    """
    q, scalar = _data(points)
    method, u = _parametrization(parametrization)
    target = as_finite_scalar(s, "s")
    nest = None if max_knots is None else as_count(max_knots, "max_knots")
    core, rss, p, reached = _core.fit_smooth_to_residual(
        q, as_degree(degree), target, method, u, _weights(weights), nest
    )
    curve = _bspline(core, scalar)
    if full_output:
        stop = cast('Literal["residual", "polynomial", "interpolant"]', reached)
        return ResidualFit(curve, float(rss), float(p), stop)
    return curve


def hermite(
    points: ArrayLike,
    derivatives: ArrayLike,
    *,
    parametrization: ParametrizationLike = "chord",
    degree: int | None = None,
) -> BSpline:
    """The Hermite interpolant: ``C(u_k) = Q_k`` and ``C^(r)(u_k) = D_{r,k}`` for
    ``r = 1 .. m`` at every point.

    Each span is the polynomial of degree ``2m + 1`` with its two ends' value and
    first ``m`` derivatives (scipy's ``BPoly.from_derivatives``; for ``m = 1``
    ``CubicHermiteSpline``, de Boor, *A Practical Guide to Splines*, ch. IV), so the
    curve is ``C^m``: a B-spline with every interior parameter a knot of multiplicity
    ``m + 1``. Its control points come straight from the data by blossoming (the core's
    ``fit/hermite.rs``). A higher ``degree`` gives the same curve elevated (interior
    multiplicity ``degree - m``); a lower one cannot meet every condition and is
    refused (scipy's ``orders`` would drop the highest derivatives instead).

    Parameters
    ----------
    points : array_like, shape (n_points, dim) or (n_points,)
    derivatives : array_like, the shape of ``points``, or (m,) + that shape
        The first derivative at each point, or the first ``m`` (``derivatives[r - 1]``
        the ``r``-th), with respect to the curve's parameter. scipy's
        ``BPoly.from_derivatives(x, yi)`` has ``yi[k] = [Q_k, D_{1,k}, ..., D_{m,k}]``.
    parametrization : {"chord", "centripetal", "uniform"} or array_like
        Given parameters (strictly increasing) play the role of scipy's ``x``.
    degree : int, optional
        At least ``2m + 1`` (the default).

    Returns
    -------
    BSpline
        Of degree ``2m + 1`` (or ``degree``), ``C^m``: every inner parameter a knot of
        multiplicity ``degree - m`` (double knots of the cubic for ``m = 1``).

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 1.0, 2.0])
    >>> c = hermite(x**3, 3 * x**2, parametrization=x)   # exact for a cubic
    >>> float(c(1.5)), float(c(1.5, 1))
    (3.375, 6.75)
    >>> q = hermite(x**5, [5 * x**4, 20 * x**3], parametrization=x)   # m = 2: quintic
    >>> q.degree, round(float(q(1.5)), 12), round(float(q(1.5, 2)), 12)
    (5, 7.59375, 67.5)
    """
    q, scalar = _data(points)
    d = as_float_array(derivatives, "derivatives", ParameterError)
    one = (q.shape[0],) if scalar else q.shape
    if d.shape == one:
        d = d[None]
    m = d.shape[0] if d.ndim == len(one) + 1 and d.shape[0] > 0 else 1
    require_shape("derivatives", d.shape, (m, *one), "the points' shape or (m,) + it (m >= 1):")
    orders = d.shape[0]
    stacked = np.ascontiguousarray(d.reshape(orders * q.shape[0], q.shape[1]))
    method, u = _parametrization(parametrization)
    p = None if degree is None else as_degree(degree)
    core = _core.fit_hermite(q, stacked, orders, method, u, p)
    return _bspline(core, scalar)
