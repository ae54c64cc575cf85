"""The notes' properties of a curve, each measured on the curve itself.

:func:`check` samples a :class:`~knotwork.Bezier` or :class:`~knotwork.BSpline` densely
and measures every property the lecture notes state for it: end-point interpolation,
end tangents, partition of unity, non-negativity, the continuity order at each knot,
the local support of each control point, the strong convex hull of each span,
variation diminishing and affine invariance. Each result is a :class:`CheckItem` with
the measured figure and a one-line explanation; :class:`Report` collects them and
prints them as a plain-text table, Markdown or HTML.

Tolerances
----------
Every comparison is explicit and can be changed by keyword:

``position_rtol`` (default ``1e-10``)
    Distances between points, divided by the curve's *extent* (the diagonal of the
    bounding box of its control points, 1 if that is 0). Evaluation by de Boor or
    de Casteljau uses only convex combinations, so the error is a few ulps times the
    degree; ``1e-10`` leaves room for degree 20 and for the affine map's condition.
``basis_atol`` (default ``1e-12``)
    Basis values are in ``[0, 1]``: partition of unity and non-negativity are
    absolute. Cox-de Boor's error is a few ulps per degree.
``derivative_rtol`` (default ``1e-8``)
    Derivatives of order ``k`` scale like ``extent / h**k`` (``h`` the span length)
    and lose digits with ``k``: each jump or tangent error is divided by
    ``max(|left|, |right|, extent / h**k)`` before it is compared (``h`` the longer of
    the two spans at the knot). A real jump is of order 1 in that measure; rounding
    stays below ``1e-12`` up to degree 10.

Local support uses no tolerance: each control point is moved far away (``1e100``
extents, so that even a basis value of ``(1/64)**11`` next to a knot moves the point)
and the curve is compared bit for bit. Outside its support a control point takes no
part in the evaluation at all, so nothing may change there; inside, every sample of
every span of the support must change.

Examples
--------
>>> import knotwork as kw
>>> from knotwork.notes.check import check
>>> report = check(kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3))
>>> report.passed
True
>>> report.item("end tangents").passed
True
>>> report.item("continuity at u = 1").details["continuity"]  # C^2
2
"""

from __future__ import annotations

import html
import math
import warnings
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..curves import NURBS, Bezier, BSpline
from ..curves import convex_hull_2d as hull_indices
from ..errors import ParameterError
from ..knots import basis as _basis
from .errata import erratum

Floats = NDArray[np.float64]

__all__ = [
    "BASIS_ATOL",
    "DERIVATIVE_RTOL",
    "POSITION_RTOL",
    "CheckItem",
    "Report",
    "check",
    "convex_hull_2d",
    "crossings",
    "hull_distance_2d",
]

POSITION_RTOL = 1e-10
"""Default tolerance on distances between points, relative to the curve's extent."""
BASIS_ATOL = 1e-12
"""Default absolute tolerance on basis values (partition of unity, non-negativity)."""
DERIVATIVE_RTOL = 1e-8
"""Default tolerance on derivatives, relative to ``max(|left|, |right|, extent / h**k)``."""

Curve = Union[Bezier, BSpline, NURBS]
#: What the checks run on: a non-periodic copy with the same knots, points (and weights).
Spline = Union[BSpline, NURBS]


# --------------------------------------------------------------------------- geometry


def convex_hull_2d(points: ArrayLike) -> Floats:
    """The convex hull of 2-D points, counter-clockwise: the core's hull
    (:func:`knotwork.curves.convex_hull_2d`, Andrew's monotone chain) as vertices.

    Collinear points on the boundary are dropped. Degenerate inputs give degenerate
    hulls: one point for coincident points, the two end points for collinear ones.

    Parameters
    ----------
    points : array_like, shape (n, 2)

    Returns
    -------
    ndarray, shape (h, 2)
        The hull's vertices, counter-clockwise, starting at the lowest-leftmost point,
        without repeating the first.

    Examples
    --------
    >>> from knotwork.notes.check import convex_hull_2d
    >>> convex_hull_2d([[0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 0]]).tolist()
    [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
    """
    pts = np.ascontiguousarray(np.asarray(points, dtype=np.float64).reshape(-1, 2))
    return pts[hull_indices(pts)]


