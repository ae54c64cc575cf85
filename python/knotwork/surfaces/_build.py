"""The arguments of the surface constructors, checked: nets, weights, knots, and the
uniform knot families of the curves (clamped, unclamped, closed) in each direction."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._arrays import Floats, as_degree, as_domain, as_flag, as_float_array, shape_error
from ..errors import ControlPointError, KnotError, ShapeError, WeightError
from ..knots import KnotsLike, KnotVector

KINDS = ("clamped", "unclamped", "closed")


class Parts(NamedTuple):
    """A surface's constructor arguments, checked and converted."""

    knots_u: KnotVector
    knots_v: KnotVector
    net: Floats
    weights: Floats | None
    degree_u: int
    degree_v: int
    periodic: tuple[bool, bool]


def as_net(value: ArrayLike) -> tuple[Floats, bool]:
    """A control net as ``(n_u, n_v, dim)``, and whether it was scalar ``(n_u, n_v)``."""
    net = as_float_array(value, "control_net", ControlPointError)
    if net.ndim == 2:
        return np.ascontiguousarray(net[:, :, None]), True
    if net.ndim != 3:
        raise shape_error("control_net", "(n_u, n_v, dim) or (n_u, n_v)", net.shape)
    return net, False


def as_weights(value: ArrayLike | None, net: Floats) -> Floats | None:
    """Weights as ``(n_u, n_v)`` float64 (the core checks the values)."""
    if value is None:
        return None
    w = as_float_array(value, "weights", WeightError)
    if w.shape != net.shape[:2]:
        raise ShapeError(
            f"weights must have the net's shape (n_u, n_v) = {net.shape[:2]}, got {w.shape}",
            argument="weights",
            rule="shape",
            value=w.shape,
        )
    return w


def as_knots(value: KnotsLike, argument: str) -> KnotVector:
    """Knots of one direction; a curve rule they break names ``argument``
    (``knots_u`` or ``knots_v``), as the core does."""
    if isinstance(value, KnotVector):
        return value
    try:
        return KnotVector(value)
    except KnotError as exc:
        raise KnotError(
            f"{argument} (the surface's {argument[-1]} direction): {exc}",
            argument=argument,
            rule=exc.rule,
            value=exc.value,
        ) from None


def core(parts: Parts) -> Any:
    """The compiled surface of ``parts``."""
    return _core.SurfaceCore(
        _core.KnotVectorCore(parts.knots_u.values),
        _core.KnotVectorCore(parts.knots_v.values),
        parts.net,
        parts.degree_u,
        parts.degree_v,
        parts.weights,
        parts.periodic,
    )


def explicit(
    knots_u: KnotsLike,
    knots_v: KnotsLike,
    control_net: ArrayLike,
    degree_u: int,
    degree_v: int,
    weights: ArrayLike | None,
    periodic: tuple[Any, Any],
) -> tuple[Parts, bool]:
    """The parts of ``Class(knots_u, knots_v, control_net, degree_u, degree_v, ...)``."""
    net, scalar = as_net(control_net)
    flags = (as_flag(periodic[0], "periodic_u"), as_flag(periodic[1], "periodic_v"))
    parts = Parts(
        as_knots(knots_u, "knots_u"),
        as_knots(knots_v, "knots_v"),
        net,
        as_weights(weights, net),
        as_degree(degree_u, "degree_u"),
        as_degree(degree_v, "degree_v"),
        flags,
    )
    return parts, scalar


def _kind(value: Any, argument: str) -> str:
    if value not in KINDS:
        raise ShapeError(
            f"{argument} must be one of {KINDS}, got {value!r}",
            argument=argument,
            rule="kind",
            value=repr(value),
        )
    return str(value)


def uniform(
    control_net: ArrayLike,
    degree_u: int,
    degree_v: int,
    weights: ArrayLike | None,
    kinds: tuple[Any, Any],
    domains: tuple[Any, Any],
) -> tuple[Parts, bool]:
    """The parts of a surface on the curves' uniform knots in each direction: the
    notes' clamped knots (eq. (1.3)), unclamped ones, or a closed direction (the net
    holds the distinct rows; the first ``degree`` are repeated after the last, as
    :meth:`knotwork.BSpline.closed` does)."""
    net, scalar = as_net(control_net)
    w = as_weights(weights, net)
    p, q = as_degree(degree_u, "degree_u"), as_degree(degree_v, "degree_v")
    ku, kv = _kind(kinds[0], "u"), _kind(kinds[1], "v")
    knots = []
    for axis, (kind, degree, domain) in enumerate(zip((ku, kv), (p, q), domains)):
        n = net.shape[axis]
        if kind == "closed":
            if domain is not None:
                raise ShapeError(
                    "domain must be None for a closed direction (its domain is [0, n])",
                    argument="domain_" + "uv"[axis],
                    rule="closed_domain",
                    value=repr(domain),
                )
            knots.append(KnotVector.closed(n, degree))
            net = _wrapped(net, degree, axis, n)
            w = None if w is None else _wrapped(w, degree, axis, n)
        else:
            make = KnotVector.clamped if kind == "clamped" else KnotVector.unclamped
            knots.append(make(n, degree, domain=as_domain(domain)))
    parts = Parts(knots[0], knots[1], net, w, p, q, (ku == "closed", kv == "closed"))
    return parts, scalar


def _wrapped(values: Floats, degree: int, axis: int, n: int) -> Floats:
    """The last ``degree`` rows along ``axis`` followed by all of them."""
    if degree > n:
        return values  # the core names the degree that needs more points
    tail = np.take(values, range(n - degree, n), axis=axis)
    return np.ascontiguousarray(np.concatenate([tail, values], axis=axis))
