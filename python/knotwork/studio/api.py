"""What the studio computes: a :class:`~knotwork.studio.models.CurveSpec` in, JSON-ready
dicts out, every number from knotwork.

Nothing here knows about HTTP: :mod:`knotwork.studio.server` wraps these functions.
Every invalid input raises a :class:`~knotwork.CurveError` whose message comes from
knotwork (or names the rule and the values, in its style); :func:`error_field` says
which control of the page it belongs next to, from the error's ``argument`` alone.
Every number is knotwork's: the curve, its knots, the de Boor / de Casteljau net, the
span's hull (``span_hull``), the Bezier segments (``to_beziers``), the basis, the edits.

Sampling: the curve is evaluated on a grid with the same number of parameters in
every non-empty knot span, the knots themselves included, so that a Bezier segment
is a contiguous range of the polyline and the grid stays fixed while points move.

Examples
--------
>>> from knotwork.studio.models import CurveSpec
>>> spec = CurveSpec(control_points=[[0, 0], [1, 2], [3, 2], [4, 0]], degree=2, t=0.25)
>>> out = curve_view(spec)
>>> out["knots"]["values"], out["construction"]["span"], out["construction"]["point"]
([0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0], 2, [1.0, 1.5])
"""

from __future__ import annotations

import json
import math
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Callable

import numpy as np
from numpy.typing import NDArray

from ..curves import NURBS, Bezier, BSpline
from ..errors import (
    ControlPointError,
    CurveError,
    DegreeError,
    KnotError,
    WeightError,
)
from ..io import to_dict
from ..knots import KnotVector
from ..knots import basis as basis_matrix
from ..notes import errata, symbolic
from . import mathml
from .models import MAX_DEGREE, CurveSpec, KnotType, LoadRequest
from .presets import NOTES_EIGHT

Floats = NDArray[np.float64]

__all__ = [
    "DEFAULT_SPEC",
    "Built",
    "build",
    "curve_of",
    "curve_view",
    "edit",
    "error_field",
    "load_text",
    "overflow_error",
    "save_document",
    "spec_from_curve",
    "symbolic_view",
]

#: The notes' figure: a cubic B-spline on 8 points is five cubic Bezier segments.
DEFAULT_SPEC = CurveSpec(
    kind="bspline",
    knot_type="clamped",
    degree=3,
    control_points=NOTES_EIGHT,
    t=0.3,
)

#: The highest degree whose exact polynomial is shown (beyond it the text is a wall).
SYMBOLIC_MAX_DEGREE = 12
#: The most basis samples returned (they cost n_basis * (degree + 1) numbers per span).
BASIS_SAMPLES = 1200

#: knotwork's argument names that are not the request's: the page's ``t`` sets ``u``;
#: a count of control points is the control points' field.
_ARGUMENT_FIELDS = {"u": "t", "n_control": "control_points", "points": "control_points"}


def error_field(exc: CurveError) -> str | None:
    """The request field a knotwork error belongs to (shown next to that control),
    from the error's ``argument`` alone (``knots[3]`` is the field ``knots``)."""
    argument = exc.argument
    if not isinstance(argument, str):
        return None
    name = re.split(r"[\[.]", argument, maxsplit=1)[0]
    name = _ARGUMENT_FIELDS.get(name, name)
    return name if name in CurveSpec.model_fields or name in LoadRequest.model_fields else None


@dataclass(frozen=True)
class Built:
    """A spec turned into curves.

    ``spline`` is always a B-spline (a Bezier curve as its clamped B-spline) and gives
    the knots and basis; ``stored_to_point[s]`` is the edited control point behind the
    B-spline's control point ``s`` (they differ for the notes' closed curve, whose
    first ``degree`` points repeat the last ones). With weights, ``rational`` is the
    ``knotwork.NURBS`` curve, which gives the rational de Boor net and basis itself.
    """

    spec: CurveSpec
    points: Floats
    bezier: Bezier | None
    spline: BSpline
    stored_to_point: np.ndarray[Any, np.dtype[np.int64]]
    weights: Floats | None
    rational: NURBS | None

    @property
    def degree(self) -> int:
        return self.spline.degree

    def evaluate(self, u: Floats) -> Floats:
        """Points of the curve (rational when weighted) at ``u``."""
        if self.rational is not None:
            return np.asarray(self.rational(u), dtype=np.float64).reshape(len(u), 2)
        curve: Bezier | BSpline = self.bezier if self.bezier is not None else self.spline
        return curve(u)