def hull_distance_2d(hull: ArrayLike, points: ArrayLike) -> Floats:
    """How far each point lies outside a convex polygon (0 inside or on it).

    Parameters
    ----------
    hull : array_like, shape (h, 2)
        A counter-clockwise convex polygon, as :func:`convex_hull_2d` returns it (a
        single point or a segment are accepted).
    points : array_like, shape (m, 2)

    Returns
    -------
    ndarray, shape (m,)
        The Euclidean distance from each point to the polygon, 0 for points inside.

    Examples
    --------
    >>> from knotwork.notes.check import hull_distance_2d
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> hull_distance_2d(square, [[0.5, 0.5], [2, 0.5], [1, 1]]).tolist()
    [0.0, 1.0, 0.0]
    """
    h = np.asarray(hull, dtype=np.float64).reshape(-1, 2)
    q = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    if len(h) == 0:
        raise ValueError("hull must have at least one vertex")
    # Distance to the boundary: the nearest point on each edge (or the vertex).
    starts = h
    ends = np.roll(h, -1, axis=0) if len(h) > 1 else h
    edge = ends - starts
    length2 = np.einsum("ij,ij->i", edge, edge)
    rel = q[:, None, :] - starts[None, :, :]
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(length2 > 0, np.einsum("mij,ij->mi", rel, edge) / length2, 0.0)
    t = np.clip(t, 0.0, 1.0)
    nearest = starts[None, :, :] + t[..., None] * edge[None, :, :]
    dist = np.sqrt(((q[:, None, :] - nearest) ** 2).sum(axis=-1)).min(axis=1)
    if len(h) >= 3:
        # Inside when on the left of (or on) every counter-clockwise edge.
        side = edge[None, :, 0] * rel[..., 1] - edge[None, :, 1] * rel[..., 0]
        inside = (side >= 0).all(axis=1)
        dist = np.where(inside, 0.0, dist)
    return np.asarray(dist, dtype=np.float64)


def crossings(values: ArrayLike, *, closed: bool = False) -> int:
    """The number of sign changes in a sequence of signed distances to a line.

    ``values`` are the signed distances of a polyline's vertices (or of dense curve
    samples) to a line or hyperplane; each change of sign is one crossing. Exact
    zeros are skipped (a vertex on the line does not count by itself). With
    ``closed=True`` the sequence is cyclic: the last value is followed by the first.

    Examples
    --------
    >>> from knotwork.notes.check import crossings
    >>> crossings([1, -1, 2, 0, -3, 4])
    4
    >>> crossings([1, -1, 2, -3], closed=True)
    4
    """
    v = np.asarray(values, dtype=np.float64).reshape(-1)
    s = np.sign(v[v != 0])
    if len(s) == 0:
        return 0
    if closed:
        s = np.append(s, s[0])
    return int(np.count_nonzero(s[1:] != s[:-1]))


# --------------------------------------------------------------------------- report


@dataclass(frozen=True)
class CheckItem:
    """One property measured on one curve.

    Attributes
    ----------
    name : str
        The property, e.g. ``"continuity at u = 2"``.
    passed : bool
        Whether the measurement confirms the property. ``False`` for a property that
        does not apply to the curve (see ``applicable``).
    measured : float or str
        The measured figure: a deviation, a count, an interval, a continuity class.
    explanation : str
        One line: what was measured, against what, with which tolerance.
    applicable : bool
        ``False`` where the notes do not claim the property for this curve (end-point
        interpolation of an unclamped curve): such an item neither passes nor fails.
    tolerance : float or None
        The threshold the measured figure was compared with, where there is one.
    details : mapping
        Machine-readable results (the continuity ``order``, the support ``interval``...).
    """

    name: str
    passed: bool
    measured: float | str
    explanation: str
    applicable: bool = True
    tolerance: float | None = None
    details: Mapping[str, Any] = field(default_factory=dict)

    @property
    def status(self) -> str:
        """``"pass"``, ``"FAIL"`` or ``"n/a"``."""
        if not self.applicable:
            return "n/a"
        return "pass" if self.passed else "FAIL"

    def measured_text(self) -> str:
        """The measured figure as printed in the tables."""
        if isinstance(self.measured, str):
            return self.measured
        if isinstance(self.measured, (int, np.integer)):
            return str(self.measured)
        return f"{float(self.measured):.3g}"


