"""Constructed surfaces against their closed forms: the sphere, torus, cylinder and
cone on their implicit equations to 1e-14, a surface of revolution's meridians equal to
the profile turned about the axis, ruled, extruded, bilinear and Coons patches equal to
their defining formulas, skinned surfaces through their sections."""

from __future__ import annotations

import math

import numpy as np
import pytest

import knotwork as kw
from knotwork import surfaces as ks

RNG = np.random.default_rng(1014)
GRID = np.linspace(0, 1, 61), np.linspace(0, 1, 67)


def rotate(points: np.ndarray, center: np.ndarray, axis: np.ndarray, phi: float) -> np.ndarray:
    """Rodrigues' rotation of ``points`` by ``phi`` about the line (center, axis)."""
    k = axis / np.linalg.norm(axis)
    x = points - center
    turned = (
        x * math.cos(phi)
        + np.cross(k, x) * math.sin(phi)
        + np.outer(x @ k, k) * (1 - math.cos(phi))
    )
    return turned + center


AXES = [np.array([0.0, 0.0, 1.0]), np.array([1.0, -2.0, 0.5])]


@pytest.mark.parametrize("axis", AXES)
def test_sphere_torus_cylinder_and_cone_are_exact(axis: np.ndarray) -> None:
    c = np.array([0.5, -1.0, 2.0])
    k = axis / np.linalg.norm(axis)
    p = ks.sphere(c, 3.0, axis)(*GRID)
    assert np.max(np.abs(np.linalg.norm(p - c, axis=-1) - 3.0)) <= 1e-14 * 3
    p = ks.torus(c, 4.0, 1.5, axis)(*GRID) - c
    h = p @ k
    rho = np.linalg.norm(p - h[..., None] * k, axis=-1)
    assert np.max(np.abs(np.hypot(rho - 4.0, h) - 1.5)) <= 1e-14 * 5.5
    p = ks.cylinder(c, 2.0, 5.0, axis)(*GRID) - c
    h = p @ k
    rho = np.linalg.norm(p - h[..., None] * k, axis=-1)
    assert np.max(np.abs(rho - 2.0)) <= 1e-14 * 2 and np.allclose(h, 5.0 * GRID[1], atol=1e-14)
    p = ks.cone(c, 2.0, 4.0, axis)(*GRID) - c
    h = p @ k
    rho = np.linalg.norm(p - h[..., None] * k, axis=-1)
    assert np.max(np.abs(rho - 2.0 * (1 - h / 4.0))) <= 1e-14 * 4


def test_sphere_poles_and_curvature() -> None:
    s = ks.sphere([0, 0, 0], 2.0)
    assert np.allclose(s(0.0, GRID[1]), [0, 0, -2], atol=1e-15)
    assert np.allclose(s(1.0, GRID[1]), [0, 0, 2], atol=1e-15)
    u = GRID[0][1:-1]
    curv = s.curvatures(u, GRID[1])
    assert np.allclose(curv.gaussian, 0.25, rtol=1e-12, atol=0)
    # Umbilic: k1 = k2 = H, their difference sqrt(H^2 - K) the root of a rounding error.
    # (u runs south to north, v around: S_u x S_v points inwards, so H = +1/r.)
    assert np.allclose(curv.k1, 0.5, rtol=0, atol=1e-7)
    assert np.allclose(curv.k2, 0.5, rtol=0, atol=1e-7)


@pytest.mark.parametrize("rational", [False, True])
def test_revolution_meridians_are_the_turned_profile(rational: bool) -> None:
    pts = RNG.uniform(-1, 1, (6, 3)) + np.array([2.0, 0.0, 0.0])
    profile: kw.BSpline | kw.NURBS = kw.BSpline.clamped(pts, 3)
    if rational:
        profile = kw.NURBS.from_bspline(profile, RNG.uniform(0.5, 2, 6))
    center, axis = np.array([0.3, -0.2, 0.1]), np.array([0.2, 1.0, -0.4])
    angle = 1.7 * math.pi
    s = ks.revolution(profile, center, axis, angle)
    u = np.linspace(*profile.domain, 41)
    base = profile(u)
    k = axis / np.linalg.norm(axis)
    ref = base[0] - center - ((base[0] - center) @ k) * k
    for v in [0.0, 0.13, 0.5, 0.77, 1.0]:
        meridian = s.isocurve(v=v)
        assert isinstance(meridian, kw.NURBS)
        point = s(u[0], v) - center
        x = point - (point @ k) * k
        phi = math.atan2(np.cross(ref, x) @ k, ref @ x) % (2 * math.pi)
        assert np.allclose(meridian(u), rotate(base, center, axis, phi), atol=1e-14)
        assert np.allclose(s(u, v), meridian(u), atol=1e-15)
    assert np.allclose(s(u, 0.0), base, atol=1e-15)
    end = rotate(base, center, axis, angle)
    assert np.allclose(s(u, 1.0), end, atol=1e-14)