def closed_words(n: int, degree: int) -> str:
    """How the notes build a closed curve on ``n`` points, in their words and knotwork's.

    >>> print(closed_words(5, 3))  # doctest: +NORMALIZE_WHITESPACE
    closed periodic (the notes): P(u) = sum_{i=0}^{n} N_{0,k}((u - i) mod (n + 1)) p_i,
    0 <= u <= n + 1, here n + 1 = 5 points and order k = 4. knotwork stores the
    5 + 3 = 8 points p_2, p_3, p_4, p_0, ..., p_4 (the last p = 3 wrapped in front) on
    5 + 2*3 + 1 = 12 knots whose spacing repeats with the period: u_{i+5} - u_i is the
    same for every i. The first and last control points need not coincide.
    """
    p = degree
    front = ", ".join(f"p_{(s - p) % n}" for s in range(min(p + 1, n + p)))
    return (
        "closed periodic (the notes): P(u) = sum_{i=0}^{n} N_{0,k}((u - i) mod (n + 1)) p_i, "
        f"0 <= u <= n + 1, here n + 1 = {n} points and order k = {p + 1}. knotwork stores "
        f"the {n} + {p} = {n + p} points {front}, ..., p_{n - 1} (the last p = {p} wrapped "
        f"in front) on {n} + 2*{p} + 1 = {n + 2 * p + 1} knots whose spacing repeats with "
        f"the period: u_{{i+{n}}} - u_i is the same for every i. The first and last "
        "control points need not coincide."
    )


def _closed(points: Floats, degree: int, knots: Sequence[float] | None) -> BSpline:
    """The notes' closed curve on the distinct ``points``: uniform knots, or ``knots``
    (``n + 2 p + 1`` of them, spaced periodically) with the last ``p`` points wrapped."""
    n = len(points)
    if knots is None:
        return BSpline.closed(points, degree)
    if len(knots) != n + 2 * degree + 1:
        raise KnotError(
            f"a closed curve takes n_points + 2 degree + 1 = {n} + {2 * degree} + 1 = "
            f"{n + 2 * degree + 1} knots, got {len(knots)}: " + closed_words(n, degree),
            argument="knots",
            rule="knot_count",
            value=len(knots),
        )
    wrapped = points[(np.arange(n + degree) - degree) % n]
    return BSpline(knots, wrapped, degree, periodic=True)


def notes_erratum(knots: Sequence[float], points: Floats, degree: int) -> str | None:
    """What the lecture notes get wrong, if ``knots`` is one of their misprinted vectors
    or (with ``points`` whose first equals the last, on periodic knots) their "closed
    when first = last" (``knotwork.notes.errata.recognise``): the message saying what
    is right.

    >>> five = np.array([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], dtype=float)
    >>> print(notes_erratum([0, 0, 0, 0, 1, 2, 2, 2], five, 3))  # doctest: +ELLIPSIS
    (0, 0, 0, 0, 1, 2, 2, 2) is the lecture notes' printed ... (0, 0, 0, 0, 1, 2, 2, 2, 2)
    """
    found = errata.recognise(knots, len(points), degree, control_points=points.tolist())
    return None if found is None else found.message()


def _custom(knots: Sequence[float], points: Floats, degree: int, periodic: bool) -> BSpline:
    """``BSpline(knots, points, degree)``; a refusal of one of the notes' misprinted
    vectors says so, with the right one (the studio's knot field is where a student
    types the notes' vectors)."""
    try:
        return BSpline(knots, points, degree, periodic=periodic)
    except KnotError as exc:
        words = notes_erratum(knots, points, degree)
        if words is None:
            raise
        raise KnotError(
            f"{exc}. {words}", argument=exc.argument, rule=exc.rule, value=exc.value
        ) from exc


def build(spec: CurveSpec) -> Built:
    """The curves of ``spec``, or the knotwork error that says what is wrong."""
    points = np.asarray(spec.control_points, dtype=np.float64).reshape(-1, 2)
    n = len(points)
    bezier: Bezier | None = None
    if spec.kind == "bezier":
        if n - 1 > MAX_DEGREE:
            raise DegreeError(
                f"the studio draws Bezier curves up to degree {MAX_DEGREE} "
                f"({MAX_DEGREE + 1} points), got {n} points: use a B-spline",
                argument="degree",
                rule="size_limit",
                value=n - 1,
            )
        bezier = Bezier(points)
        spline = bezier.to_bspline()
        stored = np.arange(n, dtype=np.int64)
    else:
        p = spec.degree
        if spec.knot_type == "clamped":
            spline = BSpline.clamped(points, p)
        elif spec.knot_type == "unclamped":
            spline = BSpline.unclamped(points, p)
        elif spec.knot_type == "closed":
            spline = _closed(points, p, spec.knots)
        else:
            if spec.knots is None:
                raise KnotError(
                    f"knot_type 'custom' needs knots: {n} control points of degree {p} "
                    f"take n_control + degree + 1 = {n + p + 1} knots",
                    argument="knots",
                    rule="required",
                    value=None,
                )
            spline = _custom(spec.knots, points, p, spec.periodic)
        if spec.knot_type == "closed":
            stored = (np.arange(spline.n_control, dtype=np.int64) - p) % n
        else:
            stored = np.arange(n, dtype=np.int64)
    if spec.selected is not None and spec.selected >= n:
        raise ControlPointError(
            f"selected = {spec.selected} is not a control point: there are {n}, "
            f"numbered 0 .. {n - 1}",
            argument="selected",
            rule="index_in_range",
            value=spec.selected,
        )
    if spec.weights is None:
        return Built(spec, points, bezier, spline, stored, None, None)
    weights = np.asarray(spec.weights, dtype=np.float64)
    # knotwork checks the weights (count, positive) and says what is wrong
    if spec.knot_type == "closed" and bezier is None and spec.knots is None:
        rational = NURBS.closed(points, weights=weights, degree=spline.degree)
    elif spec.knot_type == "closed" and bezier is None:
        if len(weights) != n:  # before the wrap below, which would repeat a wrong count
            raise WeightError(
                f"weights must number one per control point: {n}, got {len(weights)}",
                argument="weights",
                rule="count",
                value=len(weights),
            )
        rational = NURBS(
            spline.knots, spline.control_points, weights=weights[stored], degree=p, periodic=True
        )
    else:
        rational = NURBS(
            spline.knots,
            spline.control_points,
            weights=weights,
            degree=spline.degree,
            periodic=spline.periodic,
        )
    return Built(spec, points, bezier, spline, stored, weights, rational)