@dataclass(frozen=True)
class Report:
    """The result of :func:`check`: one :class:`CheckItem` per measured property.

    ``report.passed`` is true when no applicable item failed; ``str(report)`` is a
    plain-text table, :meth:`to_markdown` a Markdown one, and Jupyter shows HTML.
    """

    curve: str
    items: tuple[CheckItem, ...]

    @property
    def passed(self) -> bool:
        """Whether every applicable item passed."""
        return all(item.passed for item in self.items if item.applicable)

    @property
    def failures(self) -> tuple[CheckItem, ...]:
        """The applicable items that failed."""
        return tuple(item for item in self.items if item.applicable and not item.passed)

    def item(self, name: str) -> CheckItem:
        """The item called ``name`` (``KeyError`` if there is none)."""
        for it in self.items:
            if it.name == name:
                return it
        raise KeyError(f"no check item named {name!r}; names: {[i.name for i in self.items]}")

    def select(self, prefix: str) -> tuple[CheckItem, ...]:
        """The items whose name starts with ``prefix`` (e.g. ``"local support"``)."""
        return tuple(item for item in self.items if item.name.startswith(prefix))

    def __iter__(self) -> Iterator[CheckItem]:
        return iter(self.items)

    def __len__(self) -> int:
        return len(self.items)

    def _rows(self) -> list[tuple[str, str, str, str]]:
        return [(i.status, i.name, i.measured_text(), i.explanation) for i in self.items]

    def _summary(self) -> str:
        n_fail = len(self.failures)
        n_na = sum(1 for i in self.items if not i.applicable)
        n_pass = len(self.items) - n_fail - n_na
        verdict = "all properties hold" if self.passed else f"{n_fail} FAILED"
        return f"{self.curve}: {verdict} ({n_pass} pass, {n_fail} fail, {n_na} n/a)"

    def to_text(self) -> str:
        """A plain-text table: status, property, measured figure, explanation."""
        head = ("status", "property", "measured", "explanation")
        rows = self._rows()
        widths = [max(len(r[c]) for r in [head, *rows]) for c in range(3)]
        lines = [self._summary(), ""]
        for r in [head, *rows]:
            lines.append("  ".join(r[c].ljust(widths[c]) for c in range(3)) + "  " + r[3])
            if r is head:
                lines.append("  ".join("-" * w for w in widths) + "  " + "-" * len(head[3]))
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.to_text()

    def to_markdown(self) -> str:
        """A Markdown table, with the summary line above it."""

        def cell(text: str) -> str:
            return text.replace("|", "\\|")

        lines = [
            f"**{cell(self._summary())}**",
            "",
            "| status | property | measured | explanation |",
            "|---|---|---|---|",
        ]
        lines += [f"| {' | '.join(cell(c) for c in r)} |" for r in self._rows()]
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        colours = {"pass": "#1a7f37", "FAIL": "#cf222e", "n/a": "#6e7781"}
        rows = "".join(
            f'<tr><td style="color:{colours[s]};font-weight:bold">{s}</td>'
            f"<td>{html.escape(n)}</td><td><code>{html.escape(m)}</code></td>"
            f"<td>{html.escape(e)}</td></tr>"
            for s, n, m, e in self._rows()
        )
        return (
            f"<p><b>{html.escape(self._summary())}</b></p>"
            "<table><thead><tr><th>status</th><th>property</th><th>measured</th>"
            f"<th>explanation</th></tr></thead><tbody>{rows}</tbody></table>"
        )


# --------------------------------------------------------------------------- helpers


def _points2d(curve: Curve) -> Floats:
    cp = np.asarray(curve.control_points, dtype=np.float64)
    return cp.reshape(len(cp), -1)


def _eval(curve: Curve, u: Floats) -> Floats:
    out = np.asarray(curve(u), dtype=np.float64)
    return out.reshape(len(u), -1)


def _weights(curve: Curve) -> Floats | None:
    return curve.weights if isinstance(curve, NURBS) else None


def _spline(
    knots: Floats, points: Floats, degree: int, weights: Floats | None, periodic: bool = False
) -> Spline:
    """A B-spline, or with ``weights`` a NURBS curve, on these knots and points."""
    if weights is None:
        return BSpline(knots, points, degree, periodic=periodic)
    return NURBS(knots, points, degree, weights=weights, periodic=periodic)


def _as_open_bspline(curve: Curve) -> Spline:
    """The curve as a non-periodic B-spline with the same knots and (2-D) control points.

    A closed curve stored on knots ``u_0 .. u_m`` with wrapped control points is, on its
    domain, the ordinary B-spline on the same data; this copy lets single control
    points move without breaking the wrap.
    """
    if isinstance(curve, Bezier):
        spline = curve.to_bspline()
        return BSpline(spline.knots, _points2d(curve), spline.degree)
    return _spline(curve.knots, _points2d(curve), curve.degree, _weights(curve))


def _extent(points: Floats) -> float:
    size = float(np.linalg.norm(np.ptp(points, axis=0))) if len(points) else 0.0
    return size if size > 0 else 1.0


def _fmt(x: float) -> str:
    return f"{x:g}"


def _norm(v: Floats) -> Floats:
    return np.asarray(np.sqrt((np.asarray(v) ** 2).sum(axis=-1)), dtype=np.float64)


def _spans(knots: Floats, degree: int, n_control: int) -> list[int]:
    """Indices ``j`` of the non-empty spans ``[u_j, u_{j+1})`` in the domain."""
    return [j for j in range(degree, n_control) if knots[j] < knots[j + 1]]


def _samples(knots: Floats, spans: Sequence[int], per_span: int) -> Floats:
    parts = [np.linspace(knots[j], knots[j + 1], per_span) for j in spans]
    return np.unique(np.concatenate(parts))


def _derivatives(spline: Spline, u: float, order: int) -> Floats:
    return np.asarray(spline.derivatives(u, order), dtype=np.float64).reshape(order + 1, -1)


def _left_derivatives(spline: Spline, span: int, order: int) -> Floats:
    """Derivatives at ``u_{span+1}`` of the polynomial of span ``span`` (left limits).

    The span's polynomial is the one-span B-spline on ``u_{span-p} .. u_{span+p+1}``
    and ``P_{span-p} .. P_span``; at the end of its domain its derivatives are the left
    limits (the last span is closed on the right).
    """
    p = spline.degree
    knots = spline.knots[span - p : span + p + 2]
    points = _points2d(spline)[span - p : span + 1]
    w = _weights(spline)
    piece = _spline(knots, points, p, None if w is None else w[span - p : span + 1])
    return _derivatives(piece, float(spline.knots[span + 1]), order)


