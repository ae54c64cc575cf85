"""Surfaces built from points and curves, exact where NURBS allows: :func:`bilinear`,
:func:`ruled`, :func:`extrusion`, :func:`revolution` (and the exact :func:`sphere`,
:func:`torus`, :func:`cylinder`, :func:`cone`), :func:`skinned` (A10.3) and
:func:`coons`.

Curves are first made compatible (The NURBS Book, sec. 10.3): clamped on the first
curve's domain, raised to the highest degree and refined to the union of the knots,
each step leaving every curve the same. A rational curve makes the result rational;
the construction then runs on the weighted control points ``(w P, w)``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, Union

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats, as_finite_scalar, as_vector
from ..curves import NURBS, BSpline, Curve
from ..errors import ControlPointError, DegreeError, ParameterError, ShapeError, WeightError
from ..fit import interpolate
from .bspline import BezierSurface, BSplineSurface
from .nurbs import NURBSSurface

__all__ = [
    "bilinear",
    "cone",
    "coons",
    "cylinder",
    "extrusion",
    "revolution",
    "ruled",
    "skinned",
    "sphere",
    "torus",
]

# typing.Union, not |: evaluated at import, and Python 3.9 has no type union operator.
Spline = Union[BSpline, NURBS]


def _point(value: ArrayLike, argument: str) -> Floats:
    return as_vector(value, argument, ParameterError)


def bilinear(p00: ArrayLike, p10: ArrayLike, p01: ArrayLike, p11: ArrayLike) -> BezierSurface:
    """The bilinear patch ``S(u, v) = (1-u)(1-v) p00 + u(1-v) p10 + (1-u) v p01 + u v p11``
    on ``[0, 1]^2``.

    Examples
    --------
    >>> from knotwork.surfaces import bilinear
    >>> s = bilinear([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1])
    >>> s(0.5, 0.5).tolist()
    [0.5, 0.5, 0.25]
    """
    corners = [
        _point(p, name) for p, name in ((p00, "p00"), (p10, "p10"), (p01, "p01"), (p11, "p11"))
    ]
    dims = {len(c) for c in corners}
    if len(dims) != 1:
        raise ShapeError(
            f"p00, p10, p01 and p11 must share one dimension, got {[len(c) for c in corners]}",
            argument="p11",
            rule="same_dimension",
            value=len(corners[3]),
        )
    return BezierSurface([[corners[0], corners[2]], [corners[1], corners[3]]])


# --- compatible curves ----------------------------------------------------------------


def _as_curves(curves: Sequence[Any], argument: str) -> list[Spline]:
    out: list[Spline] = []
    for i, c in enumerate(curves):
        if not isinstance(c, (BSpline, NURBS)):
            if isinstance(c, Curve) and hasattr(c, "to_bspline"):
                c = c.to_bspline()
            else:
                raise ParameterError(
                    f"{argument}[{i}] must be a knotwork Bezier, BSpline or NURBS curve, got "
                    f"{type(c).__name__}",
                    argument=argument,
                    rule="curve",
                    value=type(c).__name__,
                )
        out.append(c)
    dims = {c.dim for c in out}
    if len(dims) != 1:
        raise ShapeError(
            f"{argument} must share one dimension, got {[c.dim for c in out]}",
            argument=argument,
            rule="same_dimension",
            value=tuple(c.dim for c in out),
        )
    return out


def compatible(curves: Sequence[Any], argument: str = "curves") -> list[Spline]:
    """The curves on one knot vector and degree, each unchanged: clamped, on the first
    curve's domain, degree raised to the highest (A5.9) and knots refined to the union
    of all (A5.4); NURBS curves if any is rational.

    Examples
    --------
    >>> from knotwork import BSpline
    >>> from knotwork.surfaces.construct import compatible
    >>> a = BSpline.clamped([[0, 0], [1, 1], [2, 0]], 2)
    >>> b = BSpline.clamped([[0, 1], [1, 2], [2, 2], [3, 1]], 1)
    >>> [(c.degree, c.knots.round(3).tolist()) for c in compatible([a, b])]
    ... # doctest: +NORMALIZE_WHITESPACE
    [(2, [0.0, 0.0, 0.0, 0.333, 0.333, 0.667, 0.667, 1.0, 1.0, 1.0]),
     (2, [0.0, 0.0, 0.0, 0.333, 0.333, 0.667, 0.667, 1.0, 1.0, 1.0])]
    """
    given = _as_curves(curves, argument)
    if any(isinstance(c, NURBS) for c in given):
        given = [c if isinstance(c, NURBS) else NURBS.from_bspline(c) for c in given]
    a, b = given[0].domain
    top = max(c.degree for c in given)
    same: list[Spline] = []
    for c in given:
        c = c.to_clamped()
        if c.domain != (a, b):
            c = c.reparametrize(a, b)
        same.append(c.elevate(top - c.degree) if c.degree < top else c)
    wanted: dict[float, int] = {}
    for c in same:
        for t, m in zip(*np.unique(c.knots[top + 1 : -top - 1], return_counts=True)):
            wanted[float(t)] = max(wanted.get(float(t), 0), int(m))
    out: list[Spline] = []
    for c in same:
        missing = [
            t for t, m in sorted(wanted.items()) for _ in range(m - c.knot_vector.multiplicity(t))
        ]
        out.append(c.refine(missing) if missing else c)
    return out


def _rows(curve: Spline) -> Floats:
    """A curve's control points, weighted ``(w P, w)`` if rational."""
    p = np.asarray(curve.control_points, dtype=float).reshape(curve.n_control, -1)
    if isinstance(curve, NURBS):
        w = np.asarray(curve.weights)
        return np.column_stack([p * w[:, None], w])
    return p


