"""Input checks shared by the public classes: arrays in, clear errors out.

Everything the user passes is checked here before it reaches the core, so that a
wrong rank, a ragged list or a negative degree gets a message that names the
argument, the rule and the values (the core checks the mathematics).
"""

from __future__ import annotations

import functools
import numbers
import operator
import warnings
from collections.abc import Callable
from typing import Any, TypeVar, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from .errors import (
    ControlPointError,
    CurveError,
    DegreeError,
    KnotError,
    ParameterError,
    ShapeError,
)

Floats = NDArray[np.float64]


_F64 = np.dtype(np.float64)


def as_float_array(value: ArrayLike, argument: str, error: type[CurveError]) -> Floats:
    """``value`` as a C-contiguous float64 array, or ``error`` naming ``argument``."""
    # The common case first, in a few attribute reads (a call on a few points is
    # otherwise dominated by these checks).
    if type(value) is np.ndarray and value.dtype is _F64:
        flags = value.flags
        if flags.c_contiguous and flags.aligned:
            return value
    try:
        array = np.asarray(value)
    except ValueError as exc:  # numpy refuses ragged nested sequences
        raise error(
            f"{argument} must be a rectangular array of numbers: rows have different lengths",
            argument=argument,
            rule="rectangular",
        ) from exc
    if array.size > _core.MAX_VALUES:  # a broadcast view of 1e12 values would copy 8 TB
        raise error(
            f"{argument} must hold at most {_core.MAX_VALUES} values, got {array.size}",
            argument=argument,
            rule="size_limit",
            value=array.size,
        )
    if array.dtype.kind == "O":  # Fractions, numpy scalars... or something that is no number
        array = _objects_as_floats(array, argument, error)
    require_real(array.dtype, argument, error)
    # asarray with order="C" keeps 0-d arrays 0-d (ascontiguousarray would make them 1-d);
    # it converts any byte order, precision and stride, and copies an array that is not
    # aligned (np.frombuffer at an odd offset), which the core cannot read in place.
    out = np.asarray(array, dtype=np.float64, order="C")
    return out if out.flags.aligned else out.copy()


def require_real(dtype: np.dtype[Any], argument: str, error: type[CurveError]) -> None:
    """Refuses a dtype that holds no real numbers (complex, bool, strings, objects)."""
    if dtype.kind not in "iuf":
        raise error(
            f"{argument} must hold real numbers, got dtype {dtype}",
            argument=argument,
            rule="real_numbers",
            value=str(dtype),
        )


def require_point_shape(shape: tuple[int, ...], dim: int, argument: str = "points") -> None:
    """Refuses query points whose last axis is not the curve's dimension."""
    if len(shape) == 0 or shape[-1] != dim:
        raise ShapeError(
            f"{argument} must have shape (..., {dim}) for a {dim}-D curve, got an array of "
            f"shape {shape}",
            argument=argument,
            rule="shape",
            value=shape,
        )


def _objects_as_floats(array: NDArray[Any], argument: str, error: type[CurveError]) -> Floats:
    """An object array of real numbers as float64, else ``error`` naming the first
    element that is not one (by its flat index, as the core names values)."""
    for index, item in enumerate(array.reshape(-1)):
        if isinstance(item, (bool, np.bool_)) or not isinstance(item, numbers.Real):
            raise error(
                f"{argument} must hold real numbers: {argument}[{index}] = {item!r} is not one",
                argument=argument,
                rule="real_numbers",
                value=item,
            )
    return array.astype(np.float64)


def shape_error(
    argument: str, wanted: str, shape: tuple[int, ...], rule: str = "shape"
) -> ShapeError:
    """The :class:`ShapeError` of ``argument``, an array of ``shape`` where ``wanted``
    (``"one-dimensional"``, ``"a scalar"``, ``"(n, 2) for a plane hull"``) was needed."""
    return ShapeError(
        f"{argument} must be {wanted}, got an array of shape {shape}",
        argument=argument,
        rule=rule,
        value=shape,
    )


def require_shape(
    argument: str, shape: tuple[int, ...], want: tuple[int, ...], what: str = "shape"
) -> None:
    """The :class:`ShapeError` (rule ``"shape"``) of an array ``argument`` of ``shape``
    where ``want`` was needed: "``argument`` must have ``what`` ``want``, got ``shape``"."""
    if shape != want:
        raise ShapeError(
            f"{argument} must have {what} {want}, got {shape}",
            argument=argument,
            rule="shape",
            value=shape,
        )


def as_points(
    value: ArrayLike,
    argument: str = "control_points",
    error: type[CurveError] = ControlPointError,
) -> tuple[Floats, bool]:
    """Points (control points; data points with ``error=ParameterError``) as a
    ``(n, dim)`` array, and whether they were scalars ``(n,)``."""
    array = as_float_array(value, argument, error)
    if array.ndim == 1:
        return np.ascontiguousarray(array.reshape(-1, 1)), True
    if array.ndim != 2:
        raise shape_error(argument, "(n_points, dim) or (n_points,)", array.shape)
    return array, False


def as_knots(value: ArrayLike) -> Floats:
    """Knot values as a 1-d float64 array."""
    return as_vector(value, "knots", KnotError)


def as_vector(value: ArrayLike, argument: str, error: type[CurveError]) -> Floats:
    """A one-dimensional float64 array (a list of new knots, of breaks...), never a
    flattened matrix: another rank is a :class:`ShapeError`."""
    array = as_float_array(value, argument, error)
    if array.ndim != 1:
        raise shape_error(argument, "one-dimensional", array.shape)
    return array