def _rel(delta: Floats, scale: Floats) -> Floats:
    return np.asarray(_norm(delta) / np.maximum(scale, np.finfo(float).tiny))


def _ordinal(k: int) -> str:
    return {1: "1st", 2: "2nd", 3: "3rd"}.get(k, f"{k}th")


# --------------------------------------------------------------------------- the checks


def _end_points(
    curve: Curve, spline: Spline, clamped: tuple[bool, bool], extent: float, tol: float
) -> CheckItem:
    name = "end-point interpolation"
    if spline.degree > 0 and isinstance(curve, (BSpline, NURBS)) and curve.periodic:
        return _not_claimed(name, "a closed curve has no end points")
    if not any(clamped):
        why = "unclamped knots: the notes' periodic curve does not pass through its end points"
        return _not_claimed(name, why)
    a, b = spline.domain
    pts = _points2d(spline)
    ends = _eval(curve, np.array([a, b]))
    errors = []
    which = []
    if clamped[0]:
        errors.append(float(np.linalg.norm(ends[0] - pts[0])) / extent)
        which.append(f"|P({_fmt(a)}) - P_0|")
    if clamped[1]:
        errors.append(float(np.linalg.norm(ends[1] - pts[-1])) / extent)
        which.append(f"|P({_fmt(b)}) - P_{len(pts) - 1}|")
    return _worst_of(name, errors, f"max of {', '.join(which)} / extent", tol)


def _not_claimed(name: str, why: str) -> CheckItem:
    """The item of a property the notes do not claim for this curve (``applicable``
    False: it neither passes nor fails), saying ``why``."""
    return CheckItem(name, False, "n/a", why, False)


def _worst_of(name: str, errors: list[float], measured: str, tol: float) -> CheckItem:
    """The item of the largest of ``errors`` (each end's, say) against ``tol``."""
    err = max(errors)
    return CheckItem(
        name,
        err <= tol,
        err,
        f"{measured}, tolerance {tol:g}",
        tolerance=tol,
        details={"errors": tuple(errors)},
    )


def _end_tangents(
    curve: Curve, spline: Spline, clamped: tuple[bool, bool], extent: float, tol: float
) -> CheckItem:
    name = "end tangents"
    p = spline.degree
    if isinstance(curve, (BSpline, NURBS)) and curve.periodic:
        return _not_claimed(name, "a closed curve has no end points")
    if p == 0:
        return _not_claimed(name, "degree 0: the curve is piecewise constant")
    if not any(clamped):
        why = "unclamped knots: the end tangents are not p/(u_(p+1)-u_1)(P_1-P_0)"
        return _not_claimed(name, why)
    knots = spline.knots
    pts = _points2d(spline)
    n = len(pts)
    a, b = spline.domain
    errors: list[float] = []
    parts: list[str] = []
    if isinstance(curve, Bezier):
        hodograph = curve.derivative()
        measured = np.asarray(hodograph(np.array([0.0, 1.0])), dtype=np.float64)
        d_start, d_end = measured.reshape(2, -1)
        s_start = s_end = float(p)
        formulas = (f"{p}(P_1 - P_0)", f"{p}(P_n - P_(n-1))")
        note = " (the notes print P_1 - P_0: right direction, wrong length)"
    else:
        # Measured on the curve itself (at b the derivative is the left limit).
        d_start = _derivatives(curve, a, 1)[1]
        d_end = _derivatives(curve, b, 1)[1]
        s_start = p / float(knots[p + 1] - knots[1])
        s_end = p / float(knots[n + p - 1] - knots[n - 1])
        formulas = ("p/(u_(p+1)-u_1) (P_1-P_0)", "p/(u_(m-1)-u_(m-p-1)) (P_n-P_(n-1))")
        note = ""
        w = _weights(curve)
        if w is not None:
            # A rational curve's end derivative carries the weight ratio (The NURBS
            # Book, eq. 4.9): C'(a) = p / (u_(p+1) - u_1) w_1 / w_0 (P_1 - P_0).
            s_start *= float(w[1] / w[0])
            s_end *= float(w[-2] / w[-1])
            formulas = (f"{formulas[0]} w_1/w_0", f"{formulas[1]} w_(n-1)/w_n")
    spans = _spans(knots, p, n)
    h_start = float(knots[spans[0] + 1] - knots[spans[0]])
    h_end = float(knots[spans[-1] + 1] - knots[spans[-1]])
    if clamped[0]:
        expected = s_start * (pts[1] - pts[0])
        scale = max(float(np.linalg.norm(expected)), extent / h_start)
        errors.append(float(np.linalg.norm(d_start - expected)) / scale)
        parts.append(f"P'({_fmt(a)}) vs {formulas[0]}")
    if clamped[1]:
        expected = s_end * (pts[-1] - pts[-2])
        scale = max(float(np.linalg.norm(expected)), extent / h_end)
        errors.append(float(np.linalg.norm(d_end - expected)) / scale)
        parts.append(f"P'({_fmt(b)}) vs {formulas[1]}")
    return _worst_of(name, errors, f"{'; '.join(parts)}{note}, relative error", tol)


