"""Curves over ``dask.array`` inputs: evaluation, derivatives, closest points and fits,
chunk by chunk, on one machine's threads or on a ``dask.distributed`` cluster.

Each function builds a lazy dask array (nothing runs until ``.compute()``, ``.persist()``
or a reduction asks for it). The curve enters the task graph once, as one
``dask.delayed`` value on which every chunk's task depends, so a distributed scheduler
ships it to each worker once, not once per chunk; it pickles as its control data (the
caches it builds on first use are not pickled and are rebuilt on each worker).

Every chunk is evaluated by the same kernel as an in-memory call, and a parameter's
value does not depend on the batch it is in, so ``evaluate(curve, u).compute()`` equals
``curve(u.compute())`` bit for bit, whatever the chunks. Errors are the library's typed
errors: those that depend only on shapes, dtypes and options are raised at once; those
that depend on the values (a parameter outside the domain) when the chunk holding it is
computed, with the same class, argument, rule and value.

Needs the ``dask`` extra (``pip install "knotwork[dask]"``: ``dask[array]`` and
``distributed``); importing :mod:`knotwork` does not import dask.

Examples
--------
>>> import dask.array as da
>>> import knotwork as kw
>>> from knotwork import dask as kwd
>>> curve = kw.Bezier([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
>>> u = da.linspace(0.0, 1.0, 1_000_000, chunks=250_000)
>>> points = kwd.evaluate(curve, u)
>>> points.shape, points.chunks[0]
((1000000, 2), (250000, 250000, 250000, 250000))
>>> round(float(points[:, 1].max().compute()), 9)
1.0
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal, NamedTuple, Union

import numpy as np
from numpy.typing import ArrayLike

from ._arrays import (
    as_count,
    as_degree,
    as_finite_scalar,
    as_flag,
    require_point_shape,
    require_real,
)
from .curves import NURBS, Bezier, BSpline
from .curves.fitting import fit as _fit_in_memory
from .errors import ControlPointError, ParameterError, ShapeError
from .knots import basis_sparse

if TYPE_CHECKING:
    import dask.array

__all__ = ["ClosestPoints", "closest_point", "derivatives", "evaluate", "fit"]

AnyCurve = Union[Bezier, BSpline, NURBS]


def _dask_array() -> Any:
    """``dask.array``, or an ImportError that names the extra to install."""
    try:
        import dask.array as da
    except ImportError as exc:  # pragma: no cover - the test extra installs dask
        raise ImportError('knotwork.dask needs dask: pip install "knotwork[dask]"') from exc
    return da


def _shipped(curve: AnyCurve) -> Any:
    """The curve as one delayed value: one key in the graph, so each worker receives it
    once (``pure=True`` names it by its contents: the same curve twice is one key)."""
    if not isinstance(curve, (Bezier, BSpline, NURBS)):
        raise ParameterError(
            f"curve must be a knotwork Bezier, BSpline or NURBS, got {type(curve).__name__}",
            argument="curve",
            rule="type",
            value=type(curve).__name__,
        )
    import dask

    return dask.delayed(curve, pure=True)


def _lazy(values: Any, argument: str) -> dask.array.Array:
    """``values`` as a dask array of real numbers (a numpy array or list is wrapped as one
    chunk); complex, object and non-numeric dtypes are refused before anything runs."""
    da = _dask_array()
    array = values if isinstance(values, da.Array) else da.asarray(values)
    require_real(array.dtype, argument, ShapeError)
    return array.astype(np.float64)


def _trailing(curve: AnyCurve) -> tuple[int, ...]:
    """The per-point shape of the curve's values: ``(dim,)``, or ``()`` if scalar."""
    return tuple(curve.control_points.shape[1:])


# --------------------------------------------------------------------------- evaluation


def _evaluate_block(u: np.ndarray, curve: AnyCurve, nu: int, extrapolate: Any) -> np.ndarray:
    return curve(u, nu, extrapolate=extrapolate)