def as_params(value: ArrayLike, argument: str = "u") -> tuple[Floats, tuple[int, ...]]:
    """Parameters flattened to 1-d, with the shape to give back to the result."""
    if type(value) is float:  # one point: skip the array checks
        return np.array([value]), ()
    array = as_float_array(value, argument, ParameterError)
    if array.ndim == 1:
        return array, array.shape
    return array.reshape(-1), array.shape


# The largest count the core takes (a Rust usize); the largest degree any curve may have.
_USIZE_MAX = 2**64 - 1


def _non_negative_integer(value: Any, argument: str, error: type[CurveError], limit: int) -> int:
    """``value`` as an int in ``0 ..= limit``, else ``error`` naming the rule broken."""
    # A bool is an int to Python, never a count to a person; strings and floats
    # (even 3.0) are refused, not coerced (validation rejects, never repairs).
    count = None if isinstance(value, bool) else _index(value)
    if count is None or count < 0:
        shown = repr(value) if count is None else str(count)
        raise error(
            f"{argument} must be a non-negative integer, got {shown}",
            argument=argument,
            rule="non_negative_integer",
            value=value,
        )
    if count > limit:
        raise error(
            f"{argument} must be at most {limit}, got {count}",
            argument=argument,
            rule="size_limit",
            value=count,
        )
    return count


def _index(value: Any) -> int | None:
    try:
        return operator.index(value)
    except TypeError:
        return None


def as_degree(value: Any, argument: str = "degree") -> int:
    """A non-negative integer degree up to ``MAX_DEGREE``, else :class:`DegreeError`."""
    return _non_negative_integer(value, argument, DegreeError, _core.MAX_DEGREE)


def as_count(value: Any, argument: str, limit: int = _USIZE_MAX) -> int:
    """A non-negative integer count (``nu``, ``times``, ``n_control``...) up to
    ``limit`` (by default the largest the core can count), else :class:`ParameterError`.
    """
    return _non_negative_integer(value, argument, ParameterError, limit)


def as_flag(value: Any, argument: str) -> bool:
    """A bool flag (``periodic``, ``closed``, ``extrapolate``...): ``True``, ``False`` or
    a numpy bool, else :class:`ParameterError` (a string such as ``"no"`` is truthy, so
    coercing it would silently do the opposite of what was meant)."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise ParameterError(
        f"{argument} must be True or False, got {value!r}",
        argument=argument,
        rule="bool",
        value=value,
    )


def as_scalar(value: Any, argument: str) -> float:
    """A real scalar, else :class:`ParameterError`."""
    array = as_float_array(value, argument, ParameterError)
    if array.ndim != 0:
        raise shape_error(argument, "a scalar", array.shape, rule="scalar")
    return float(array)


def as_finite_scalar(value: Any, argument: str) -> float:
    """A finite real scalar, else :class:`ParameterError`."""
    x = as_scalar(value, argument)
    if not np.isfinite(x):
        raise ParameterError(
            f"{argument} must be finite, got {argument} = {x}",
            argument=argument,
            rule="finite",
            value=x,
        )
    return x


def as_domain(value: Any) -> tuple[float, float] | None:
    """``None`` or a pair ``(start, end)`` of floats."""
    if value is None:
        return None
    array = as_float_array(value, "domain", ParameterError)
    if array.shape != (2,):
        raise ShapeError(
            f"domain must be a pair (start, end), got {value!r}",
            argument="domain",
            rule="pair",
            value=value,
        )
    return float(array[0]), float(array[1])


def as_affine(matrix: ArrayLike, offset: ArrayLike | None, dim: int) -> tuple[Floats, Floats]:
    """An affine map's ``(out_dim, dim)`` matrix and ``(out_dim,)`` offset, checked."""
    m = as_float_array(matrix, "matrix", ParameterError)
    if m.ndim != 2 or m.shape[1] != dim:
        raise ShapeError(
            f"matrix must have shape (out_dim, {dim}), got {m.shape}",
            argument="matrix",
            rule="shape",
            value=m.shape,
        )
    o = np.zeros(m.shape[0]) if offset is None else as_float_array(offset, "offset", ParameterError)
    if o.shape != (m.shape[0],):
        raise ShapeError(
            f"offset must have shape ({m.shape[0]},), got {o.shape}",
            argument="offset",
            rule="shape",
            value=o.shape,
        )
    return m, o


def frozen(array: Floats) -> Floats:
    """A read-only view of a read-only copy of ``array``: curves are immutable values.

    numpy refuses to make a view writeable again when the array it views is read-only,
    and the copy owns its memory, so nothing can write into the curve's arrays by
    flipping flags (the arrays the core returns are views of a writeable buffer).
    """
    owner = np.array(array, dtype=np.float64, order="C", copy=True)
    owner.flags.writeable = False
    view = owner.view()
    view.flags.writeable = False
    return view


_Function = TypeVar("_Function", bound=Callable[..., Any])


def renamed_keyword(old: str, new: str) -> Callable[[_Function], _Function]:
    """Let callers still pass the keyword ``old`` for ``new``, with a DeprecationWarning.

    The derivative count was called ``order``, the word the notes use for
    ``degree + 1``; it is ``nu`` now, as in ``curve(u, nu)`` and scipy. Passing both
    names is a TypeError, as for any keyword given twice.
    """

    def rename(function: _Function) -> _Function:
        @functools.wraps(function)
        def call(*args: Any, **kwargs: Any) -> Any:
            if old in kwargs:
                if new in kwargs:
                    raise TypeError(
                        f"{function.__name__}() got {new}= and its deprecated name {old}="
                    )
                warnings.warn(
                    f"{function.__name__}({old}=...) is deprecated: the derivative count is "
                    f"called {new} ({old!r} means degree + 1 in the notes)",
                    DeprecationWarning,
                    stacklevel=2,
                )
                kwargs[new] = kwargs.pop(old)
            return function(*args, **kwargs)

        return cast(_Function, call)

    return rename
