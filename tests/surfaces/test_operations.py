"""Surface operations: knot insertion, refinement and degree elevation leave the surface
unchanged (to 1e-13 at dense parameters); split, sub-patches and Bezier patches are the
same surface piece by piece; isocurves, transposition, reversal and affine maps match
their definitions at the points."""

from __future__ import annotations

import numpy as np
import pytest

import knotwork as kw

RNG = np.random.default_rng(14)


def surfaces() -> list[kw.Surface]:
    net = RNG.uniform(-1, 1, (6, 5, 3))
    w = RNG.uniform(0.4, 2.0, (6, 5))
    return [
        kw.BSplineSurface.clamped(net, 3, 2, domain_u=(0, 1), domain_v=(-1, 2)),
        kw.NURBSSurface.clamped(net, 2, 3, weights=w, domain_u=(0, 1), domain_v=(-1, 2)),
        kw.BSplineSurface.uniform(net, 2, 2, v="unclamped", domain_u=(0, 1), domain_v=(-1, 2)),
    ]


def dense(s: kw.Surface) -> tuple[np.ndarray, np.ndarray]:
    return np.linspace(*s.domain_u, 41), np.linspace(*s.domain_v, 37)


def same(a: kw.Surface, b: kw.Surface, tol: float = 1e-13) -> bool:
    u, v = dense(a)
    return bool(np.max(np.abs(a(u, v) - b(u, v))) <= tol * max(1.0, np.max(np.abs(a(u, v)))))


@pytest.mark.parametrize("index", range(3))
def test_knot_insertion_refinement_and_elevation_keep_the_surface(index: int) -> None:
    s = surfaces()[index]
    t = s.insert_knot(u=0.37, times=2)
    assert t.shape == (s.shape[0] + 2, s.shape[1]) and same(s, t)
    t = s.insert_knot(v=0.5)
    assert t.shape == (s.shape[0], s.shape[1] + 1) and same(s, t)
    t = s.refine(u=[0.1, 0.2, 0.2, 0.9], v=[-0.5, 1.5])
    assert t.shape == (s.shape[0] + 4, s.shape[1] + 2) and same(s, t)
    t = s.elevate(u=1, v=2)
    assert t.degree == (s.degree_u + 1, s.degree_v + 2) and same(s, t)
    assert type(t) is type(s)


@pytest.mark.parametrize("index", range(2))
def test_split_subsurface_and_bezier_patches_are_the_same_surface(index: int) -> None:
    s = surfaces()[index]
    left, right = s.split(u=0.4)
    assert left.domain_u == (0.0, 0.4) and right.domain_u == (0.4, 1.0)
    v = np.linspace(-1, 2, 9)
    assert np.allclose(left(np.linspace(0, 0.4, 7), v), s(np.linspace(0, 0.4, 7), v), atol=1e-14)
    assert np.allclose(right(np.linspace(0.4, 1, 7), v), s(np.linspace(0.4, 1, 7), v), atol=1e-14)
    lower, upper = s.split(v=0.25)
    assert lower.domain_v == (-1.0, 0.25) and upper.domain_v == (0.25, 2.0)
    piece = s.subsurface(u=(0.2, 0.7), v=(0.0, 1.0))
    uu, vv = np.linspace(0.2, 0.7, 5), np.linspace(0, 1, 5)
    assert np.allclose(piece(uu, vv), s(uu, vv), atol=1e-14)
    patches = s.to_beziers()
    bu = np.unique(s.knots_u[s.degree_u : s.shape[0] + 1])
    bv = np.unique(s.knots_v[s.degree_v : s.shape[1] + 1])
    assert len(patches) == len(bu) - 1 and len(patches[0]) == len(bv) - 1
    for i, row in enumerate(patches):
        for j, patch in enumerate(row):
            assert patch.degree == s.degree and patch.domain_u == (0.0, 1.0)
            t = np.linspace(0, 1, 6)
            want = s(bu[i] + t * (bu[i + 1] - bu[i]), bv[j] + t * (bv[j + 1] - bv[j]))
            assert np.allclose(patch(t, t), want, atol=1e-13)
    kind = kw.BezierSurface if index == 0 else kw.NURBSSurface
    assert all(type(p) is kind for row in patches for p in row)


@pytest.mark.parametrize("index", range(3))
def test_isocurves_are_curve_objects_through_the_surface(index: int) -> None:
    s = surfaces()[index]
    u, v = dense(s)
    c = s.isocurve(u=0.3)
    assert isinstance(c, kw.NURBS if index == 1 else kw.BSpline)
    assert np.allclose(c(v), s(0.3, v), atol=1e-14, rtol=0)
    d = s.isocurve(v=1.25)
    assert d.degree == s.degree_u and np.allclose(d(u), s(u, 1.25), atol=1e-14, rtol=0)


@pytest.mark.parametrize("index", range(3))
def test_transpose_reverse_and_affine_maps(index: int) -> None:
    s = surfaces()[index]
    u, v = dense(s)
    t = s.transposed()
    assert np.allclose(t(v, u), np.swapaxes(s(u, v), 0, 1), atol=1e-15, rtol=0)
    assert t.transposed() == s
    (a, b), (c, d) = s.domain_u, s.domain_v
    r = s.reversed(u=True, v=True)
    assert np.allclose(r(u, v), s(a + b - u, c + d - v), atol=1e-14, rtol=0)
    m = RNG.uniform(-1, 1, (2, 3))
    o = np.array([3.0, -1.0])
    moved = s.transform(m, o)
    assert moved.dim == 2
    assert np.allclose(moved(u, v), s(u, v) @ m.T + o, atol=1e-14, rtol=0)


def test_bezier_patches_stay_bezier_until_a_knot_is_inserted() -> None:
    b = kw.BezierSurface(RNG.uniform(size=(3, 4, 3)))
    assert type(b.elevate(u=1)) is kw.BezierSurface
    assert type(b.reversed(v=True)) is kw.BezierSurface
    inserted = b.insert_knot(u=0.5)
    assert type(inserted) is kw.BSplineSurface and same(b, inserted)
    assert np.allclose(b.to_bspline()(0.3, 0.6), b(0.3, 0.6), atol=0)


@pytest.mark.parametrize(
    ("call", "error", "argument", "rule"),
    [
        (lambda s: s.insert_knot(v=2.5), kw.DomainError, "v", "in_domain"),
        (lambda s: s.insert_knot(u=0.5, times=4), kw.KnotError, "times", None),
        (lambda s: s.insert_knot(u=0.5, v=0.5), kw.ParameterError, "v", "one_direction"),
        (lambda s: s.refine(v=[0.5, 0.2]), kw.KnotError, "v", "non_decreasing"),
        (lambda s: s.split(v=-1.0), kw.ParameterError, "v", "inside_domain"),
        (lambda s: s.isocurve(u=1.5), kw.DomainError, "u", "in_domain"),
        (lambda s: s.elevate(u=-1), kw.ParameterError, "u", "non_negative_integer"),
        (lambda s: s.transform(np.eye(2)), kw.ShapeError, "matrix", "shape"),
    ],
)
def test_hostile_operations(call, error, argument, rule) -> None:  # type: ignore[no-untyped-def]
    s = surfaces()[1]
    before = s(0.3, 0.3)
    with pytest.raises(error) as info:
        call(s)
    assert info.value.argument == argument, str(info.value)
    if rule is not None:
        assert info.value.rule == rule, str(info.value)
    assert np.array_equal(s(0.3, 0.3), before)