def _partition(spline: Spline, u: Floats, atol: float) -> tuple[CheckItem, CheckItem]:
    values = _basis(spline.knots, spline.degree, u)
    w = _weights(spline)
    name = "N"
    if w is not None:
        # The rational basis R_i = N_i w_i / sum_j N_j w_j (The NURBS Book, eq. 4.3).
        values = values * w / (values @ w)[..., None]
        name = "R"
    sums = values.sum(axis=-1)
    dev = float(np.abs(sums - 1.0).max())
    worst = float(u[int(np.argmax(np.abs(sums - 1.0)))])
    low = float(values.min())
    a, b = spline.domain
    unity = CheckItem(
        "partition of unity",
        dev <= atol,
        dev,
        f"max |sum_i {name}_i,{spline.degree}(u) - 1| over {len(u)} samples of "
        f"[{_fmt(a)}, {_fmt(b)}] incl. every knot (worst at u = {worst:g}), "
        f"tolerance {atol:g}",
        tolerance=atol,
    )
    nonneg = CheckItem(
        "non-negativity",
        low >= -atol,
        low,
        f"min {name}_i,{spline.degree}(u) over the same samples, must be >= -{atol:g}",
        tolerance=atol,
    )
    return unity, nonneg


#: The label of the notes' continuity erratum, which the explanations cite.
_CONTINUITY_ERRATUM = erratum("continuity").label


def _continuity_item(
    t: float,
    multiplicity: int,
    degree: int,
    left: Floats,
    right: Floats,
    h: float,
    extent: float,
    tol: float,
    name: str,
) -> CheckItem:
    jumps = []
    for k in range(degree + 1):
        scale = max(float(np.linalg.norm(left[k])), float(np.linalg.norm(right[k])), extent / h**k)
        jumps.append(float(np.linalg.norm(left[k] - right[k])) / scale)
    order = -1
    for k, jump in enumerate(jumps):
        if jump > tol:
            break
        order = k
    expected = degree - multiplicity
    if order == degree:
        measured = f"C^{degree}+"
        note = "the two pieces are one polynomial"
    elif order < 0:
        measured = "C^-1"
        note = f"the position jumps by {jumps[0]:.3g}"
    else:
        measured = f"C^{order}"
        note = f"the {_ordinal(order + 1)} derivative jumps by {jumps[order + 1]:.3g}"
    exp_text = f"C^{expected}" if expected >= 0 else "C^-1 (discontinuous)"
    if multiplicity == 1:
        rule = f"a simple knot: C^(p-1) = {exp_text}, the notes' C^(m-1) for degree m"
    else:
        rule = (
            f"multiplicity {multiplicity}: C^(p-r) = {exp_text}, not the notes' C^(m-1) = "
            f"C^{degree - 1} (erratum {_CONTINUITY_ERRATUM})"
        )
    return CheckItem(
        name,
        order >= min(expected, degree),
        measured,
        f"{rule}; {note} (relative, tolerance {tol:g})",
        tolerance=tol,
        details=_Details(
            knot=t,
            multiplicity=multiplicity,
            continuity=order,
            expected=expected,
            jumps=tuple(jumps),
        ),
    )