def evaluate(
    curve: AnyCurve,
    u: ArrayLike | dask.array.Array,
    nu: int = 0,
    *,
    extrapolate: bool | Literal["periodic"] = False,
) -> dask.array.Array:
    """``curve(u, nu)`` over a dask array ``u``, chunk by chunk.

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
    u : dask.array.Array or array_like
        Parameters, any shape and chunking (a numpy array becomes one chunk).
    nu : int
        The derivative order (0: the points), as for ``curve(u, nu)``.
    extrapolate : bool or "periodic"
        As for ``curve(u, extrapolate=...)``.

    Returns
    -------
    dask.array.Array
        Shape ``u.shape + (dim,)`` (``u.shape`` for a scalar curve), chunked as ``u``
        along its axes and whole along the last.

    Examples
    --------
    >>> import dask.array as da
    >>> import knotwork as kw
    >>> from knotwork.dask import evaluate
    >>> curve = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
    >>> evaluate(curve, da.from_array([0.0, 0.5, 1.0], chunks=2), 1).compute().tolist()
    [[3.0, 6.0], [4.5, 0.0], [3.0, -6.0]]
    """
    k = as_count(nu, "nu")
    params = _lazy(u, "u")
    trailing = _trailing(curve)
    chunks = params.chunks + tuple((n,) for n in trailing)
    new_axis = list(range(params.ndim, params.ndim + len(trailing)))
    return params.map_blocks(
        _evaluate_block,
        _shipped(curve),
        k,
        extrapolate,
        chunks=chunks,
        new_axis=new_axis or None,
        dtype=np.float64,
        meta=np.empty((0,) * len(chunks)),
    )


def _derivatives_block(u: np.ndarray, curve: AnyCurve, n: int, extrapolate: Any) -> np.ndarray:
    return curve.derivatives(u, n, extrapolate=extrapolate)


def derivatives(
    curve: AnyCurve,
    u: ArrayLike | dask.array.Array,
    nu: int,
    *,
    extrapolate: bool | Literal["periodic"] = False,
) -> dask.array.Array:
    """``curve.derivatives(u, nu)`` over a dask array ``u``: the point and every
    derivative up to the ``nu``-th, in one pass per chunk.

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
    u : dask.array.Array or array_like
    nu : int
    extrapolate : bool or "periodic"

    Returns
    -------
    dask.array.Array
        Shape ``(nu + 1,) + u.shape + (dim,)`` (``dim`` dropped for a scalar curve), as
        :meth:`~knotwork.BSpline.derivatives`.

    Examples
    --------
    >>> import dask.array as da
    >>> import knotwork as kw
    >>> from knotwork.dask import derivatives
    >>> curve = kw.Bezier([[0, 0], [1, 2], [3, 0]])
    >>> derivatives(curve, da.from_array([0.5]), 2).compute()[:, 0].tolist()
    [[1.25, 1.0], [3.0, 0.0], [2.0, -8.0]]
    """
    n = as_count(nu, "nu")
    params = _lazy(u, "u")
    trailing = _trailing(curve)
    chunks = ((n + 1,), *params.chunks, *tuple((d,) for d in trailing))
    new_axis = [0] + [params.ndim + 1 + i for i in range(len(trailing))]
    return params.map_blocks(
        _derivatives_block,
        _shipped(curve),
        n,
        extrapolate,
        chunks=chunks,
        new_axis=new_axis,
        dtype=np.float64,
        meta=np.empty((0,) * len(chunks)),
    )


# ------------------------------------------------------------------------ closest point


class ClosestPoints(NamedTuple):
    """The closest points of a curve to a dask array of queries, as three lazy arrays."""

    u: dask.array.Array
    """The parameters, in the queries' shape."""
    point: dask.array.Array
    """The points on the curve, ``queries.shape``."""
    distance: dask.array.Array
    """The distances, in the queries' shape."""