def _surface(
    knots_u: Floats, knots_v: Floats, h: Floats, degree_u: int, degree_v: int, rational: bool
) -> BSplineSurface | NURBSSurface:
    """The surface on the net ``h`` (weighted ``(w P, w)`` if ``rational``)."""
    if rational:
        w = h[..., -1]
        return NURBSSurface(
            knots_u, knots_v, h[..., :-1] / w[..., None], degree_u, degree_v, weights=w
        )
    return BSplineSurface(knots_u, knots_v, h, degree_u, degree_v)


def ruled(curve0: Any, curve1: Any) -> BSplineSurface | NURBSSurface:
    """The ruled surface ``S(u, v) = (1 - v) C0(u) + v C1(u)``, ``v`` in ``[0, 1]``
    (The NURBS Book, sec. 10.4: linear in v between the compatible curves' control
    points; for rational curves in homogeneous space, so every ruling is still the
    straight segment from ``C0(u)`` to ``C1(u)``). ``u`` runs over ``curve0``'s domain,
    ``curve1`` is reparametrised onto it.

    Examples
    --------
    >>> from knotwork import BSpline
    >>> from knotwork.surfaces import ruled
    >>> c0 = BSpline.clamped([[0, 0, 0], [1, 1, 0], [2, 0, 0]], 2)
    >>> c1 = BSpline.clamped([[0, 0, 1], [2, 0, 1]], 1)
    >>> s = ruled(c0, c1)
    >>> s.degree, s(0.5, 0.5).tolist()
    ((2, 1), [1.0, 0.25, 0.5])
    """
    c0, c1 = compatible([curve0, curve1], "curves")
    h = np.stack([_rows(c0), _rows(c1)], axis=1)
    return _surface(
        c0.knots, np.array([0.0, 0.0, 1.0, 1.0]), h, c0.degree, 1, isinstance(c0, NURBS)
    )


def extrusion(curve: Any, direction: ArrayLike) -> BSplineSurface | NURBSSurface:
    """The curve swept along ``direction``: ``S(u, v) = C(u) + v d``, ``v`` in ``[0, 1]``
    (a general cylinder, The NURBS Book, sec. 8.3).

    Examples
    --------
    >>> from knotwork import NURBS
    >>> from knotwork.surfaces import extrusion
    >>> s = extrusion(NURBS.circle([0, 0, 0], 1), [0, 0, 2])
    >>> x, y, z = s(0.3, 0.25)
    >>> bool(abs(x * x + y * y - 1) < 1e-15), float(z)
    (True, 0.5)
    """
    (c,) = _as_curves([curve], "curve")
    d = _point(direction, "direction")
    if len(d) != c.dim:
        raise ShapeError(
            f"direction must have the curve's dimension {c.dim}, got {len(d)}",
            argument="direction",
            rule="same_dimension",
            value=len(d),
        )
    return ruled(c, c.transform(np.eye(c.dim), d))