#: Coordinates or weights beyond this size overflow float64 in products of two of them
#: (hull orientation, homogeneous coordinates), the studio's intermediate steps.
_LARGE = 2.0**500


def overflow_error(spec: CurveSpec) -> CurveError:
    """The error for a result float64 cannot hold (a number came out inf or NaN).

    The inputs are finite (the request models refuse others), so the arithmetic left
    float64's range: products of huge coordinates or weights overflow, and powers of
    tiny knot spans underflow to 0 / 0. The argument named is the one that did it.
    """
    points = np.abs(np.asarray(spec.control_points, dtype=np.float64))
    biggest = float(points.max())
    weights = np.asarray(spec.weights if spec.weights is not None else [1.0], dtype=np.float64)
    w_range = float(weights.max() / weights.min()) if np.all(weights > 0) else float("inf")
    rule = "the curve's points, hull and construction must stay within float64's range"
    if biggest > _LARGE or spec.knots is None:
        return ControlPointError(
            f"control_points: {rule}; got a coordinate of magnitude {biggest:.6g} "
            "(the result overflows: draw the curve at a smaller scale)",
            argument="control_points",
            rule="result_in_range",
            value=biggest,
        )
    if w_range > _LARGE:
        return WeightError(
            f"weights: {rule}; got weights spanning a ratio of {w_range:.6g}",
            argument="weights",
            rule="result_in_range",
            value=w_range,
        )
    knots = np.asarray(spec.knots, dtype=np.float64)
    gaps = np.diff(knots)
    gap = float(gaps[gaps > 0].min()) if np.any(gaps > 0) else 0.0
    return KnotError(
        f"knots: {rule}; got a knot span of {gap:.6g} (its powers underflow: "
        "spread the knots further apart)",
        argument="knots",
        rule="result_in_range",
        value=gap,
    )


# --------------------------------------------------------------------------------------
# Sampling
# --------------------------------------------------------------------------------------


def _grid(breaks: Floats, per: int) -> Floats:
    """``per`` equal steps in each interval of the increasing ``breaks``, all included."""
    t = np.arange(per, dtype=np.float64) / per
    lo, hi = breaks[:-1], breaks[1:]
    inner = (lo[:, None] + (hi - lo)[:, None] * t).ravel()
    # The breaks themselves exactly (lo + (hi - lo) * 0 is lo, but keep it explicit).
    inner[::per] = lo
    return np.concatenate([inner, breaks[-1:]])


