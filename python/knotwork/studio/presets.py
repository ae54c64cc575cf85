"""Every example and exercise of the lecture notes as a studio preset, each a URL.

``/#preset=NAME`` opens the page on preset ``NAME`` (``/api/presets`` lists them). The
exercises use the notes' knot vectors, corrected where the notes print a wrong one
(their errata: ``(0,0,0,0,1,2,2,2)`` has one knot too few for a cubic on 5 points,
``(0,1,2,3,4,5,6,8)`` is not uniform): the corrected vector, with the notes' one named.

Examples
--------
>>> names = [p["name"] for p in PRESETS]
>>> "exercise-degree-1-4-points" in names, url("de-casteljau-0.5")
(True, '/#preset=de-casteljau-0.5')
"""

from __future__ import annotations

from typing import Any

__all__ = ["NOTES_EIGHT", "PRESETS", "preset", "url"]

_CUBIC = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]]
#: The notes' figure: a cubic B-spline on 8 points is five cubic Bezier segments.
NOTES_EIGHT = [
    [0.0, 0.0],
    [1.0, 2.0],
    [2.5, 2.5],
    [3.5, 0.5],
    [5.0, 0.0],
    [6.0, 2.0],
    [7.5, 2.5],
    [8.0, 0.5],
]
_SIX = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.5, 1.0], [3.5, -1.0], [1.5, -1.0]]
_NECK = [[float(i), 2.0 if i in (5, 6) else (0.0 if i % 2 == 0 else 1.0)] for i in range(12)]


#: The notes' worked exercises: degree, knots, control points, what the notes say.
_EXERCISES: list[tuple[int, list[int], list[list[float]], str]] = [
    (2, [0, 0, 0, 1, 1, 1], _CUBIC[:3], "N_{0,3} = (1-u)^2, N_{1,3} = 2u(1-u), N_{2,3} = u^2"),
    (
        1,
        [0, 0, 1, 2, 3, 3],
        _CUBIC,
        "(1-u) p_0 + u p_1 on [0,1], (2-u) p_1 + (u-1) p_2 on [1,2], (3-u) p_2 + (u-2) p_3",
    ),
    (
        3,
        [0, 0, 0, 0, 1, 2, 2, 2, 2],
        _SIX[:5],
        "the notes print (0,0,0,0,1,2,2,2): eight knots, one too few (n + k + 1 = 9)",
    ),
    (1, [0, 0, 1, 2, 3, 4, 4], _SIX[:5], "a polyline through the points, one piece per span"),
]


def _p(name: str, title: str, words: str, **curve: Any) -> dict[str, Any]:
    curve.setdefault("kind", "bspline")
    return {"name": name, "title": title, "notes": words, "curve": curve}


#: The presets, in the order of the notes.
PRESETS: list[dict[str, Any]] = [
    *(
        _p(
            f"de-casteljau-{t}",
            f"de Casteljau at u = {t}",
            "repeated division of each segment in the ratio u : 1 - u, every level drawn",
            kind="bezier",
            control_points=_CUBIC,
            t=t,
        )
        for t in (0.25, 0.5, 0.75)
    ),
    _p(
        "bezier-degree-11",
        "a Bezier curve of degree 11 cannot bend its neck",
        "Bezier degree grows with the number of points; one point moves the whole curve",
        kind="bezier",
        control_points=_NECK,
        t=0.5,
    ),
    _p(
        "cubic-8-points",
        "a cubic B-spline on 8 points: five cubic Bezier segments",
        "joined at knot points P(u_i)",
        degree=3,
        control_points=NOTES_EIGHT,
        t=0.3,
    ),
    _p(
        "open-uniform",
        "non-periodic (open) uniform knots",
        "equation (1.3): ends repeated k times, the curve passes through the end points",
        degree=3,
        knot_type="clamped",
        control_points=_SIX,
        t=0.4,
    ),
    _p(
        "periodic-uniform",
        "periodic (non-open) uniform knots",
        "u_i = i - k: the curve does not pass through the end points",
        degree=3,
        knot_type="unclamped",
        control_points=_SIX,
        t=0.4,
    ),
    _p(
        "closed-periodic",
        "closed periodic, k = 4, n = 5",
        "P(u) = sum N_{0,k}((u - i) mod (n + 1)) p_i, 0 <= u <= n + 1",
        degree=3,
        knot_type="closed",
        control_points=_SIX,
        t=0.4,
    ),
    *(
        _p(
            f"exercise-degree-{p}-{len(points)}-points",
            f"exercise: degree {p}, {len(points)} control points, knots "
            f"({','.join(str(k) for k in knots)})",
            words,
            degree=p,
            knot_type="custom",
            knots=knots,
            control_points=points,
            t=0.5,
        )
        for p, knots, points, words in _EXERCISES
    ),
    _p(
        "periodic-cubic-4-points",
        "periodic uniform cubic, 4 control points, knots (0,1,2,3,4,5,6,7)",
        "the notes print (0,1,2,3,4,5,6,8), not uniform; one span: [u^3 u^2 u 1] M [p_0..p_3]",
        degree=3,
        knot_type="custom",
        knots=[0, 1, 2, 3, 4, 5, 6, 7],
        control_points=_CUBIC,
        t=0.5,
    ),
    *(
        _p(
            f"degree-{p}",
            f"degree {p} on 8 points",
            "the lower the degree, the closer the curve follows its control polyline",
            degree=p,
            control_points=NOTES_EIGHT,
            t=0.5,
        )
        for p in (3, 5, 7)
    ),
    _p(
        "local-modification",
        "local modification: p_3 moves the curve on [u_3, u_{3+k}) only",
        "moving P_i changes the curve only on [u_i, u_{i+k})",
        degree=3,
        control_points=NOTES_EIGHT,
        selected=3,
        t=0.5,
    ),
    _p(
        "convex-hull",
        "strong convex hull: the span lies in the hull of its k control points",
        "on [u_i, u_{i+1}) the curve lies in the hull of P_{i-p} .. P_i",
        degree=3,
        control_points=NOTES_EIGHT,
        t=0.45,
    ),
    _p(
        "degree-0",
        "degree 0: the basis is a step per span, the curve one point per span",
        "order 1 row of the triangular scheme: N_{i,1} = 1 on [u_i, u_{i+1})",
        degree=0,
        control_points=_CUBIC,
        t=0.5,
    ),
    _p(
        "knot-of-multiplicity-k",
        "a knot repeated k times: the curve breaks (C^(p - r) = C^-1)",
        "C^(p-1) at simple knots; a knot of multiplicity r gives C^(p - r)",
        degree=3,
        knot_type="custom",
        knots=[0, 0, 0, 0, 1, 1, 1, 1, 5, 5, 5, 5],
        control_points=NOTES_EIGHT,
        t=0.5,
    ),
]


def preset(name: str) -> dict[str, Any]:
    """The preset called ``name`` (a ``KeyError`` naming the known ones otherwise)."""
    for p in PRESETS:
        if p["name"] == name:
            return p
    raise KeyError(f"no preset {name!r}; the presets are {[p['name'] for p in PRESETS]}")


def url(name: str) -> str:
    """The page's address of preset ``name``, relative to the studio's root."""
    return f"/#preset={preset(name)['name']}"