def _axis_frame(axis: ArrayLike) -> tuple[Floats, Floats, Floats]:
    """An orthonormal frame ``(x, y, z)`` with ``z`` along ``axis``."""
    z = _point(axis, "axis")
    if z.shape != (3,) or not np.linalg.norm(z) > 0:
        raise ParameterError(
            f"axis must be a non-zero 3-d vector, got {z.tolist()}",
            argument="axis",
            rule="nonzero_3d",
            value=tuple(z.tolist()),
        )
    z = z / np.linalg.norm(z)
    # The coordinate axis least along z, made perpendicular to it (Gram-Schmidt): for
    # the z axis, x is the x axis, so a solid's seam lies where one expects it.
    helper = np.eye(3)[int(np.argmin(np.abs(z)))]
    x = helper - (helper @ z) * z
    x /= np.linalg.norm(x)
    return x, np.cross(z, x), z


def revolution(
    profile: Any,
    center: ArrayLike = (0.0, 0.0, 0.0),
    axis: ArrayLike = (0.0, 0.0, 1.0),
    angle: float = 2 * math.pi,
) -> NURBSSurface:
    """The surface of revolution of a 3-d ``profile`` about the line through ``center``
    along ``axis``, swept counter-clockwise (right-handed about ``axis``) by ``angle``
    (The NURBS Book, A8.1): ``u`` runs along the profile, ``v`` along the arcs, on
    ``[0, 1]``. Each profile point ``P_j`` turns on the exact circle about its foot
    ``O_j`` on the axis: ``P_ij = O_j + a_i (P_j - O_j) + b_i axis x (P_j - O_j)`` with
    weights ``w_j * w_i``, ``(a_i, b_i, w_i)`` the unit arc's control points and weights
    (A7.1). The meridian ``v = const`` is the profile turned about the axis.

    Examples
    --------
    >>> import math
    >>> from knotwork import BSpline
    >>> from knotwork.surfaces import revolution
    >>> line = BSpline.clamped([[1, 0, 0], [1, 0, 2]], 1)
    >>> s = revolution(line)  # a cylinder of radius 1
    >>> x, y, z = s(0.5, 0.3)
    >>> bool(abs(math.hypot(x, y) - 1) < 1e-15), float(z)
    (True, 1.0)
    """
    (c,) = _as_curves([profile], "profile")
    if c.dim != 3:
        raise ShapeError(
            f"profile must be a 3-d curve, got dimension {c.dim}",
            argument="profile",
            rule="dimension",
            value=c.dim,
        )
    c = c.to_clamped()
    theta = as_finite_scalar(angle, "angle")
    if not 0 < abs(theta) <= 2 * math.pi:
        raise ParameterError(
            f"angle must satisfy 0 < |angle| <= 2 pi, got {theta}",
            argument="angle",
            rule="sweep",
            value=theta,
        )
    o = _point(center, "center")
    if o.shape != (3,):
        raise ShapeError(
            f"center must be 3-d, got {o.shape}", argument="center", rule="shape", value=o.shape
        )
    _, _, z = _axis_frame(axis)
    arc = NURBS.arc([0.0, 0.0], 1.0, 0.0, theta)
    a, b, wa = arc.control_points[:, 0], arc.control_points[:, 1], np.asarray(arc.weights)
    pts = np.asarray(c.control_points).reshape(c.n_control, 3)
    wp = np.asarray(c.weights) if isinstance(c, NURBS) else np.ones(c.n_control)
    foot = o + np.outer((pts - o) @ z, z)
    x = pts - foot
    y = np.cross(z, x)
    net = foot[:, None, :] + a[None, :, None] * x[:, None, :] + b[None, :, None] * y[:, None, :]
    return NURBSSurface(c.knots, arc.knots, net, c.degree, 2, weights=np.outer(wp, wa))