def _per_interval(total: int, intervals: int) -> int:
    return max(4, -(-total // max(intervals, 1)))


def _ranges(u: Floats, intervals: Sequence[tuple[float, float]]) -> list[list[int]]:
    """``[start, stop)`` of the grid parameters in each closed interval."""
    out = []
    for lo, hi in intervals:
        start = int(np.searchsorted(u, lo, side="left"))
        stop = int(np.searchsorted(u, hi, side="right"))
        out.append([start, stop])
    return out


def _polynomial(built: Built) -> Bezier | BSpline:
    return built.bezier if built.bezier is not None else built.spline


def _span_hull(built: Built, u: float) -> Floats:
    """The hull of the span's control points, counter-clockwise (knotwork's ``span_hull``:
    indices into the curve's stored control points)."""
    curve: Bezier | BSpline = built.bezier if built.bezier is not None else built.spline
    hull: Floats = curve.control_points[curve.span_hull(u)]
    return hull


def _merge(intervals: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for lo, hi in sorted(intervals):
        if out and lo <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def _parameter(built: Built) -> float:
    a, b = built.spline.domain
    t = built.spec.t
    return b if t >= 1.0 else min(a + t * (b - a), b)


def _construction(built: Built, u: float) -> dict[str, Any]:
    p = built.degree
    knots = built.spline.knots
    # A weighted Bezier curve is a NURBS on one clamped span, where de Boor's algorithm
    # is de Casteljau's (the same ratios u : 1 - u).
    algorithm = "de_casteljau" if built.bezier is not None else "de_boor"
    if built.bezier is not None and built.rational is None:
        levels, span, uu = built.bezier.de_casteljau(u), p, u
    else:
        curve: BSpline | NURBS = built.rational if built.rational is not None else built.spline
        net = curve.de_boor(u)
        levels, span, uu = net.levels, net.span, net.u
    functions = list(range(span - p, span + 1))
    active = list(dict.fromkeys(int(built.stored_to_point[s]) for s in functions))
    at = np.array([uu], dtype=np.float64)
    row = (
        built.rational.rational_basis(at)
        if built.rational is not None
        else basis_matrix(knots, p, at)
    )[0, span - p : span + 1]
    try:
        slope = (built.rational if built.rational is not None else _polynomial(built))(uu, 1)
    except ControlPointError as exc:  # the derivative's points left float64's range
        raise overflow_error(built.spec) from exc
    return {
        "algorithm": algorithm,
        "u": float(uu),
        "t": built.spec.t,
        "span": int(span),
        "interval": [float(knots[span]), float(knots[span + 1])],
        "levels": [np.asarray(lv).tolist() for lv in levels],
        "point": np.asarray(levels[-1]).reshape(-1).tolist(),
        "active": active,
        "active_functions": functions,
        "hull": _span_hull(built, float(uu)).tolist(),
        "basis_values": row.tolist(),
        "function_points": [int(built.stored_to_point[s]) for s in functions],
        "basis_sum": math.fsum(row.tolist()),
        "derivative": np.asarray(slope).reshape(-1).tolist(),
    }


def _influence(built: Built, u: Floats) -> dict[str, Any] | None:
    i = built.spec.selected
    if i is None:
        return None
    a, b = built.spline.domain
    knots = built.spline.knots
    p = built.degree
    pieces = []
    for s in np.flatnonzero(built.stored_to_point == i):
        lo, hi = max(float(knots[s]), a), min(float(knots[s + p + 1]), b)
        if lo < hi:
            pieces.append((lo, hi))
    intervals = _merge(pieces)
    return {
        "point": i,
        "intervals": [[lo, hi] for lo, hi in intervals],
        "ranges": _ranges(u, intervals),
    }


def _basis(built: Built) -> dict[str, Any]:
    knots = built.spline.knots
    p = built.degree
    distinct = built.spline.knot_vector.distinct()
    per = _per_interval(min(built.spec.samples, BASIS_SAMPLES), len(distinct) - 1)
    u = _grid(distinct, per)
    rational = built.rational is not None
    # R_{i,p} = w_i N_{i,p} / sum_j w_j N_{j,p}, the NURBS's own (0 where every N is)
    dense = (
        built.rational.rational_basis(u)
        if built.rational is not None
        else basis_matrix(knots, p, u)
    )
    functions = []
    for i in range(dense.shape[1]):
        start = int(np.searchsorted(u, knots[i], side="left"))
        stop = int(np.searchsorted(u, knots[i + p + 1], side="right"))
        functions.append(
            {
                "index": i,
                "point": int(built.stored_to_point[i]),
                "start": start,
                "values": dense[start:stop, i].tolist(),
            }
        )
    return {
        "u": u.tolist(),
        "range": [float(knots[0]), float(knots[-1])],
        "degree": p,
        "rational": rational,
        "functions": functions,
    }


def _bezier_pieces(built: Built) -> list[Any]:
    """Each span's Bezier piece (knotwork's ``to_beziers``; the curve itself for a Bezier
    curve), rational where the curve is."""
    if built.bezier is not None:
        return [built.rational if built.rational is not None else built.bezier]
    curve: BSpline | NURBS = built.rational if built.rational is not None else built.spline
    return list(curve.to_beziers())


def _jumps_at(built: Built, breaks: Floats) -> list[bool]:
    """For each interior breakpoint, whether the curve may jump there: a knot of
    multiplicity ``degree + 1`` leaves it ``C^(p - r) = C^-1``, no continuity at all."""
    if built.bezier is not None:
        return []
    kv = built.spline.knot_vector
    mult = dict(zip(kv.distinct().tolist(), kv.multiplicities().tolist()))
    return [mult.get(float(b), 0) >= built.degree + 1 for b in breaks[1:-1]]


@dataclass
class Sampled:
    """The polyline the page draws and where each part of it lies.

    ``u`` and ``points`` run span by span; a breakpoint where the curve jumps appears
    twice, first with the left limit ``P(b-)`` (the span's Bezier piece at its end),
    then with the value ``P(b) = P(b+)``. ``spans[k]`` is span ``k``'s ``[start, stop)``
    in them, ``pieces`` the continuous runs of spans.
    """

    u: Floats
    points: Floats
    spans: list[list[int]]
    pieces: list[dict[str, Any]]
    jumps: list[dict[str, Any]]


def _sample(built: Built, breaks: Floats, per: int) -> Sampled:
    """The curve on ``per`` equal steps in each span, split where it jumps."""
    jumps = _jumps_at(built, breaks)
    ends = _bezier_pieces(built)
    grid = _grid(breaks, per)
    values = built.evaluate(grid)
    us: list[Floats] = []
    pts: list[Floats] = []
    spans: list[list[int]] = []
    runs: list[list[int]] = [[0, 0]]
    found: list[dict[str, Any]] = []
    size = 0
    for k in range(len(breaks) - 1):
        lo, hi = k * per, (k + 1) * per + 1
        seg_u, seg_p = grid[lo:hi].copy(), values[lo:hi].copy()
        jump = k < len(jumps) and jumps[k]
        if jump:  # the span's own end: the left limit, from its Bezier piece
            seg_p[-1] = np.asarray(ends[k].control_points[-1], dtype=np.float64)
        start = size if k == 0 or jumps[k - 1] else size - 1
        if start == size:
            us.append(seg_u)
            pts.append(seg_p)
        else:  # continuous: the break is shared with the previous span
            us.append(seg_u[1:])
            pts.append(seg_p[1:])
        size += len(us[-1])
        spans.append([start, size])
        runs[-1][1] = size
        if jump:
            found.append(
                {
                    "u": float(breaks[k + 1]),
                    "left": seg_p[-1].tolist(),
                    "right": values[hi - 1].tolist(),
                }
            )
            runs.append([size, size])
    u = np.concatenate(us)
    points = np.concatenate(pts)
    pieces = []
    for a, b in runs:
        run = points[a:b]
        pieces.append(
            {
                "interval": [float(u[a]), float(u[b - 1])],
                "range": [a, b],
                "start": run[0].tolist(),
                "end": run[-1].tolist(),
                # a piece that is one point (degree 0, or coincident control points)
                "isolated": bool(np.all(run == run[0])),
            }
        )
    return Sampled(u, points, spans, pieces, found)


def _segments(built: Built, breaks: Floats, sampled: Sampled) -> list[dict[str, Any]]:
    pieces = _bezier_pieces(built)
    return [
        {
            "interval": [float(breaks[k]), float(breaks[k + 1])],
            "range": sampled.spans[k],
            "control_points": np.asarray(piece.control_points).tolist(),
        }
        for k, piece in enumerate(pieces)
    ]


def _continuity(built: Built) -> list[dict[str, Any]]:
    """At each interior knot of multiplicity ``r`` the curve is ``C^(p - r)`` (the
    notes print ``C^(p - 1)``, which holds at simple knots only)."""
    if built.bezier is not None:
        return []
    a, b = built.spline.domain
    kv = built.spline.knot_vector
    p = built.degree
    return [
        {"u": float(u), "multiplicity": int(r), "order": p - int(r)}
        for u, r in zip(kv.distinct().tolist(), kv.multiplicities().tolist())
        if a < u < b
    ]


def _split(built: Built, u: float) -> list[list[list[float]]] | None:
    """The control polygons of the two halves of the curve split at ``u`` (knotwork's
    ``split``); none at the ends of the domain, where there is nothing to split."""
    a, b = built.spline.domain
    if not a < u < b:
        return None
    halves = _curve_object(built).split(u)
    return [np.asarray(h.control_points).tolist() for h in halves]


def _frame(built: Built, u: float) -> dict[str, Any] | None:
    """The unit tangent, unit normal and signed curvature at ``u`` (knotwork's
    ``tangent``, ``normal``, ``curvature``); none where the speed is 0 (no tangent)."""
    curve = _curve_object(built)
    try:
        tangent, normal = curve.tangent(u), curve.normal(u)
        kappa = float(curve.curvature(u))
    except CurveError:  # a stationary point: knotwork says the tangent is undefined
        return None
    values = [*tangent.tolist(), *normal.tolist(), kappa]
    if not all(math.isfinite(x) for x in values):
        return None
    return {"tangent": tangent.tolist(), "normal": normal.tolist(), "curvature": kappa}


def curve_view(spec: CurveSpec) -> dict[str, Any]:
    """Everything the page draws for ``spec`` (see :class:`~.models.CurveResponse`)."""
    start = time.perf_counter()
    built = build(spec)
    spline = built.spline
    breaks = spline.breakpoints
    per = _per_interval(spec.samples, len(breaks) - 1)
    sampled = _sample(built, breaks, per)
    u = sampled.u
    kv = spline.knot_vector
    u_now = _parameter(built)
    if spec.knot_type == "closed" and built.bezier is None:
        as_open = KnotVector.unclamped(len(built.points), spline.degree).values
    else:
        as_open = spline.knots
    out: dict[str, Any] = {
        "kind": spec.kind,
        "knot_type": spec.knot_type,
        "degree": spline.degree,
        "periodic": spline.periodic,
        "control_points": built.points.tolist(),
        "weights": None if built.weights is None else built.weights.tolist(),
        "curve": {"u": u.tolist(), "points": sampled.points.tolist()},
        "pieces": sampled.pieces,
        "jumps": sampled.jumps,
        "knots": {
            "values": spline.knots.tolist(),
            "distinct": kv.distinct().tolist(),
            "multiplicities": kv.multiplicities().tolist(),
            "domain": list(spline.domain),
            "breakpoints": breaks.tolist(),
            "knot_points": built.evaluate(breaks).tolist(),
            "as_open": as_open.tolist(),
            "implied": built.bezier is not None,
            "erratum": notes_erratum(spline.knots.tolist(), built.points, spline.degree)
            if spec.knot_type in ("custom", "unclamped") and built.bezier is None
            else None,
            "closed_rule": closed_words(len(built.points), spline.degree)
            if spec.knot_type == "closed" and built.bezier is None
            else None,
        },
        "segments": _segments(built, breaks, sampled),
        "construction": _construction(built, u_now),
        "continuity": _continuity(built),
        "split": _split(built, u_now),
        "frame": _frame(built, u_now),
        "influence": _influence(built, u),
        "basis": _basis(built) if spec.basis else None,
    }
    out["server_ms"] = (time.perf_counter() - start) * 1e3
    return out


# --------------------------------------------------------------------------------------
# The exact polynomial of the active span
# --------------------------------------------------------------------------------------


def _is_exact(x: float) -> bool:
    """Whether the float's binary value is the decimal it prints as (0.25 yes, 0.1 no)."""
    return Fraction(x) == Fraction(repr(x))


def _top_level_sum(text: str) -> bool:
    depth = 0
    for k, ch in enumerate(text):
        if ch in "({":
            depth += 1
        elif ch in ")}":
            depth -= 1
        elif depth == 0 and k > 0 and ch in "+-" and text[k - 1] == " ":
            return True
    return False


def _term(weight: str, point: str, latex: bool) -> str:
    if _top_level_sum(weight):
        weight = rf"\left({weight}\right)" if latex else f"({weight})"
    if weight == "1":
        return point
    return f"{weight}\\,{point}" if latex else f"{weight} {point}"


def _join(terms: list[str]) -> str:
    expr = terms[0]
    for t in terms[1:]:
        expr += f" - {t[1:]}" if t.startswith("-") else f" + {t}"
    return expr


def _q(x: Fraction) -> str:
    return str(x)


def _qtex(x: Fraction) -> str:
    if x.denominator == 1:
        return str(x.numerator)
    sign = "-" if x < 0 else ""
    return rf"{sign}\frac{{{abs(x.numerator)}}}{{{x.denominator}}}"


def _unavailable(span: int, interval: list[float], note: str) -> dict[str, Any]:
    return {
        "span": span,
        "interval": interval,
        "exact": False,
        "available": False,
        "note": note,
        "text": "",
        "latex": "",
        "mathml": None,
    }


def symbolic_view(spec: CurveSpec) -> dict[str, Any]:
    """``P(u)`` on the active span (the one holding ``u``) exactly, from
    :mod:`knotwork.symbolic`, with the span's basis functions.

    The weight polynomials depend only on the knots and the degree. Float knots are
    converted to fractions only when exact (``0.25``); otherwise the result is for
    the decimals the knots print as (``0.1`` read as ``1/10``) and says so.
    """
    built = build(spec)
    construction = _construction(built, _parameter(built))
    span, interval = construction["span"], construction["interval"]
    p = built.degree
    if p > SYMBOLIC_MAX_DEGREE:
        return _unavailable(
            span,
            interval,
            f"the exact polynomial is shown up to degree {SYMBOLIC_MAX_DEGREE}; "
            f"this curve has degree {p}",
        )
    notes = []
    if built.bezier is not None:
        pieces = symbolic.bezier_pieces(p)
        piece = pieces.pieces[0]
        roots: list[Fraction] = [Fraction(0), Fraction(1)]
        targets = list(range(p + 1))
        name = "B"
        local: tuple[Fraction, ...] = pieces.knots
        exact = True
    else:
        knots = built.spline.knots[span - p : span + p + 2]
        exact = all(_is_exact(float(x)) for x in knots)
        values: list[str | float] = [float(x) if exact else repr(float(x)) for x in knots]
        if not exact:
            odd = next(float(x) for x in knots if not _is_exact(float(x)))
            notes.append(
                f"shown for the knots as decimals: {odd!r} read as {Fraction(repr(odd))} "
                "(the float is only the binary number nearest to it)"
            )
        local_pieces = symbolic.curve_pieces(values, p)
        piece = local_pieces.pieces[0]
        local = local_pieces.knots
        roots = sorted(set(local))
        targets = [int(built.stored_to_point[s]) for s in range(span - p, span + 1)]
        name = "N"
    if built.weights is not None:
        notes.append(
            "the weights are not shown: the curve is sum w_i N_i p_i / sum w_i N_i with these N_i"
        )
    a, b = piece.interval
    last = interval[1] >= built.spline.domain[1]
    # Weights per control point (a closed curve's wrapped copies summed).
    by_point: dict[int, symbolic.Polynomial] = {}
    for r, target in enumerate(targets):
        w = piece.weights[r]
        by_point[target] = by_point[target] + w if target in by_point else w
    text_terms, tex_terms = [], []
    for target, w in by_point.items():
        if w.is_zero():
            continue
        wt = w.to_text(roots=roots, interval=(a, b))
        wl = w.to_latex(roots=roots, interval=(a, b))
        text_terms.append(_term(wt, f"p_{target}", False))
        tex_terms.append(_term(wl, f"p_{{{target}}}", True))
    right, right_tex = ("<=", r"\le") if last else ("<", "<")
    cond = f"for {_q(a)} <= u {right} {_q(b)}"
    cond_tex = rf"{_qtex(a)} \le u {right_tex} {_qtex(b)}"
    head = (
        f"Bezier curve of degree n = {p}, Bernstein form"
        if built.bezier is not None
        else f"span {span}: [u_{span}, u_{span + 1}), degree p = {p}, knots "
        f"({', '.join(_q(x) for x in local)})"
    )
    second = p + 1 if spec.notation == "order" else p
    lines = [head, f"P(u) = {_join(text_terms)}   {cond}"]
    tex = [rf"P(u) = {_join(tex_terms)}, \quad {cond_tex}"]
    for r in range(p + 1):
        index = r if built.bezier is not None else span - p + r
        w = piece.weights[r]
        lines.append(f"{name}_{{{index},{second}}}(u) = {w.to_text(roots=roots, interval=(a, b))}")
        tex.append(rf"{name}_{{{index},{second}}}(u) = {w.to_latex(roots=roots, interval=(a, b))}")
    first = 0 if built.bezier is not None else span - p
    return {
        "mathml": _mathml(piece.weights, targets, (a, b), last, (name, first, second)),
        "span": span,
        "interval": interval,
        "exact": exact,
        "available": True,
        "note": "; ".join(notes) or None,
        "text": "\n".join(lines),
        "latex": "\\begin{aligned}\n" + " \\\\\n".join(tex) + "\n\\end{aligned}",
    }


def _mathml(
    weights: Sequence[symbolic.Polynomial],
    targets: Sequence[int],
    interval: tuple[Fraction, Fraction],
    last: bool,
    names: tuple[str, int, int],
) -> dict[str, str]:
    """The span's curve as MathML: in ``u``, in ``t = (u - a) / (b - a)``, and as
    ``[t^p .. 1] M [points]^T``; ``names``: the basis letter, its first index and its
    second (degree or order)."""
    a, b = interval
    letter, first, second = names
    p = len(weights) - 1
    le, lt = "<mo>&#x2264;</mo>", "<mo>&lt;</mo>"
    right = le if last else lt

    def curve(head: str, polys: Sequence[symbolic.Polynomial], var: str) -> list[str]:
        """``head = (w) p_i`` and one row per further term, ``+ (w) p_i``."""
        by_point: dict[int, symbolic.Polynomial] = {}
        for w, target in zip(polys, targets):
            by_point[target] = by_point[target] + w if target in by_point else w
        terms = [
            f"<mrow><mo>(</mo>{mathml.poly(w, var)}<mo>)</mo></mrow>"
            f"<mo>&#x2062;</mo>{mathml.sub('p', f'<mn>{i}</mn>')}"
            for i, w in by_point.items()
            if not w.is_zero()
        ] or ["<mn>0</mn>"]
        indent = "<mspace width='2em'/><mo>+</mo>"
        return [f"{head}<mo>=</mo>{terms[0]}"] + [indent + t for t in terms[1:]]

    def basis_name(r: int, var: str) -> str:
        index = f"<mn>{first + r}</mn><mo>,</mo><mn>{second}</mn>"
        return f"{mathml.sub(letter, index)}<mo>(</mo><mi>{var}</mi><mo>)</mo>"

    def cond(lo: str, var: str, hi: str) -> str:
        return f"<mtext>for&#xA0;</mtext><mrow>{lo}{le}<mi>{var}</mi>{right}{hi}</mrow>"

    in_u = curve("<mi>P</mi><mo>(</mo><mi>u</mi><mo>)</mo>", weights, "u")
    in_u.append(cond(_signed_number(a), "u", _signed_number(b)))
    in_u += [f"{basis_name(r, 'u')}<mo>=</mo>{mathml.poly(w, 'u')}" for r, w in enumerate(weights)]
    in_t_polys = [mathml.local(w, a, b) for w in weights]
    t_def = (
        "<mi>t</mi><mo>=</mo><mfrac><mrow><mi>u</mi><mo>-</mo>"
        f"{_signed_number(a)}</mrow><mrow>{_signed_number(b)}<mo>-</mo>{_signed_number(a)}"
        "</mrow></mfrac>"
    )
    in_t = [t_def, cond("<mn>0</mn>", "t", "<mn>1</mn>"), *curve("<mi>P</mi>", in_t_polys, "t")]
    d, rows = mathml.matrix(in_t_polys, p)
    powers = ["<mn>1</mn>" if k == 0 else mathml.power("t", k) for k in range(p, -1, -1)]
    points = [[mathml.sub("p", f"<mn>{i}</mn>")] for i in targets]
    scale = "" if d == 1 else f"<mfrac><mn>1</mn><mn>{d}</mn></mfrac>"
    matrix = (
        f"<mi>P</mi><mo>=</mo>{mathml.table([powers])}<mo>&#x2062;</mo>{scale}"
        f"{mathml.table([[mathml.signed(x) for x in row] for row in rows], 'basis-matrix')}"
        f"<mo>&#x2062;</mo>{mathml.table(points)}"
    )
    return {
        "global": mathml.math_block(in_u, "the span's polynomial in u"),
        "local": mathml.math_block(in_t, "the span's polynomial in t"),
        "matrix": mathml.math_block([matrix], "the span's matrix form"),
        "matrix_scale": str(d),
    }


def _signed_number(q: Fraction) -> str:
    return mathml.number(q) if q >= 0 else f"<mrow><mo>-</mo>{mathml.number(q)}</mrow>"


# --------------------------------------------------------------------------------------
# Save, load, edit
# --------------------------------------------------------------------------------------


def _curve_object(built: Built) -> Any:
    if built.rational is not None:
        return built.rational
    return built.bezier if built.bezier is not None else built.spline


def curve_of(spec: CurveSpec) -> Bezier | BSpline | NURBS:
    """The knotwork curve ``spec`` describes (what the page draws and saves).

    >>> curve_of(CurveSpec(kind="bezier", control_points=[[0, 0], [1, 1]]))
    <Bezier degree=1 dim=2>
    """
    result: Bezier | BSpline | NURBS = _curve_object(build(spec))
    return result


def save_document(spec: CurveSpec) -> dict[str, Any]:
    """The save-format document of ``spec`` (knotwork.io.to_dict) and a file name."""
    built = build(spec)
    document = to_dict(_curve_object(built))
    if spec.name:
        document["name"] = spec.name
    stem = re.sub(r"[^A-Za-z0-9_.-]+", "-", spec.name or "curve").strip("-.") or "curve"
    return {
        "filename": f"{stem}.json",
        "document": document,
        "text": json.dumps(document, indent=2) + "\n",
    }


def _same(a: Floats, b: Floats) -> bool:
    return a.shape == b.shape and bool(np.array_equal(a, b))


def spec_from_curve(
    curve: Any,
    *,
    name: str | None = None,
    keep: CurveSpec | None = None,
    bezier: bool = False,
) -> CurveSpec:
    """The studio spec of a knotwork curve: the knot type recognised where it is one of
    the notes' uniform kinds, ``custom`` otherwise; ``bezier``: a NURBS on a Bezier
    curve's knots is the rational Bezier curve of its points."""
    weights = np.asarray(curve.weights, dtype=np.float64) if isinstance(curve, NURBS) else None
    points = np.asarray(curve.control_points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2:
        dim = 1 if points.ndim == 1 else points.shape[1]
        raise ControlPointError(
            f"the studio draws plane curves (dim 2); this curve has dim {dim}",
            argument="control_points",
            rule="dimension",
            value=dim,
        )
    rest: dict[str, Any] = {}
    if keep is not None:
        rest = {"t": keep.t, "samples": keep.samples, "name": keep.name}
    if name is not None:
        rest["name"] = name
    w = None if weights is None else weights.tolist()
    if isinstance(curve, Bezier) or bezier:
        n = len(points)
        degree = min(n - 1, MAX_DEGREE)
        return CurveSpec(
            kind="bezier", degree=degree, control_points=points.tolist(), weights=w, **rest
        )
    knots = np.asarray(curve.knots, dtype=np.float64)
    p = int(curve.degree)
    n = len(points)
    knot_type: KnotType = "custom"
    periodic = bool(getattr(curve, "periodic", False))
    closed_knots: list[float] | None = None
    if periodic:
        distinct = n - p
        # the notes' closed curve: the last p points wrapped in front (any periodic knots)
        if distinct >= 1 and _same(points[:p], points[distinct:]):
            knot_type, points = "closed", points[p:]
            if not _same(knots, KnotVector.closed(distinct, p).values):
                closed_knots = knots.tolist()
            if w is not None:
                w = w[p:]
    elif n >= p + 1:
        if _same(knots, KnotVector.clamped(n, p).values):
            knot_type = "clamped"
        elif _same(knots, KnotVector.unclamped(n, p).values):
            knot_type = "unclamped"
    return CurveSpec(
        kind="bspline",
        knot_type=knot_type,
        degree=p,
        control_points=points.tolist(),
        knots=knots.tolist() if knot_type == "custom" else closed_knots,
        periodic=periodic and knot_type == "custom",
        weights=w,
        **rest,
    )


def load_text(text: str) -> CurveSpec:
    """The spec of a saved curve's JSON text (knotwork.io.loads)."""
    from ..io import loads

    curve = loads(text)
    data = json.loads(text)
    name = data.get("name") if isinstance(data, dict) else None
    return spec_from_curve(curve, name=name if isinstance(name, str) else None)


def edit(op: str, spec: CurveSpec) -> CurveSpec:
    """The same curve in a new form: ``elevate`` (degree + 1) or ``insert_knot`` at ``u``."""
    built = build(spec)
    u = _parameter(built)
    ops: dict[str, Callable[[Any], Any]] = {
        "elevate": lambda c: c.elevate(),
        "insert_knot": lambda c: (c.to_bspline() if isinstance(c, Bezier) else c).insert_knot(u),
    }
    result = ops[op](_curve_object(built))
    # a rational Bezier curve elevated is still one (knotwork keeps it a NURBS)
    still_bezier = built.bezier is not None and op == "elevate"
    return spec_from_curve(result, keep=spec, bezier=still_bezier)