class _Details(dict[str, Any]):
    """A continuity item's ``details``: ``continuity`` (the ``k`` of ``C^k``) was called
    ``order``, the notes' word for degree + 1; the old key still reads, and warns."""

    def __missing__(self, key: str) -> Any:
        if key != "order":
            raise KeyError(key)
        warnings.warn(
            'details["order"] is deprecated: the continuity C^k is details["continuity"] '
            "(the notes' order is degree + 1)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self["continuity"]

    def get(self, key: str, default: Any = None) -> Any:  # through __missing__ too
        try:
            return self[key]
        except KeyError:
            return default


def _continuity(curve: Curve, spline: Spline, extent: float, tol: float) -> list[CheckItem]:
    p = spline.degree
    knots = spline.knots
    n = spline.n_control
    a, b = spline.domain
    interior = [float(t) for t in np.unique(knots) if a < t < b]
    items: list[CheckItem] = []
    if not interior and not (isinstance(curve, (BSpline, NURBS)) and curve.periodic):
        return [
            CheckItem(
                "continuity",
                False,
                "C^inf",
                "no interior knot: the curve is one polynomial piece",
                False,
            )
        ]
    for t in interior:
        first = int(np.searchsorted(knots, t, side="left"))
        last = int(np.searchsorted(knots, t, side="right")) - 1
        r = last - first + 1
        # Left limits from the polynomial of the span before t; right limits from the
        # curve itself (its derivatives at a knot are the ones from the right).
        left = _left_derivatives(spline, first - 1, p)
        right = _derivatives(curve if isinstance(curve, BSpline) else spline, t, p)
        h = max(float(knots[first] - knots[first - 1]), float(knots[last + 1] - knots[last]))
        items.append(
            _continuity_item(t, r, p, left, right, h, extent, tol, f"continuity at u = {t:.12g}")
        )
    if isinstance(curve, (BSpline, NURBS)) and curve.periodic:
        # The seam of a closed curve: the end of the domain meets its start.
        spans = _spans(knots, p, n)
        left = _left_derivatives(spline, spans[-1], p)
        right = _derivatives(spline, a, p)
        h = max(
            float(knots[spans[-1] + 1] - knots[spans[-1]]),
            float(knots[spans[0] + 1] - knots[spans[0]]),
        )
        # A closed curve's knot spacing wraps: the seam's multiplicity is the one at a.
        r = int(np.count_nonzero(knots == a))
        items.append(
            _continuity_item(
                a,
                r,
                p,
                left,
                right,
                h,
                extent,
                tol,
                f"continuity at the seam u = {a:.12g} = {b:.12g}",
            )
        )
    return items


def _merge(intervals: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
    """Sorted intervals with the touching or overlapping ones joined."""
    merged: list[tuple[float, float]] = []
    for lo, hi in sorted(intervals):
        if merged and lo <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(hi, merged[-1][1]))
        else:
            merged.append((lo, hi))
    return merged


def _interval_text(intervals: Sequence[tuple[float, float]]) -> str:
    if not intervals:
        return "nowhere"
    return " u ".join(f"[{_fmt(lo)}, {_fmt(hi)}]" for lo, hi in intervals)


def _local_support(
    curve: Curve, spline: Spline, spans: Sequence[int], u: Floats, extent: float
) -> list[CheckItem]:
    p = spline.degree
    knots = spline.knots
    pts = _points2d(spline)
    a, b = spline.domain
    periodic = isinstance(curve, (BSpline, NURBS)) and curve.periodic
    base = _eval(curve, u)
    # The span of each sample (the domain's end belongs to the last span).
    span_of = np.searchsorted(knots, u, side="right") - 1
    span_of = np.minimum(span_of, spans[-1])
    # A far move makes even a tiny N_i(u) (e.g. (1/64)^11 next to a knot) change the
    # evaluated point; where N_i(u) = 0 the point takes no part and nothing changes.
    delta = min(1e100 * extent, 1e300)
    # Which stored control points move together: one each, or for a closed curve a
    # point of the closed polygon and its wrapped copies (stored k and k + period).
    if periodic:
        period = len(pts) - p
        groups = [(j, [k for k in range(len(pts)) if (k - p) % period == j]) for j in range(period)]
    else:
        groups = [(i, [i]) for i in range(len(pts))]
    items: list[CheckItem] = []
    for j, stored in groups:
        moved = pts.copy()
        moved[stored] = moved[stored] + delta
        if isinstance(curve, Bezier):
            other: Curve = Bezier(moved)
        else:
            other = _spline(knots, moved, p, _weights(curve), periodic)
        changed = (_eval(other, u) != base).any(axis=1)
        # Measured: the spans on which the curve moved, and whether it moved at every
        # sample inside them (N_i is a non-zero polynomial there, so it must).
        moved_spans = sorted({int(s) for s in span_of[changed]})
        partial = [
            s
            for s in moved_spans
            if not changed[(span_of == s) & (u > knots[s]) & (u < knots[s + 1])].all()
        ]
        measured = _merge([(float(knots[s]), float(knots[s + 1])) for s in moved_spans])
        predicted = [(float(knots[k]), float(knots[k + p + 1])) for k in stored]
        clipped = _merge(
            [(max(lo, a), min(hi, b)) for lo, hi in predicted if max(lo, a) < min(hi, b)]
        )
        formula = ", ".join(
            f"[u_{k}, u_{k + p + 1}) = [{_fmt(lo)}, {_fmt(hi)})"
            for k, (lo, hi) in zip(stored, predicted)
        )
        if clipped != _merge(predicted):
            formula += f", in the domain {_interval_text(clipped)}"
        if periodic:
            formula += f" (stored points {', '.join(map(str, stored))})"
        note = f"; but not everywhere in span(s) {partial}" if partial else ""
        items.append(
            CheckItem(
                f"local support of P_{j}",
                measured == clipped and not partial,
                _interval_text(measured),
                f"moving P_{j} changes the curve at {int(changed.sum())} of {len(u)} "
                f"samples, on the spans measured{note}; predicted {formula}",
                details={
                    "interval": measured[0] if len(measured) == 1 else None,
                    "intervals": tuple(measured),
                    "predicted": tuple(predicted),
                    "spans": tuple(moved_spans),
                },
            )
        )
    return items


def _convex_hull(
    curve: Curve, spline: Spline, spans: Sequence[int], per_span: int, extent: float, tol: float
) -> list[CheckItem]:
    p = spline.degree
    knots = spline.knots
    pts = _points2d(spline)
    dim = pts.shape[1]
    items: list[CheckItem] = []
    for j in spans:
        lo, hi = float(knots[j]), float(knots[j + 1])
        u = np.linspace(lo, hi, per_span)
        if j != spans[-1] or (isinstance(curve, (BSpline, NURBS)) and curve.periodic):
            u = u[:-1]  # u_{j+1} belongs to the next span (on a closed curve, b is a)
        values = _eval(curve, u)
        local = pts[j - p : j + 1]
        if dim == 2:
            hull = convex_hull_2d(local)
            err = float(hull_distance_2d(hull, values).max()) / extent
            how = "distance of the samples outside the hull"
        elif dim == 1:
            below = local.min() - values[:, 0]
            above = values[:, 0] - local.max()
            err = float(max(0.0, below.max(), above.max())) / extent
            how = "distance of the samples outside [min P_i, max P_i]"
        else:
            # Barycentric argument: P(u) = sum N_i(u) P_i over i = j-p..j only, with
            # N_i >= 0 and sum 1, so P(u) is a convex combination of those points.
            nb = _basis(knots, p, u)
            outside = np.delete(nb, np.s_[j - p : j + 1], axis=1)
            inner = nb[:, j - p : j + 1]
            residual = _norm(values - inner @ local).max() / extent
            err = float(
                max(
                    float(np.abs(outside).max(initial=0.0)),
                    float(max(0.0, -inner.min())),
                    float(np.abs(inner.sum(axis=1) - 1).max()),
                    residual,
                )
            )
            how = "convexity of the weights N_(j-p..j) and the residual |P(u) - sum N_i P_i|"
        items.append(
            CheckItem(
                f"convex hull of span [{_fmt(lo)}, {_fmt(hi)}]",
                err <= tol,
                err,
                f"the piece lies in the hull of P_{j - p}..P_{j}: {how} / extent, "
                f"tolerance {tol:g}",
                tolerance=tol,
                details={"span": j, "points": (j - p, j)},
            )
        )
    return items


def _directions(dim: int) -> Floats:
    if dim == 1:
        return np.ones((1, 1))
    if dim == 2:
        angles = np.linspace(0.0, math.pi, 12, endpoint=False) + 0.1
        return np.column_stack([np.cos(angles), np.sin(angles)])
    rng = np.random.default_rng(12345)
    normals = np.vstack([np.eye(dim), rng.normal(size=(12, dim))])
    return np.asarray(normals / _norm(normals)[:, None])


def _snap(values: Floats, zero: float) -> Floats:
    return np.where(np.abs(values) <= zero, 0.0, values)


def _variation(curve: Curve, spline: Spline, u: Floats) -> CheckItem:
    pts = _points2d(spline)
    closed = isinstance(curve, (BSpline, NURBS)) and curve.periodic
    if closed:
        period = spline.n_control - spline.degree
        polygon = pts[:period]  # one period of the wrapped points: the closed polygon
    else:
        polygon = pts
    values = _eval(curve, u)
    zero = 1e-12 * _extent(pts)
    worst = -math.inf
    worst_line = (0, 0)
    n_lines = 0
    for normal in _directions(pts.shape[1]):
        proj = polygon @ normal
        levels = np.unique(proj)
        # One line between each two consecutive vertices' projections: every way a
        # line can cut the polygon, none through a vertex. Not halfway: the knot points
        # of a quadratic are edge midpoints, and a line through one would count
        # rounding noise as crossings. Values within rounding of the line count as on
        # it (skipped), so a touch is never a crossing.
        for c in levels[:-1] + 0.381966 * np.diff(levels):
            n_poly = crossings(_snap(proj - c, zero), closed=closed)
            n_curve = crossings(_snap(values @ normal - c, zero), closed=closed)
            n_lines += 1
            if n_curve - n_poly > worst:
                worst = n_curve - n_poly
                worst_line = (n_curve, n_poly)
    kind = {1: "levels", 2: "lines"}.get(pts.shape[1], "hyperplanes")
    if n_lines == 0:
        return CheckItem(
            "variation diminishing",
            True,
            0.0,
            "all control points project to one value: no line cuts the polygon",
        )
    return CheckItem(
        "variation diminishing",
        worst <= 0,
        float(worst),
        f"max (curve - polygon) crossings over {n_lines} {kind}; worst: curve "
        f"{worst_line[0]} vs {'closed ' if closed else ''}polygon {worst_line[1]}; must be <= 0",
        details={"lines": n_lines, "worst": worst_line},
    )


def _affine(curve: Curve, spline: Spline, u: Floats, tol: float) -> CheckItem:
    pts = _points2d(spline)
    dim = pts.shape[1]
    rng = np.random.default_rng(2024)
    matrix = np.eye(dim) + 0.5 * rng.normal(size=(dim, dim))
    shift = rng.normal(size=dim) * _extent(pts)
    moved = pts @ matrix.T + shift
    if isinstance(curve, Bezier):
        other: Curve = Bezier(moved)
    else:
        other = _spline(curve.knots, moved, curve.degree, _weights(curve), curve.periodic)
    expected = _eval(curve, u) @ matrix.T + shift
    err = float(_norm(_eval(other, u) - expected).max()) / _extent(moved)
    return CheckItem(
        "affine invariance",
        err <= tol,
        err,
        f"max |curve(A p + b) - (A curve(p) + b)| / extent over {len(u)} samples, "
        f"a fixed random A (cond {np.linalg.cond(matrix):.3g}), tolerance {tol:g}",
        tolerance=tol,
    )


#: The most samples per span (each costs an evaluation and a hull test per item).
MAX_SAMPLES_PER_SPAN = 100_000


def _check_samples(value: object) -> int:
    """``samples_per_span`` as given: an integer in 2 .. MAX_SAMPLES_PER_SPAN, never
    coerced (``"5"`` or ``2.7`` is refused, not read as 5 or 2)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ParameterError(
            f"samples_per_span must be an integer, got {type(value).__name__} {value!r}",
            argument="samples_per_span",
            rule="type",
            value=repr(value),
        )
    if not 2 <= int(value) <= MAX_SAMPLES_PER_SPAN:
        raise ParameterError(
            f"samples_per_span must be in 2 .. {MAX_SAMPLES_PER_SPAN}, got {int(value)}",
            argument="samples_per_span",
            rule="in_range",
            value=int(value),
        )
    return int(value)


def _check_tolerance(name: str, value: object) -> None:
    """A tolerance is a finite number >= 0: NaN compares false with every error, so it
    made a valid curve fail; a negative one fails every item."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(
            f"{name} must be a number, got {type(value).__name__} {value!r}",
            argument=name,
            rule="type",
            value=repr(value),
        )
    if not (math.isfinite(value) and value >= 0):
        raise ParameterError(
            f"{name} must be finite and >= 0, got {float(value)!r}",
            argument=name,
            rule="finite_non_negative",
            value=float(value),
        )