def sphere(center: ArrayLike, radius: float, axis: ArrayLike = (0.0, 0.0, 1.0)) -> NURBSSurface:
    """The sphere, exactly: a half circle from pole to pole turned about ``axis``
    (degrees (2, 2); ``u`` from the south pole ``center - r axis`` to the north pole,
    ``v`` around).

    Examples
    --------
    >>> import numpy as np
    >>> from knotwork.surfaces import sphere
    >>> s = sphere([1, 2, 3], 2)
    >>> p = s(np.linspace(0, 1, 5), np.linspace(0, 1, 7))
    >>> bool(np.allclose(np.linalg.norm(p - [1, 2, 3], axis=-1), 2, rtol=0, atol=1e-14))
    True
    """
    c = _point(center, "center")
    r = _radius(radius, "radius")
    x, _, z = _axis_frame(axis)
    half = NURBS.arc(c, r, -math.pi / 2, math.pi / 2, plane=(x, z))
    return revolution(half, c, z)


def torus(
    center: ArrayLike, major_radius: float, minor_radius: float, axis: ArrayLike = (0.0, 0.0, 1.0)
) -> NURBSSurface:
    """The torus, exactly: the circle of radius ``minor_radius`` about the point
    ``major_radius`` away from ``center`` in the plane through ``axis``, turned about
    ``axis`` (``u`` around the tube, ``v`` around the axis).

    Examples
    --------
    >>> import numpy as np
    >>> from knotwork.surfaces import torus
    >>> s = torus([0, 0, 0], 3, 1)
    >>> x, y, z = np.moveaxis(s(np.linspace(0, 1, 9), np.linspace(0, 1, 9)), -1, 0)
    >>> bool(np.allclose((np.hypot(x, y) - 3) ** 2 + z**2, 1, rtol=0, atol=1e-14))
    True
    """
    c = _point(center, "center")
    big, small = _radius(major_radius, "major_radius"), _radius(minor_radius, "minor_radius")
    x, _, z = _axis_frame(axis)
    tube = NURBS.circle(c + big * x, small, plane=(x, z))
    return revolution(tube, c, z)


def cylinder(
    center: ArrayLike, radius: float, height: float, axis: ArrayLike = (0.0, 0.0, 1.0)
) -> NURBSSurface:
    """The cylinder, exactly: the circle about ``center`` in the plane normal to ``axis``
    extruded by ``height`` along it (``u`` around, ``v`` along the axis).

    Examples
    --------
    >>> import math
    >>> from knotwork.surfaces import cylinder
    >>> x, y, z = cylinder([0, 0, 0], 2, 5)(0.1, 0.5)
    >>> bool(abs(math.hypot(x, y) - 2) < 1e-15), float(z)
    (True, 2.5)
    """
    c, r, h, (x, y, z) = _solid(center, radius, height, axis)
    s = extrusion(NURBS.circle(c, r, plane=(x, y)), h * z)
    assert isinstance(s, NURBSSurface)
    return s


def cone(
    center: ArrayLike, radius: float, height: float, axis: ArrayLike = (0.0, 0.0, 1.0)
) -> NURBSSurface:
    """The cone, exactly: base circle of ``radius`` about ``center`` normal to ``axis``,
    apex ``center + height axis``, as the line from the base to the apex turned about the
    axis (``u`` from the base to the apex, ``v`` around).

    Examples
    --------
    >>> import math
    >>> from knotwork.surfaces import cone
    >>> x, y, z = cone([0, 0, 0], 2, 4)(0.25, 0.3)
    >>> bool(abs(math.hypot(x, y) - 1.5) < 1e-15), float(z)
    (True, 1.0)
    """
    c, r, h, (x, _, z) = _solid(center, radius, height, axis)
    line = BSpline([0, 0, 1, 1], [c + r * x, c + h * z], 1)
    return revolution(line, c, z)


