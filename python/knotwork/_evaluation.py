"""Evaluation calls shared by the curve classes: parameters in, points (or derivatives)
out, in a new array or in the caller's ``out=`` buffer; and the ``extrapolate`` flag
they all take, with scipy's ``"periodic"``: each parameter wrapped into the base
interval ``[a, b]``, ``a + (u - a) mod (b - a)``, by the core
(``crates/knotwork/src/wrap.rs``), for curves that are not closed too (a closed curve
wraps every parameter whatever the flag says)."""

from __future__ import annotations

from typing import Any, Literal, Protocol, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._arrays import Floats, as_count, as_flag, as_params, require_shape
from .errors import ParameterError, ShapeError

# From this many parameters a result is allocated uninitialised (``np.empty``) and filled
# in place, as an ``out=`` buffer is: the core's zeroed arrays cost one more pass over
# the memory (about 1.3 ns a 2-D point at 1e6 points, more than the evaluation itself).
# The core checks the parameters before it writes, and a failed call drops the array.
FILL_EMPTY_FROM = 4096


class PointCore(Protocol):
    """A core curve that evaluates points (``BezierCore``, ``BSplineCore``, ``NURBSCore``)."""

    @property
    def dim(self) -> int: ...
    def point(self, u: float, extrapolate: bool) -> Floats: ...
    def evaluate(self, u: Floats, extrapolate: bool) -> Floats: ...
    def evaluate_into(self, u: Floats, out: Floats, extrapolate: bool) -> None: ...


class DerivativeCore(PointCore, Protocol):
    """A core curve that also evaluates derivatives (``BSplineCore``, ``NURBSCore``)."""

    def derivatives(self, u: Floats, nu: int, extrapolate: bool) -> Floats: ...
    def derivatives_into(self, u: Floats, nu: int, out: Floats, extrapolate: bool) -> None: ...


def check_out(out: Any, shape: tuple[int, ...]) -> None:
    """``out`` must be a writeable C-contiguous float64 array of ``shape``."""
    if not isinstance(out, np.ndarray) or out.dtype != np.float64:
        raise ShapeError(
            f"out must be a float64 numpy array, got {type(out).__name__}",
            argument="out",
            rule="dtype",
        )
    require_shape("out", out.shape, shape)
    if not (out.flags.c_contiguous and out.flags.writeable):
        raise ShapeError("out must be C-contiguous and writeable", argument="out", rule="layout")


def shape_result(values: Floats, shape: tuple[int, ...], scalar: bool) -> Floats:
    """``(m, dim)`` results in the parameters' shape (``dim`` dropped for scalar curves)."""
    if scalar:
        return values.reshape(shape)
    if len(shape) == 1:  # already (m, dim)
        return values
    return values.reshape((*shape, values.shape[-1]))


def points(
    core: PointCore, u: ArrayLike, scalar: bool, extrapolate: bool, out: Floats | None
) -> Floats:
    """The points of ``core`` at ``u``, in a new array or written into ``out``."""
    flat, shape = as_params(u)
    dim = int(core.dim)
    if out is None:
        if len(flat) < FILL_EMPTY_FROM:
            return shape_result(
                core.evaluate(flat, as_flag(extrapolate, "extrapolate")), shape, scalar
            )
        out = np.empty(shape if scalar else (*shape, dim))
    else:
        check_out(out, shape if scalar else (*shape, dim))
    core.evaluate_into(flat, out.reshape(len(flat), dim), as_flag(extrapolate, "extrapolate"))
    return out


def derivatives(
    core: DerivativeCore,
    u: ArrayLike,
    nu: int,
    scalar: bool,
    extrapolate: bool,
    out: Floats | None,
) -> Floats:
    """Derivatives ``0 .. nu`` of ``core`` at ``u``, ``(nu + 1,) + u.shape + (dim,)``."""
    flat, shape = as_params(u)
    k = as_count(nu, "nu")
    dim = int(core.dim)
    dims = shape if scalar else (*shape, dim)
    if out is None:
        if len(flat) < FILL_EMPTY_FROM:
            return core.derivatives(flat, k, as_flag(extrapolate, "extrapolate")).reshape(
                (k + 1, *dims)
            )
        out = np.empty((k + 1, *dims))
    else:
        check_out(out, (k + 1, *dims))
    core.derivatives_into(
        flat, k, out.reshape(k + 1, len(flat), dim), as_flag(extrapolate, "extrapolate")
    )
    return out


#: How a call continues the curve outside its domain: ``False`` (refused), ``True``
#: (the end pieces continue) or ``"periodic"`` (the curve repeats with its period).
Extrapolation = Union[bool, Literal["periodic"]]


def extrapolation_name(value: Any) -> str:
    """``False`` / ``True`` / ``"periodic"`` as ``"no"`` / ``"yes"`` / ``"periodic"``;
    anything else (a string such as ``"no"`` included) is refused."""
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, str) and value == "periodic":
        return "periodic"
    raise ParameterError(
        f"extrapolate must be False, True or 'periodic', got {value!r}",
        argument="extrapolate",
        rule="one_of",
        value=value,
    )


def wrapped(u: ArrayLike, start: float, end: float) -> Floats:
    """``u`` (any shape) wrapped into ``[start, end]``, in ``u``'s shape."""
    flat, shape = as_params(u)
    return np.asarray(_core.wrap_periodic(flat, float(start), float(end))).reshape(shape)


def resolve(core: Any, u: ArrayLike, extrapolate: Any) -> tuple[ArrayLike, bool]:
    """``(u, flag)`` for a core call that takes a bool: with ``"periodic"`` the
    parameters wrapped into the domain (``[0, 1]`` for a Bezier curve) and the flag
    ``False``; a closed curve's parameters are left to its own wrap."""
    name = extrapolation_name(extrapolate)
    if name != "periodic":
        return u, name == "yes"
    if bool(getattr(core, "periodic", False)):
        return u, False
    start, end = getattr(core, "domain", (0.0, 1.0))
    return wrapped(u, start, end), False