def test_ruled_and_extruded_surfaces_are_their_formulas() -> None:
    c0 = kw.BSpline.clamped(RNG.uniform(-1, 1, (5, 3)), 3, domain=(0, 2))
    c1 = kw.BSpline(
        [0, 0, 0.3, 0.5, 1, 1], RNG.uniform(-1, 1, (4, 3)), 1
    )  # another degree, knots and domain
    s = ruled(c0, c1)
    u, v = np.linspace(0, 2, 31), np.linspace(0, 1, 11)
    want = (1 - v)[None, :, None] * c0(u)[:, None] + v[None, :, None] * c1(u / 2)[:, None]
    assert np.allclose(s(u, v), want, atol=1e-14, rtol=0)
    circle = kw.NURBS.circle([0, 0, 0], 1.5)
    d = np.array([0.3, -0.4, 2.0])
    e = ks.extrusion(circle, d)
    t = np.linspace(*circle.domain, 29)
    assert np.allclose(e(t, v), circle(t)[:, None] + v[None, :, None] * d, atol=1e-14, rtol=0)
    # A rational ruled surface: each ruling is the segment from C0(u) to C1(u).
    r = ruled(circle, kw.NURBS.circle([0, 0, 1], 0.5))
    a, b = circle(t), kw.NURBS.circle([0, 0, 1], 0.5)(t)
    for vv in (0.25, 0.6):
        p = r(t, vv)
        cross = np.cross(p - a, b - a)
        assert np.max(np.linalg.norm(cross, axis=-1)) <= 1e-14


def ruled(c0: object, c1: object) -> kw.Surface:
    return ks.ruled(c0, c1)


def test_bilinear_and_coons_patches_are_their_formulas() -> None:
    p = RNG.uniform(-1, 1, (4, 3))
    s = ks.bilinear(p[0], p[1], p[2], p[3])
    u, v = np.linspace(0, 1, 9), np.linspace(0, 1, 7)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    want = (
        ((1 - uu) * (1 - vv))[..., None] * p[0]
        + (uu * (1 - vv))[..., None] * p[1]
        + ((1 - uu) * vv)[..., None] * p[2]
        + (uu * vv)[..., None] * p[3]
    )
    assert np.allclose(s(u, v), want, atol=1e-15, rtol=0)
    # Four boundary curves of different degrees meeting at the corners.
    c = RNG.uniform(-1, 1, (4, 3))
    bottom = kw.BSpline.clamped([c[0], *RNG.uniform(-1, 1, (3, 3)), c[1]], 3, domain=(0, 1))
    top = kw.BSpline.clamped([c[2], *RNG.uniform(-1, 1, (2, 3)), c[3]], 2, domain=(0, 1))
    left = kw.BSpline.clamped([c[0], *RNG.uniform(-1, 1, (2, 3)), c[2]], 2, domain=(0, 1))
    right = kw.BSpline.clamped([c[1], RNG.uniform(-1, 1, 3), c[3]], 1, domain=(0, 1))
    patch = ks.coons(bottom, top, left, right)
    want = (
        (1 - vv)[..., None] * bottom(u)[:, None]
        + vv[..., None] * top(u)[:, None]
        + (1 - uu)[..., None] * left(v)[None, :]
        + uu[..., None] * right(v)[None, :]
        - (
            ((1 - uu) * (1 - vv))[..., None] * c[0]
            + (uu * (1 - vv))[..., None] * c[1]
            + ((1 - uu) * vv)[..., None] * c[2]
            + (uu * vv)[..., None] * c[3]
        )
    )
    assert np.allclose(patch(u, v), want, atol=1e-14, rtol=0)
    assert np.allclose(patch(u, 0.0), bottom(u), atol=1e-14)
    assert np.allclose(patch(1.0, v), right(v), atol=1e-14)