def check(
    curve: Curve,
    *,
    samples_per_span: int = 65,
    position_rtol: float = POSITION_RTOL,
    basis_atol: float = BASIS_ATOL,
    derivative_rtol: float = DERIVATIVE_RTOL,
) -> Report:
    """Measure the notes' properties on ``curve``.

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
        Any degree and dimension (a NURBS curve's basis is the rational one); a closed
        curve is checked on its stored (wrapped) control points, with a closed control
        polygon for variation diminishing.
    samples_per_span : int, optional
        Parameters per non-empty knot span, both ends included; every knot of the
        domain is a sample.
    position_rtol, basis_atol, derivative_rtol : float, optional
        The tolerances, see the module documentation.

    Returns
    -------
    Report
        The items, in the notes' order: end-point interpolation, end tangents,
        partition of unity, non-negativity, continuity at each interior knot, local
        support of each control point, convex hull of each span, variation
        diminishing, affine invariance.

    Examples
    --------
    >>> import knotwork as kw
    >>> from knotwork.notes.check import check
    >>> r = check(kw.BSpline.unclamped([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3))
    >>> r.passed, r.item("end-point interpolation").status
    (True, 'n/a')
    >>> r.item("local support of P_1").details["interval"]
    (3.0, 5.0)
    """
    if not isinstance(curve, (Bezier, BSpline, NURBS)):
        raise TypeError(
            f"curve must be a Bezier or a BSpline or a NURBS curve, got {type(curve).__name__}"
        )
    per_span = _check_samples(samples_per_span)
    for name, value in (
        ("position_rtol", position_rtol),
        ("basis_atol", basis_atol),
        ("derivative_rtol", derivative_rtol),
    ):
        _check_tolerance(name, value)
    spline = _as_open_bspline(curve)
    p = spline.degree
    knots = spline.knots
    n = spline.n_control
    pts = _points2d(spline)
    extent = _extent(pts)
    spans = _spans(knots, p, n)
    u = _samples(knots, spans, per_span)
    a, b = spline.domain
    periodic = isinstance(curve, (BSpline, NURBS)) and curve.periodic
    if periodic:
        # On a closed curve u = b is u = a again (a degree-0 curve jumps there).
        u = u[u < b]
    clamped = (
        not periodic and bool(np.all(knots[1 : p + 1] == a)),
        not periodic and bool(np.all(knots[n : n + p] == b)),
    )
    items: list[CheckItem] = [
        _end_points(curve, spline, clamped, extent, position_rtol),
        _end_tangents(curve, spline, clamped, extent, derivative_rtol),
        *_partition(spline, u, basis_atol),
        *_continuity(curve, spline, extent, derivative_rtol),
        *_local_support(curve, spline, spans, u, extent),
        *_convex_hull(curve, spline, spans, per_span, extent, position_rtol),
        _variation(curve, spline, u),
        _affine(curve, spline, u, position_rtol),
    ]
    return Report(repr(curve), tuple(items))