def _closest_block(q: np.ndarray, curve: AnyCurve, tol: float, scalar: bool) -> np.ndarray:
    """The three answers of one chunk packed as ``(..., dim + 2)``: u, point, distance."""
    r = curve.closest_point(q, tol=tol)
    point = r.point[..., np.newaxis] if scalar else r.point
    return np.concatenate([r.u[..., np.newaxis], point, r.distance[..., np.newaxis]], axis=-1)


def closest_point(
    curve: AnyCurve,
    points: ArrayLike | dask.array.Array,
    *,
    tol: float = 1e-12,
) -> ClosestPoints:
    """:meth:`~knotwork.BSpline.closest_point` for each query of a dask array.

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
    points : dask.array.Array or array_like, shape ``(..., dim)`` (``(...)`` if scalar)
        The queries, chunked along any axis but the last (which is made whole).
    tol : float
        As for the in-memory call.

    Returns
    -------
    ClosestPoints
        ``(u, point, distance)``, lazy dask arrays in the queries' shape.

    Examples
    --------
    >>> import dask.array as da
    >>> import knotwork as kw
    >>> from knotwork.dask import closest_point
    >>> segment = kw.Bezier([[1, 1], [4, 5]])
    >>> r = closest_point(segment, da.from_array([[3.0, 0.0], [1.0, 1.0]], chunks=1))
    >>> r.u.compute().round(12).tolist(), r.distance.compute().round(12).tolist()
    ([0.08, 0.0], [2.2, 0.0])
    """
    tolerance = as_finite_scalar(tol, "tol")
    queries = _lazy(points, "points")
    trailing = _trailing(curve)
    dim = curve.dim
    if trailing:
        require_point_shape(queries.shape, dim)
        queries = queries.rechunk((*queries.chunks[:-1], (dim,)))
        chunks = (*queries.chunks[:-1], (dim + 2,))
        packed = queries.map_blocks(
            _closest_block,
            _shipped(curve),
            tolerance,
            False,
            chunks=chunks,
            dtype=np.float64,
            meta=np.empty((0,) * len(chunks)),
        )
        return ClosestPoints(packed[..., 0], packed[..., 1:-1], packed[..., -1])
    chunks = (*queries.chunks, (3,))
    packed = queries.map_blocks(
        _closest_block,
        _shipped(curve),
        tolerance,
        True,
        chunks=chunks,
        new_axis=queries.ndim,
        dtype=np.float64,
        meta=np.empty((0,) * len(chunks)),
    )
    return ClosestPoints(packed[..., 0], packed[..., 1], packed[..., 2])


# ----------------------------------------------------------------------------- fitting


def _raw_parameters(q: dask.array.Array, method: str) -> dask.array.Array:
    """The NURBS Book, eqs. (9.3)-(9.6), lazily and before their division by the last:
    ``0``, then the running sum of the chords (or of their square roots). The same
    formulas as :func:`knotwork.fit.parameters`; the sum runs per chunk, so the last bits
    may differ from the in-memory parameters."""
    da = _dask_array()
    m = q.shape[0]
    if method == "uniform":
        return da.arange(m, chunks=(q.chunks[0],), dtype=np.float64)
    d = da.diff(q, axis=0) if q.ndim == 1 else da.linalg.norm(da.diff(q, axis=0), axis=1)
    steps = da.sqrt(abs(d)) if method == "centripetal" else abs(d)
    return da.concatenate([da.zeros(1), da.cumsum(steps)]).rechunk((q.chunks[0],))


