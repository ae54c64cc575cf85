"""What every file format shares: reading a path safely, naming the place of a fault,
warning about content left unread, and writing a file only once it is complete."""

from __future__ import annotations

import os
import warnings
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from typing import Any, Union

import numpy as np

from ..curves import NURBS, Bezier, BSpline
from ..errors import CurveError, FormatError

Curve = Union[BSpline, Bezier, NURBS]

#: The largest file any reader accepts (as for the JSON format).
MAX_FILE_BYTES = 256 * 2**20


class SkippedContentWarning(UserWarning):
    """A file held content that knotwork does not read (text, images, meshes, blocks...).

    The message lists each kind with its count, so that nothing is dropped silently;
    ``.skipped`` holds the same as a ``{kind: count}`` dict.
    """

    def __init__(self, message: str, skipped: dict[str, int]) -> None:
        super().__init__(message)
        self.skipped = skipped


def check_readable(path: str | os.PathLike[str]) -> str:
    """The path as a str, once it names a readable file of at most MAX_FILE_BYTES.

    A missing file, a directory or no permission raise the OSError of ``open``, whose
    message names the path; a file too large is a FormatError.
    """
    name = os.fspath(path)
    with open(name, "rb") as f:
        f.seek(0, os.SEEK_END)
        size = f.tell()
    if size > MAX_FILE_BYTES:
        raise FormatError(
            f"{name}: path must name a file of at most {MAX_FILE_BYTES} bytes, got {size}",
            argument="path",
            rule="size_limit",
            value=size,
        )
    return name


def fault(name: str, where: str, message: str, rule: str, value: Any = None) -> FormatError:
    """The FormatError of content at ``where`` (an entity, an element) in file ``name``."""
    return FormatError(f"{name}: {where}: {message}", argument="path", rule=rule, value=value)


def peer_fault(name: str, library: str, exc: BaseException, rule: str) -> FormatError:
    """A FormatError for a file that the peer library could not parse (never its raw error)."""
    text = str(exc) or type(exc).__name__
    return FormatError(
        f"{name}: not a readable file ({library}: {type(exc).__name__}: {text})",
        argument="path",
        rule=rule,
        value=type(exc).__name__,
    )


def build(name: str, where: str, make: Callable[[], Curve]) -> Curve:
    """``make()``, with a curve rule it breaks reported as a FormatError at ``where``."""
    try:
        return make()
    except FormatError:
        raise
    except CurveError as exc:
        raise fault(name, where, str(exc), exc.rule or "curve", exc.value) from exc


def finite_points(name: str, where: str, field: str, values: Any, dim: int = 3) -> np.ndarray:
    """``values`` as a float array of shape (n, dim) with every entry finite."""
    try:
        a = np.asarray(values, dtype=float).reshape(-1, dim)
    except (TypeError, ValueError) as exc:
        raise fault(name, where, f"{field} must be numbers: {exc}", "numbers") from None
    bad = np.argwhere(~np.isfinite(a))
    if len(bad):
        i = int(bad[0][0])
        raise fault(name, where, f"{field}[{i}] must be finite, got {a[i].tolist()}", "finite", i)
    return a


def finite_numbers(name: str, where: str, field: str, values: Any) -> np.ndarray:
    """``values`` as a 1-d float array with every entry finite."""
    return finite_points(name, where, field, values, 1).reshape(-1)


def planar(points: np.ndarray) -> np.ndarray:
    """3-D points as 2-D ones when every z is 0 (a drawing in the plane), else as they are."""
    if points.shape[1] == 3 and not np.any(points[:, 2]):
        return np.ascontiguousarray(points[:, :2])
    return points


def warn_skipped(name: str, skipped: Iterable[str]) -> None:
    """One SkippedContentWarning listing what was not read, if anything."""
    counts = dict(Counter(skipped))
    if counts:
        listed = ", ".join(f"{n} x {kind}" for kind, n in sorted(counts.items()))
        warnings.warn(
            SkippedContentWarning(f"{name}: content not read: {listed}", counts), stacklevel=3
        )


def as_curves(value: Any) -> list[Curve]:
    """One curve or a non-empty sequence of curves, as a list."""
    if isinstance(value, (BSpline, Bezier, NURBS)):
        return [value]
    if isinstance(value, Sequence) and not isinstance(value, (str, bytes)):
        curves = list(value)
        if curves and all(isinstance(c, (BSpline, Bezier, NURBS)) for c in curves):
            return curves
    raise TypeError(
        "curve_or_curves must be a Bezier, BSpline or NURBS curve or a non-empty list of "
        f"them, got {type(value).__name__}"
    )