@pytest.mark.parametrize("rational", [False, True])
def test_skinned_surface_passes_through_its_sections(rational: bool) -> None:
    sections: list[kw.BSpline | kw.NURBS] = []
    for z in (0.0, 1.0, 1.5, 3.0, 4.0):
        if rational:  # circles: interpolated weights of varied sections may turn negative
            centre = [*RNG.uniform(-0.3, 0.3, 2), z]
            sections.append(kw.NURBS.circle(centre, 1 + 0.2 * z))
        else:
            pts = RNG.uniform(-1, 1, (5, 3)) + np.array([0, 0, z])
            sections.append(kw.BSpline.clamped(pts, 2 + int(z) % 2, domain=(0, 1)))
    s = ks.skinned(sections, 3)
    assert s.degree_v == 3
    u = np.linspace(*sections[0].domain, 23)
    # Eq. (10.8), independently: each column's chord-length parameters, averaged.
    same = ks.construct.compatible(sections)
    h = []
    for c in same:
        pts = np.asarray(c.control_points)
        w = np.asarray(c.weights) if rational else np.ones(len(pts))
        h.append(np.column_stack([pts * w[:, None], w]) if rational else pts)
    cols = np.array(h)
    d = np.linalg.norm(np.diff(cols, axis=0), axis=2)
    vk = np.concatenate([[0.0], (np.cumsum(d, axis=0) / d.sum(axis=0)).mean(axis=1)])
    vk[-1] = 1.0
    for section, v in zip(sections, vk):
        assert np.allclose(s(u, v), section(u), atol=1e-13, rtol=0)


@pytest.mark.parametrize(
    ("call", "error", "argument", "rule"),
    [
        (lambda: ks.sphere([0, 0, 0], -1), kw.ParameterError, "radius", "positive"),
        (lambda: ks.sphere([0, 0, 0], 1, [0, 0, 0]), kw.ParameterError, "axis", "nonzero_3d"),
        (
            lambda: ks.revolution(kw.BSpline.clamped([[0, 1], [1, 1]], 1)),
            kw.ShapeError,
            "profile",
            "dimension",
        ),
        (
            lambda: ks.revolution(kw.BSpline.clamped([[1, 0, 0], [1, 0, 1]], 1), angle=0.0),
            kw.ParameterError,
            "angle",
            "sweep",
        ),
        (
            lambda: ks.skinned([kw.NURBS.circle([0, 0, 0], 1)]),
            kw.ParameterError,
            "curves",
            "at_least_two",
        ),
        (lambda: ks.ruled(kw.NURBS.circle([0, 0], 1), "a"), kw.ParameterError, "curves", "curve"),
        (
            lambda: ks.ruled(kw.NURBS.circle([0, 0], 1), kw.NURBS.circle([0, 0, 0], 1)),
            kw.ShapeError,
            "curves",
            "same_dimension",
        ),
        (
            lambda: ks.bilinear([0, 0], [1, 0], [0, 1], [1, 1, 1]),
            kw.ShapeError,
            "p11",
            "same_dimension",
        ),
    ],
)
def test_hostile_constructions(call, error, argument, rule) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(error) as info:
        call()
    assert (info.value.argument, info.value.rule) == (argument, rule), str(info.value)


def test_coons_refuses_open_corners_and_rational_curves() -> None:
    line = lambda a, b: kw.BSpline([0, 0, 1, 1], [a, b], 1)  # noqa: E731
    with pytest.raises(kw.ControlPointError) as info:
        ks.coons(
            line([0, 0, 0], [1, 0, 0]),
            line([0, 1, 0], [1, 1, 1]),
            line([0, 0, 0], [0, 1, 0]),
            line([1, 0, 0.1], [1, 1, 1]),
        )
    assert info.value.rule == "corners_meet" and info.value.value == pytest.approx(0.1)
    arc = kw.NURBS.arc([0, 0, 0], 1, 0, 1)
    with pytest.raises(kw.ParameterError) as info:
        ks.coons(arc, arc, arc, arc)
    assert info.value.rule == "polynomial"


def test_skinning_that_would_make_a_weight_negative_says_so() -> None:
    # The same circle with its weights scaled by 0.01 in the middle section: the
    # interpolated weights dip below zero between the sections.
    circles = [kw.NURBS.circle([0, 0, z], 1.0) for z in (0.0, 1.0, 2.0)]
    middle = circles[1]
    circles[1] = kw.NURBS(middle.knots, middle.control_points, 2, weights=0.01 * middle.weights)
    with pytest.raises(kw.WeightError) as info:
        ks.skinned(circles, 2)
    assert (info.value.argument, info.value.rule) == ("curves", "positive_weights")
    assert info.value.value < 0