def _solid(
    center: ArrayLike, radius: float, height: float, axis: ArrayLike
) -> tuple[Floats, float, float, tuple[Floats, Floats, Floats]]:
    """A cylinder's or cone's arguments checked: centre, radius, height, axis frame."""
    c = _point(center, "center")
    return c, _radius(radius, "radius"), as_finite_scalar(height, "height"), _axis_frame(axis)


def _radius(value: Any, argument: str) -> float:
    r = as_finite_scalar(value, argument)
    if not r > 0:
        raise ParameterError(
            f"{argument} must be positive, got {r}", argument=argument, rule="positive", value=r
        )
    return r


# --- skinning and Coons -----------------------------------------------------------------


def skinned(curves: Sequence[Any], degree_v: int = 3) -> BSplineSurface | NURBSSurface:
    """The surface through the section curves, ``S(u, v_k) = C_k(u)`` (skinning, The
    NURBS Book, A10.3): the curves made compatible, parameters ``v_k`` averaged over the
    control points' chord lengths (eq. (10.8)), knots by averaging (eq. (9.8)), then
    every column of control points (weighted, for rational sections) interpolated in v
    by A9.1 with those parameters and knots. ``v`` runs over ``[0, 1]``; ``degree_v`` is
    lowered to ``len(curves) - 1`` where there are fewer curves.

    Examples
    --------
    >>> import numpy as np
    >>> from knotwork import BSpline
    >>> from knotwork.surfaces import skinned
    >>> sections = [BSpline.clamped([[0, 0, z], [1, z, z], [2, 0, z]], 2) for z in (0, 1, 2, 4)]
    >>> s = skinned(sections)
    >>> s.degree, bool(np.allclose(s(np.linspace(0, 1, 5), 0.0), sections[0](np.linspace(0, 1, 5))))
    ((2, 3), True)
    """
    if len(curves) < 2:
        raise ParameterError(
            f"curves must number at least 2 for a skinned surface, got {len(curves)}",
            argument="curves",
            rule="at_least_two",
            value=len(curves),
        )
    same = compatible(curves, "curves")
    q = min(int(degree_v), len(same) - 1)
    if q < 1:
        raise DegreeError(
            f"degree_v must be at least 1, got {degree_v}",
            argument="degree_v",
            rule="at_least_one",
            value=degree_v,
        )
    h = np.stack([_rows(c) for c in same], axis=0)  # (K, n, width)
    params = _averaged_parameters(h)
    column = interpolate(h.reshape(len(same), -1), q, parametrization=params, knots="average")
    net = np.asarray(column.control_points).reshape(len(same), *h.shape[1:]).transpose(1, 0, 2)
    rational = isinstance(same[0], NURBS)
    if rational and not np.all(net[..., -1] > 0):
        raise WeightError(
            "curves must give the skinned surface positive weights: interpolating their "
            f"weights in v reaches {float(np.min(net[..., -1]))} (make the sections' weights "
            "more alike, or skin polynomial sections)",
            argument="curves",
            rule="positive_weights",
            value=float(np.min(net[..., -1])),
        )
    knots_u = same[0].knots
    return _surface(knots_u, column.knots, np.ascontiguousarray(net), same[0].degree, q, rational)


def _averaged_parameters(h: Floats) -> Floats:
    """Eq. (10.8): the sections' chord-length parameters of each column, averaged."""
    steps = np.linalg.norm(np.diff(h, axis=0), axis=2)  # (K - 1, n)
    totals = steps.sum(axis=0)
    if np.any(totals == 0):
        raise ControlPointError(
            "curves must not coincide: a column of their control points does not move",
            argument="curves",
            rule="distinct_sections",
        )
    cumulative = np.vstack([np.zeros(h.shape[1]), np.cumsum(steps, axis=0)]) / totals
    v: Floats = cumulative.mean(axis=1)
    v[0], v[-1] = 0.0, 1.0
    return v


