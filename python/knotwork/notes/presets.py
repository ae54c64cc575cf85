"""The curves of the notes' figures and exercises, by name: the tour draws them, the studio
opens them.

Each :class:`Preset` holds a curve as the studio's request describes it (the fields of
``knotwork.studio.models.CurveSpec``: ``kind``, ``knot_type``, ``degree``,
``control_points``, ``knots``, ``t``, ``selected``), and ``studio``, the name of the
studio's own preset (``knotwork.studio.presets``) that shows the same construction live:
the studio opens it at ``#preset=NAME`` (:meth:`Preset.url`), and each figure of the
tour links there.

Examples
--------
>>> from knotwork.notes.presets import PRESETS
>>> PRESETS["eight"].curve().knots.tolist()
[0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.0, 5.0, 5.0]
>>> PRESETS["eight"].url()
'http://127.0.0.1:8765/#preset=cubic-8-points'
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Union
from urllib.parse import quote

from knotwork.curves import Bezier, BSpline
from knotwork.errors import ParameterError

__all__ = ["PRESETS", "STUDIO_URL", "Preset", "preset"]

#: Where ``knotwork studio --port 8765`` serves the studio: the links' default base.
STUDIO_URL = "http://127.0.0.1:8765/"

#: The control points of the tour (integers: the exact pieces evaluate exactly).
QUADRATIC = [[0, 0], [1, 2], [3, 0]]
CUBIC = [[0, 0], [1, 2], [3, 3], [4, 0]]
EIGHT = [[0, 0], [1, 2], [2, 3], [4, 2], [5, 0], [7, 0], [8, 2], [9, 3]]
SIX = [[0, 0], [3, -1], [5, 1], [4, 4], [1, 4], [-1, 2]]
TEN = [[0, 0], [1, 3], [2, 4], [3, 1], [4, 0], [5, 2], [6, 4], [7, 3], [8, 0], [9, 1]]
#: Twelve points with a narrow "neck" between P_4 and P_5 (the notes' degree 11 figure).
NECK = [
    [0, 0],
    [0, 3],
    [2, 5],
    [4, 5],
    [5, 3],
    [5, 1],
    [6, 0],
    [8, 0],
    [9, 2],
    [9, 5],
    [11, 6],
    [13, 5],
]
#: The control points of each worked exercise's figure, by its number of points.
EXERCISE_POINTS = {
    3: [[0, 0], [2, 4], [4, 0]],
    4: [[0, 0], [1, 3], [3, 3], [4, 0]],
    5: [[0, 0], [1, 3], [3, 4], [5, 2], [6, 0]],
}

Curve = Union[Bezier, BSpline]


@dataclass(frozen=True)
class Preset:
    """A named curve: ``spec`` is the studio's request for it."""

    name: str
    title: str
    spec: Mapping[str, Any] = field(default_factory=dict)
    studio: str = ""

    def curve(self) -> Curve:
        """The curve itself, built by the library as the studio builds it."""
        s = self.spec
        points = s["control_points"]
        if s.get("kind") == "bezier":
            return Bezier(points)
        degree = int(s["degree"])
        kind = s.get("knot_type", "clamped")
        if kind == "custom":
            return BSpline(s["knots"], points, degree)
        if kind == "unclamped":
            return BSpline.unclamped(points, degree)
        if kind == "closed":
            return BSpline.closed(points, degree)
        return BSpline.clamped(points, degree)

    def url(self, base: str = STUDIO_URL) -> str:
        """The studio's address of its preset that shows this curve, ``base#preset=NAME``."""
        return f"{base}#preset={quote(self.studio)}"


def _bezier(name: str, title: str, points: list[list[int]], live: str, **extra: Any) -> Preset:
    return Preset(name, title, {"kind": "bezier", "control_points": points, **extra}, live)


def _spline(
    name: str,
    title: str,
    points: list[list[int]],
    degree: int,
    live: str,
    kind: str = "clamped",
    **extra: Any,
) -> Preset:
    spec = {"kind": "bspline", "knot_type": kind, "degree": degree, "control_points": points}
    return Preset(name, title, {**spec, **extra}, live)


def _exercise(knots: list[int], degree: int) -> Preset:
    n_points = len(knots) - degree - 1
    name = f"ex-degree{degree}-{n_points}points"
    title = f"The exercise of degree {degree} on {n_points} points, knots {tuple(knots)}"
    live = f"exercise-degree-{degree}-{n_points}-points"
    return _spline(name, title, EXERCISE_POINTS[n_points], degree, live, "custom", knots=knots)


_ALL = (
    _bezier("bezier-quadratic", "A Bezier curve of degree 2", QUADRATIC, "de-casteljau-0.5"),
    _bezier("bezier-cubic", "A Bezier curve of degree 3", CUBIC, "de-casteljau-0.5"),
    _bezier("de-casteljau", "De Casteljau's construction", CUBIC, "de-casteljau-0.25", t=0.25),
    _bezier(
        "neck-bezier", "Twelve points: the Bezier curve of degree 11", NECK, "bezier-degree-11"
    ),
    _spline("neck", "Twelve points: the cubic B-spline", NECK, 3, "cubic-8-points"),
    _spline("joined", "The cubic B-spline's Bezier pieces", NECK[:10], 3, "cubic-8-points"),
    _spline("modification", "Moving P_5", NECK, 3, "local-modification", selected=5),
    _spline("eight", "The cubic B-spline on 8 points", EIGHT, 3, "cubic-8-points"),
    _spline("kinds-clamped", "The clamped cubic on six points", SIX, 3, "open-uniform"),
    _spline("kinds-unclamped", "The periodic cubic", SIX, 3, "periodic-uniform", "unclamped"),
    _spline("closed", "The closed cubic on six points", SIX, 3, "closed-periodic", "closed"),
    _spline("degree0", "Degree 0", EXERCISE_POINTS[3], 0, "degree-0", "unclamped"),
    _spline(
        "triangle", "The cubic on five points", EXERCISE_POINTS[5], 3, "exercise-degree-3-5-points"
    ),
    _spline(
        "periodic",
        "The periodic cubic on 4 points",
        CUBIC,
        3,
        "periodic-cubic-4-points",
        "unclamped",
    ),
    _spline("degrees", "Degree 3 on ten points (try 5 and 7)", TEN, 3, "degree-3"),
    _spline("local", "Moving P_2", EIGHT, 3, "local-modification", selected=2),
    _spline("hull", "The strong convex hull at u = 2.5", EIGHT, 3, "convex-hull", t=0.5),
    _exercise([0, 0, 0, 1, 1, 1], 2),
    _exercise([0, 0, 1, 2, 3, 3], 1),
    _exercise([0, 0, 0, 0, 1, 2, 2, 2, 2], 3),
    _exercise([0, 0, 1, 2, 3, 4, 4], 1),
)

#: Every preset, by name.
PRESETS: dict[str, Preset] = {p.name: p for p in _ALL}


def preset(name: str) -> Preset:
    """The preset called ``name``.

    Raises
    ------
    ParameterError
        For a name that is not one of :data:`PRESETS`.

    Examples
    --------
    >>> preset("closed").curve().periodic
    True
    """
    try:
        return PRESETS[name]
    except KeyError:
        raise ParameterError(
            f"preset must be one of {', '.join(PRESETS)}, got {name!r}",
            argument="preset",
            rule="one_of",
            value=name,
        ) from None