def need_dims(curves: Sequence[Curve], allowed: tuple[int, ...], fmt: str) -> None:
    """A FormatError for a curve of a dimension the format cannot hold."""
    for i, c in enumerate(curves):
        if np.asarray(c.control_points).ndim != 2 or c.dim not in allowed:
            dims = " or ".join(str(d) for d in allowed)
            raise FormatError(
                f"curve_or_curves[{i}] must be of dimension {dims} for {fmt}, got a "
                f"{'scalar' if np.asarray(c.control_points).ndim == 1 else c.dim}-D curve",
                argument="curve_or_curves",
                rule="dimension",
                value=i,
            )


def replace_atomically(path: str | os.PathLike[str], write: Callable[[str], None]) -> None:
    """``write(tmp)`` then a rename over ``path``: a failure leaves no half-written file."""
    target = os.fspath(path)
    tmp = f"{target}.tmp"
    try:
        write(tmp)
        os.replace(tmp, target)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_checked(path: str | os.PathLike[str], failure: str, write: Callable[[str], bool]) -> None:
    """``write(tmp)`` (a peer's writer, which answers False when it fails: then an
    OSError ``"{tmp}: {failure}"``), atomically as :func:`replace_atomically`."""

    def save(tmp: str) -> None:
        if not write(tmp):
            raise OSError(f"{tmp}: {failure}")

    replace_atomically(path, save)


def clamped_form(curve: Curve) -> tuple[int, np.ndarray, np.ndarray, np.ndarray | None]:
    """``(degree, knots, control_points, weights or None)`` of any curve (a Bezier on
    the knots ``0 (p + 1 times), 1 (p + 1 times)``); weights only when rational."""
    if isinstance(curve, Bezier):
        p = curve.degree
        return p, np.array([0.0] * (p + 1) + [1.0] * (p + 1)), curve.control_points, None
    weights = curve.weights if isinstance(curve, NURBS) and curve.is_rational else None
    return curve.degree, curve.knots, curve.control_points, weights


def from_parts(parts: Any) -> Curve:
    """The curve of a peer's :class:`knotwork.interop.SplineParts` (2-D when every z is
    0): a NURBS curve when the peer stores weights, else a B-spline."""
    points = np.asarray(parts.control_points, dtype=float)
    pts = planar(points) if points.ndim == 2 else points
    if parts.weights is None:
        return BSpline(parts.knots, pts, parts.degree, periodic=parts.periodic)
    return NURBS(parts.knots, pts, parts.degree, weights=parts.weights, periodic=parts.periodic)


def peer_curve_fault(name: str, where: str, exc: Exception) -> FormatError:
    """A FormatError at ``where`` for a curve the peer holds that knotwork cannot."""
    rule = exc.rule if isinstance(exc, CurveError) and exc.rule else "peer_curve"
    return fault(name, where, f"{type(exc).__name__}: {exc}", rule)


def from_peer(name: str, where: str, convert: Callable[[Any], Any], peer: Any) -> Curve:
    """The curve of the :class:`knotwork.interop.SplineParts` that ``convert`` makes of
    the peer's curve ``peer`` (at ``where`` in file ``name``); one knotwork cannot hold
    is a FormatError at ``where``."""
    try:
        return from_parts(convert(peer))
    except (CurveError, TypeError) as exc:
        raise peer_curve_fault(name, where, exc) from exc


def to_peers(curves: Sequence[Curve], fmt: str, convert: Callable[..., Any]) -> list[Any]:
    """Each curve as the 3-D peer curve ``convert(curve, dimension=3)`` makes (a 2-D
    curve at ``z = 0``), for a format ``fmt`` that holds 2-D and 3-D curves."""
    need_dims(curves, (2, 3), fmt)
    return converted(curves, lambda c: convert(c, dimension=3))


def converted(curves: Sequence[Curve], convert: Callable[[Curve], Any]) -> list[Any]:
    """Each curve through a peer converter; a curve the peer cannot hold is a
    FormatError naming its index (``curve_or_curves[i]``) and the converter's rule."""
    out = []
    for i, c in enumerate(curves):
        try:
            out.append(convert(c))
        except CurveError as exc:
            raise FormatError(
                f"curve_or_curves[{i}]: {exc}",
                argument="curve_or_curves",
                rule=exc.rule or "peer_curve",
                value=i,
            ) from exc
    return out