def _resampling(m: int, n_control: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Where :func:`knotwork.fit.fit`'s default knots sample the parameters: the core's
    ``least_squares_knots`` (``fit/params.rs``) interpolates linearly at
    ``s = i (m - 1) / (n_control - 1)``, between indices ``low`` and ``high`` with
    weight ``f`` (``f = 0`` where only ``low`` counts). Written here again because the
    parameters never sit whole in one process; the same operations in the same order,
    so the same bits."""
    if n_control == 1:
        zero = np.zeros(1, dtype=np.int64)
        return zero, zero, np.zeros(1)
    s = np.arange(n_control, dtype=np.float64) * float(m - 1) / float(n_control - 1)
    low = np.minimum(np.floor(s).astype(np.int64), m - 1)
    f = s - low
    f[(low + 1 >= m) | ~(f > 0)] = 0.0
    return low, np.minimum(low + 1, m - 1), f


def _normal_block(
    q: np.ndarray, u: np.ndarray, w: np.ndarray | None, knots: np.ndarray, degree: int
) -> np.ndarray:
    """One chunk's share of the banded normal equations, packed ``(n, p + 1 + dim)``:
    ``band[i, j] = sum_k w_k N_i(u_k) N_{i-j}(u_k)`` (the lower band) and
    ``rhs[i] = sum_k w_k N_i(u_k) Q_k``."""
    s = basis_sparse(knots, degree, u)
    first = s.first.astype(np.int64)
    values = s.values if w is None else s.values * w[:, np.newaxis]
    q2 = q.reshape(len(u), -1)
    n, p = s.n_basis, degree
    out = np.zeros((n, p + 1 + q2.shape[1]))
    for r in range(p + 1):
        rows = first + r
        for c in range(r + 1):  # N_{first+r} N_{first+c}: row first+r, band offset r-c
            out[:, r - c] += np.bincount(rows, values[:, r] * s.values[:, c], minlength=n)
        for d in range(q2.shape[1]):
            out[:, p + 1 + d] += np.bincount(rows, values[:, r] * q2[:, d], minlength=n)
    return out


def _band_cholesky_solve(band: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solves ``A x = rhs`` for the symmetric positive definite band matrix ``A``
    (``band[i, j] = A[i, i - j]``) by Cholesky's factorisation in band form (Golub & Van
    Loan, *Matrix Computations*, 4th ed., algorithm 4.3.5), ``O(n p^2)``; a pivot that is
    not positive, or tiny against the diagonal, is an ill-conditioned system."""
    n, w = band.shape
    low = np.zeros_like(band)  # low[i, j] = L[i, i - j]
    for i in range(n):
        for j in range(min(i, w - 1), -1, -1):
            col = i - j
            s = band[i, j]
            for k in range(max(0, i - w + 1), col):
                s -= low[i, i - k] * low[col, col - k]
            if j == 0:
                if not s > band[i, 0] * 1e-13:
                    raise ParameterError(
                        "points must determine the least-squares fit: its normal "
                        f"equations are singular at control point {i} (pivot {s:.3g})",
                        argument="points",
                        rule="well_conditioned",
                        value=float(s),
                    )
                low[i, 0] = np.sqrt(s)
            else:
                low[i, j] = s / low[col, 0]
    y = np.array(rhs, dtype=np.float64)
    for i in range(n):
        for j in range(1, min(i, w - 1) + 1):
            y[i] -= low[i, j] * y[i - j]
        y[i] /= low[i, 0]
    for i in range(n - 1, -1, -1):
        for j in range(1, min(n - 1 - i, w - 1) + 1):
            y[i] -= low[i + j, j] * y[i + j]
        y[i] /= low[i, 0]
    return y


def _pinned_ends(
    band: np.ndarray, rhs: np.ndarray, first: np.ndarray, last: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The normal equations of the interior control points once ``P_0 = Q_0`` and
    ``P_n = Q_m`` are fixed (The NURBS Book, eqs. (9.63)-(9.67)): their columns move to
    the right-hand side."""
    n, w = band.shape
    rhs = rhs.copy()
    for i in range(1, min(w, n)):
        rhs[i] -= band[i, i] * first
    for i in range(max(0, n - w), n - 1):
        rhs[i] -= band[n - 1, n - 1 - i] * last
    inner = band[1 : n - 1].copy()
    for i in range(min(w - 1, n - 2)):  # entries that pointed at column 0
        inner[i, i + 1 :] = 0.0
    return inner, rhs[1 : n - 1]


def fit(
    points: ArrayLike | dask.array.Array,
    n_control: int,
    degree: int = 3,
    *,
    parametrization: Literal["chord", "centripetal", "uniform"] | Any = "chord",
    weights: ArrayLike | dask.array.Array | None = None,
    fix_ends: bool = True,
    knots: ArrayLike | None = None,
) -> BSpline:
    """The least-squares B-spline of :func:`knotwork.fit.fit`, over a dask array of
    points that need never sit whole in one process.

    Each chunk adds its share to the banded normal equations ``N^T W N P = N^T W Q``
    (``O(m p^2)`` in all, the chunks in parallel and summed as a tree); the small band
    system of ``n_control`` unknowns is then solved here by Cholesky's factorisation.
    The normal equations square the design matrix's condition number, which for a
    B-spline basis on knots that satisfy the Schoenberg-Whitney condition stays modest
    (de Boor, *A Practical Guide to Splines*, XI); the in-memory fit solves by QR. On
    the same data the two agree to about ``1e-12`` relative.

    Parameters
    ----------
    points : dask.array.Array or array_like, shape (n_points, dim) or (n_points,)
    n_control : int
        ``degree + 1 <= n_control <= n_points``.
    degree : int
    parametrization : {"chord", "centripetal", "uniform"} or array_like
        As for :func:`knotwork.fit.fit`; an array (dask or numpy) gives the
        non-decreasing parameters of the points.
    weights : dask.array.Array or array_like, shape (n_points,), optional
        Non-negative weights ``w_k``.
    fix_ends : bool
        Interpolate the first and the last point exactly.
    knots : array_like, optional
        ``n_control + degree + 1`` knots; by default those of :func:`knotwork.fit.fit`
        (averages of the parameters resampled at ``n_control`` places).

    Returns
    -------
    BSpline

    Examples
    --------
    >>> import dask.array as da
    >>> from knotwork.dask import fit
    >>> x = da.linspace(0, 1, 100_000, chunks=25_000)
    >>> c = fit(da.stack([x, x**2], axis=1), 6, parametrization="uniform")
    >>> c.n_control, c(0.5).round(12).tolist()
    (6, [0.5, 0.25])
    """
    q = _lazy(points, "points")
    if q.ndim not in (1, 2) or q.shape[0] < 2:
        raise ShapeError(
            f"points must have shape (n_points, dim) or (n_points,) with n_points >= 2, "
            f"got {q.shape}",
            argument="points",
            rule="shape",
            value=q.shape,
        )
    if q.ndim == 2:
        q = q.rechunk((q.chunks[0], (q.shape[1],)))
    m, p, n = q.shape[0], as_degree(degree), as_count(n_control, "n_control")
    if not p + 1 <= n <= m:
        raise ControlPointError(
            f"n_control must be between degree + 1 = {p + 1} and n_points = {m}, got {n}",
            argument="n_control",
            rule="range",
            value=n,
        )
    raw, given = _parameters_of(q, parametrization)
    w = None if weights is None else _lazy_vector(weights, "weights", q)
    low, high, f = _resampling(m, n)
    dim = 1 if q.ndim == 1 else q.shape[1]
    import dask

    # One pass gathers what the knots and the end constraints need.
    last, picked, ends = dask.compute(raw[m - 1], raw[np.concatenate([low, high])], q[[0, m - 1]])
    u, picked = raw, np.asarray(picked, dtype=np.float64)
    if not given:
        u, picked = _normalised(raw, picked, float(last), np.concatenate([low, high]), m)
    t = _knots_for(picked, low, f, n, p, knots)
    system = _normal_equations(q, u, w, t, p, n).compute()
    ends = np.asarray(ends, dtype=np.float64).reshape(2, dim)
    control = _solve(system, ends if as_flag(fix_ends, "fix_ends") else None, p)
    return BSpline(t, control[:, 0] if q.ndim == 1 else control, p)


def _normal_equations(
    q: dask.array.Array,
    u: dask.array.Array,
    w: dask.array.Array | None,
    t: np.ndarray,
    p: int,
    n: int,
) -> dask.array.Array:
    """The chunks' shares of the band normal equations, summed as a tree (lazily)."""
    import dask

    da = _dask_array()
    dim = 1 if q.ndim == 1 else q.shape[1]
    share = dask.delayed(_normal_block, pure=True)
    parts = zip(
        q.to_delayed().ravel(),
        u.to_delayed().ravel(),
        [None] * len(q.chunks[0]) if w is None else w.to_delayed().ravel(),
    )
    shares = [
        da.from_delayed(share(qb, ub, wb, t, p), (n, p + 1 + dim), dtype=np.float64)
        for qb, ub, wb in parts
    ]
    return da.stack(shares).sum(axis=0)


def _solve(system: np.ndarray, ends: np.ndarray | None, p: int) -> np.ndarray:
    """The control points from the summed system ``[band | rhs]``, the end points pinned
    where ``ends`` holds them."""
    band, rhs = system[:, : p + 1], system[:, p + 1 :]
    if ends is None:
        return _band_cholesky_solve(band, rhs)
    inner_band, inner_rhs = _pinned_ends(band, rhs, ends[0], ends[1])
    return np.vstack([ends[0], _band_cholesky_solve(inner_band, inner_rhs), ends[1]])


def _parameters_of(q: dask.array.Array, parametrization: Any) -> tuple[dask.array.Array, bool]:
    """The lazy parameters before normalisation, and whether the user gave them."""
    if isinstance(parametrization, str):
        if parametrization not in ("chord", "centripetal", "uniform"):
            raise ParameterError(
                'parametrization must be "chord", "centripetal", "uniform" or an array, '
                f"got {parametrization!r}",
                argument="parametrization",
                rule="known_name",
                value=parametrization,
            )
        return _raw_parameters(q, parametrization), False
    return _lazy_vector(parametrization, "parametrization", q), True


def _lazy_vector(values: Any, argument: str, q: dask.array.Array) -> dask.array.Array:
    """One value per point, lazily, chunked as the points."""
    v = _lazy(values, argument)
    if v.shape != (q.shape[0],):
        raise ShapeError(
            f"{argument} must have shape ({q.shape[0]},), got {v.shape}",
            argument=argument,
            rule="shape",
            value=v.shape,
        )
    return v.rechunk((q.chunks[0],))


def _normalised(
    raw: dask.array.Array, picked: np.ndarray, last: float, where: np.ndarray, m: int
) -> tuple[dask.array.Array, np.ndarray]:
    """``u = raw / raw[-1]`` with ``u_m = 1`` exactly (lazily), and the gathered values
    likewise (``where`` their indices); a polygon of length 0 (or beyond f64) is
    refused as the core refuses it."""
    if not np.isfinite(last) or last == 0.0:
        raise ParameterError(
            f"points must not all coincide (the parametrisation's total is {last})",
            argument="points",
            rule="not_all_equal",
            value=last,
        )
    da = _dask_array()
    u = da.concatenate([raw[:-1] / last, da.ones(1)]).rechunk((raw.chunks[0],))
    scaled = picked / last
    scaled[where == m - 1] = 1.0
    return u, scaled


def _knots_for(
    picked: np.ndarray, low: np.ndarray, f: np.ndarray, n: int, p: int, knots: ArrayLike | None
) -> np.ndarray:
    """The given knots (checked by the curve constructor), or the default ones."""
    if knots is not None:
        t = np.asarray(knots, dtype=np.float64)
        if t.shape != (n + p + 1,):
            raise ShapeError(
                f"knots must have n_control + degree + 1 = {n + p + 1} values, got shape {t.shape}",
                argument="knots",
                rule="count",
                value=t.shape,
            )
        return t
    a, b = picked[: len(low)], picked[len(low) :]
    v = np.where(f > 0, (1.0 - f) * a + f * b, a)
    # With as many control points as parameters the core's least_squares_knots is the
    # plain average of eq. (9.8): fitting n zeros at the resampled parameters yields the
    # whole problem's default knots, so the core's knot rule is not written twice.
    return np.asarray(_fit_in_memory(np.zeros(n), n, p, parametrization=v, fix_ends=False).knots)