def coons(bottom: Any, top: Any, left: Any, right: Any, *, tol: float = 1e-12) -> BSplineSurface:
    """The bilinearly blended Coons patch of four polynomial boundary curves (The NURBS
    Book, sec. 10.5): ``S = R_u + R_v - T`` with ``R_u`` the ruled surface between
    ``bottom = S(., v0)`` and ``top = S(., v1)``, ``R_v`` the one between ``left = S(u0,
    .)`` and ``right = S(u1, .)``, ``T`` the bilinear patch of the corners, all raised
    to common degrees and knots and summed net by net. ``u`` runs over ``bottom``'s
    domain, ``v`` over ``left``'s; the corners must meet within ``tol``.

    Examples
    --------
    >>> from knotwork import BSpline
    >>> from knotwork.surfaces import coons
    >>> line = lambda a, b: BSpline([0, 0, 1, 1], [a, b], 1)
    >>> s = coons(line([0, 0, 0], [1, 0, 0]), line([0, 1, 0], [1, 1, 1]),
    ...           line([0, 0, 0], [0, 1, 0]), line([1, 0, 0], [1, 1, 1]))
    >>> s(0.5, 0.5).tolist()
    [0.5, 0.5, 0.25]
    """
    b, t = compatible([bottom, top], "bottom")
    l_, r = compatible([left, right], "left")
    if any(isinstance(c, NURBS) for c in (b, t, l_, r)):
        raise ParameterError(
            "curves must be polynomial for a Coons patch (the sum of rational surfaces with "
            "different weights is no NURBS surface)",
            argument="bottom",
            rule="polynomial",
        )
    (u0, u1), (v0, v1) = b.domain, l_.domain
    corners = {
        "bottom-left": (b(u0), l_(v0)),
        "bottom-right": (b(u1), r(v0)),
        "top-left": (t(u0), l_(v1)),
        "top-right": (t(u1), r(v1)),
    }
    for name, (p, q) in corners.items():
        gap = float(np.max(np.abs(p - q)))
        if not gap <= tol:
            raise ControlPointError(
                f"curves must meet at the {name} corner within tol = {tol}: {p.tolist()} vs "
                f"{q.tolist()} (gap {gap})",
                argument="left" if "left" in name else "right",
                rule="corners_meet",
                value=gap,
            )
    vline = [v0, v0, v1, v1]
    ruled_u = BSplineSurface(b.knots, vline, np.stack([_rows(b), _rows(t)], axis=1), b.degree, 1)
    uline = [u0, u0, u1, u1]
    ruled_v = BSplineSurface(uline, l_.knots, np.stack([_rows(l_), _rows(r)], axis=0), 1, l_.degree)
    corner = BSplineSurface(uline, vline, [[b(u0), t(u0)], [b(u1), t(u1)]], 1, 1)
    parts = _common([ruled_u, ruled_v, corner])
    net = parts[0].control_net + parts[1].control_net - parts[2].control_net
    s0 = parts[0]
    return BSplineSurface(s0.knots_u, s0.knots_v, net, s0.degree_u, s0.degree_v)


def _common(surfaces: list[BSplineSurface]) -> list[BSplineSurface]:
    """The surfaces on common degrees and knots in both directions (each unchanged)."""
    p = max(s.degree_u for s in surfaces)
    q = max(s.degree_v for s in surfaces)
    raised = [s.elevate(u=p - s.degree_u, v=q - s.degree_v) for s in surfaces]
    out = raised
    for axis in ("u", "v"):
        wanted: dict[float, int] = {}
        degree = p if axis == "u" else q
        for s in out:
            knots = s.knots_u if axis == "u" else s.knots_v
            for k, m in zip(*np.unique(knots[degree + 1 : -degree - 1], return_counts=True)):
                wanted[float(k)] = max(wanted.get(float(k), 0), int(m))
        refined = []
        for s in out:
            knots = s.knots_u if axis == "u" else s.knots_v
            have = dict(zip(*np.unique(knots, return_counts=True)))
            missing = [k for k, m in sorted(wanted.items()) for _ in range(m - int(have.get(k, 0)))]
            refined.append(s.refine(**{axis: missing}) if missing else s)
        out = refined
    return out
