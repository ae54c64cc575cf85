"""Surface evaluation and partial derivatives against independent sources: geomdl's own
surface evaluator (NURBS-Python), scipy's RectBivariateSpline on function grids, the
naive tensor product of Cox-de Boor (tests/naive.py) and closed forms (a NURBS sphere
and cylinder on their implicit equations)."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from tests.naive import basis_derivative, cox_de_boor

import knotwork as kw

RNG = np.random.default_rng(20261222)


def random_knots(n: int, p: int, a: float, b: float) -> list[float]:
    inner = np.sort(RNG.uniform(a, b, n - p - 1))
    return [a] * (p + 1) + inner.tolist() + [b] * (p + 1)


def random_surface(p: int, q: int, n_u: int, n_v: int, rational: bool) -> kw.Surface:
    ku, kv = random_knots(n_u, p, 0.0, 1.0), random_knots(n_v, q, -2.0, 3.0)
    net = RNG.uniform(-1, 1, (n_u, n_v, 3))
    if rational:
        w = RNG.uniform(0.3, 2.5, (n_u, n_v))
        return kw.NURBSSurface(ku, kv, net, p, q, weights=w)
    return kw.BSplineSurface(ku, kv, net, p, q)


def geomdl_surface(s: kw.Surface) -> object:
    geomdl = pytest.importorskip("geomdl")
    from geomdl import NURBS

    g = NURBS.Surface(normalize_kv=False)
    g.degree_u, g.degree_v = s.degree
    n_u, n_v = s.shape
    w = s.weights if isinstance(s, kw.NURBSSurface) else np.ones((n_u, n_v))
    weighted = np.concatenate([s.control_net * w[..., None], w[..., None]], axis=2)
    # geomdl orders the net with v changing fastest: row-major (n_u, n_v).
    g.set_ctrlpts(weighted.reshape(-1, 4).tolist(), n_u, n_v)
    g.knotvector_u = s.knots_u.tolist()
    g.knotvector_v = s.knots_v.tolist()
    assert geomdl is not None
    return g


def close(a: np.ndarray, b: np.ndarray, rel: float) -> bool:
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(1.0, float(np.max(np.abs(b))))
    return bool(np.max(np.abs(a - b)) <= rel * scale)


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("p", "q"), [(1, 1), (2, 3), (3, 3), (5, 2)])
def test_points_and_partials_match_geomdl(p: int, q: int, rational: bool) -> None:
    s = random_surface(p, q, p + 4, q + 3, rational)
    g = geomdl_surface(s)
    us = np.concatenate([[0.0, 1.0], RNG.uniform(0, 1, 6), s.knots_u[p : p + 3]])
    vs = np.concatenate([[-2.0, 3.0], RNG.uniform(-2, 3, 6), s.knots_v[q : q + 2]])
    order = 2
    ours = s.derivatives(us, vs, order)
    for i, u in enumerate(us):
        for j, v in enumerate(vs):
            skl = np.array(g.derivatives(float(u), float(v), order))  # type: ignore[attr-defined]
            for k in range(order + 1):
                for m in range(order + 1 - k):
                    assert close(ours[k, m, i, j], skl[k][m], 1e-12), (k, m, u, v)
            point = g.evaluate_single((float(u), float(v)))  # type: ignore[attr-defined]
            assert close(s(u, v), point, 1e-12)


def naive_point(s: kw.Surface, u: float, v: float, k: int = 0, m: int = 0) -> np.ndarray:
    """``sum_ij N^(k)_i(u) N^(m)_j(v) P_ij`` over every i, j (polynomial surfaces)."""
    p, q = s.degree
    n_u, n_v = s.shape
    ku, kv = s.knots_u.tolist(), s.knots_v.tolist()
    bu = [basis_derivative(ku, i, p, u, k) if k else cox_de_boor(ku, i, p, u) for i in range(n_u)]
    bv = [basis_derivative(kv, j, q, v, m) if m else cox_de_boor(kv, j, q, v) for j in range(n_v)]
    return np.einsum("i,j,ijd->d", bu, bv, s.control_net)


def test_bspline_matches_the_naive_tensor_product_of_cox_de_boor() -> None:
    s = random_surface(3, 2, 7, 5, False)
    us, vs = np.linspace(0, 1, 7), np.linspace(-2, 3, 6)
    d = s.derivatives(us, vs, 2)
    for i, u in enumerate(us):
        for j, v in enumerate(vs):
            for k, m in [(0, 0), (1, 0), (0, 1), (1, 1), (2, 0), (0, 2), (2, 2)]:
                assert close(d[k, m, i, j], naive_point(s, u, v, k, m), 1e-12), (k, m, u, v)


@pytest.mark.parametrize(("kx", "ky"), [(1, 1), (3, 3), (3, 2), (5, 4)])
def test_function_grids_match_scipy_rect_bivariate_spline(kx: int, ky: int) -> None:
    interpolate = pytest.importorskip("scipy.interpolate")
    x, y = np.linspace(0, 2, 11), np.linspace(-1, 1, 9)
    z = np.sin(3 * x)[:, None] * np.cos(2 * y)[None, :] + x[:, None] * y[None, :] ** 2
    rbs = interpolate.RectBivariateSpline(x, y, z, kx=kx, ky=ky, s=0)
    tx, ty, c = rbs.tck
    s = kw.BSplineSurface(tx, ty, c.reshape(len(tx) - kx - 1, len(ty) - ky - 1), kx, ky)
    xs, ys = np.linspace(0, 2, 37), np.linspace(-1, 1, 23)
    assert s(xs, ys).shape == (37, 23)
    assert close(s(xs, ys), rbs(xs, ys), 1e-13)
    for dx, dy in [(1, 0), (0, 1), (1, 1), (2, 1)]:
        if dx >= kx or dy >= ky:  # fitpack's parder takes orders below the degree only
            continue
        assert close(s(xs, ys, dx, dy), rbs(xs, ys, dx=dx, dy=dy), 1e-12)
    pu, pv = RNG.uniform(0, 2, 50), RNG.uniform(-1, 1, 50)
    assert close(s(pu, pv, grid=False), rbs.ev(pu, pv), 1e-13)


def sphere(r: float = 1.0, centre: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> kw.NURBSSurface:
    """The tensor product of a half circle (meridian, in u) and a full circle (in v)."""
    circle = kw.NURBS.circle([0.0, 0.0], 1.0)
    half = kw.NURBS.arc([0.0, 0.0], 1.0, -math.pi / 2, math.pi / 2)
    mx, mz = half.control_points[:, 0], half.control_points[:, 1]
    cx, cy = circle.control_points[:, 0], circle.control_points[:, 1]
    net = np.stack([np.outer(mx, cx), np.outer(mx, cy), np.outer(mz, np.ones_like(cx))], axis=2)
    net = r * net + np.asarray(centre)
    w = np.outer(half.weights, circle.weights)
    return kw.NURBSSurface(half.knots, circle.knots, net, 2, 2, weights=w)


def test_a_nurbs_sphere_lies_on_its_implicit_equation() -> None:
    s = sphere(2.0, (1.0, -0.5, 0.25))
    (a, b), (c, d) = s.domain_u, s.domain_v
    pts = s(np.linspace(a, b, 101), np.linspace(c, d, 103))
    radius = np.linalg.norm(pts - np.array([1.0, -0.5, 0.25]), axis=-1)
    assert np.max(np.abs(radius - 2.0)) <= 1e-14 * 2.0 * 2
    # Curvature of a sphere of radius r with the normal pointing outward: K = 1/r^2,
    # H = -1/r, both principal curvatures -1/r (away from the poles).
    uu = np.linspace(a, b, 13)[1:-1]
    curv = s.curvatures(uu, np.linspace(c, d, 11))
    assert np.allclose(curv.gaussian, 0.25, rtol=1e-12, atol=0)
    assert np.allclose(np.abs(curv.mean), 0.5, rtol=1e-12, atol=0)
    n = s.normals(uu, np.linspace(c, d, 11))
    radial = (s(uu, np.linspace(c, d, 11)) - np.array([1.0, -0.5, 0.25])) / 2.0
    assert np.allclose(np.abs(np.einsum("...i,...i->...", n, radial)), 1.0, rtol=0, atol=1e-13)


def test_a_cylinder_has_zero_gaussian_and_half_inverse_radius_mean_curvature() -> None:
    circle = kw.NURBS.circle([0.0, 0.0], 3.0)
    pts, w = circle.control_points, circle.weights
    net = np.stack([np.column_stack([pts, np.full(len(pts), z)]) for z in (0.0, 5.0)], axis=1)
    s = kw.NURBSSurface(circle.knots, [0, 0, 1, 1], net, 2, 1, weights=np.column_stack([w, w]))
    u = np.linspace(*s.domain_u, 17)
    xyz = s(u, np.linspace(0, 1, 5))
    assert np.max(np.abs(np.hypot(xyz[..., 0], xyz[..., 1]) - 3.0)) <= 3e-15 * 3
    curv = s.curvatures(u, [0.2, 0.7])
    assert np.max(np.abs(curv.gaussian)) <= 1e-15
    assert np.allclose(np.abs(curv.mean), 1 / 6, rtol=1e-13, atol=0)
    ff = s.fundamental_forms(u, [0.5])
    assert np.allclose(ff.G, 25.0, rtol=1e-14) and np.max(np.abs(ff.F)) <= 1e-13


def test_grid_scattered_scalar_and_threads_give_the_same_bits() -> None:
    s = random_surface(3, 3, 8, 9, True)
    us, vs = RNG.uniform(0, 1, 160), RNG.uniform(-2, 3, 130)  # 20800 >= PARALLEL_MIN
    assert len(us) * len(vs) >= kw._core.PARALLEL_MIN
    grid = s(us, vs)
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    assert np.array_equal(grid, s(uu, vv, grid=False))
    assert np.array_equal(grid, s.points(np.stack([uu, vv], axis=-1)))
    assert np.array_equal(grid[17, 29], s(us[17], vs[29]))
    assert np.array_equal(grid[::-1], s(us[::-1], vs))
    d = s.derivatives(us[:40], vs[:30], 2)
    assert np.array_equal(d[0, 0], grid[:40, :30])
    assert np.array_equal(d[1, 2], s(us[:40], vs[:30], 1, 2))
    before = kw.get_num_threads()
    try:
        kw.set_num_threads(1)
        one = s(us, vs)
        kw.set_num_threads(3)
        three = s(us, vs)
    finally:
        kw.set_num_threads(0 if before == 0 else before)
    assert np.array_equal(one, grid) and np.array_equal(three, grid)


def test_closed_directions_wrap() -> None:
    net = RNG.uniform(-1, 1, (5, 6, 3))
    s = kw.BSplineSurface.closed(net, 3, 2)
    (a, b), (c, d) = s.domain_u, s.domain_v
    # (5.3 - 5 is 0.2999999999999998: the wrapped parameter is rounded, not the kernel.)
    assert close(s(a + 0.3, c + 0.4), s(b + 0.3, d + 0.4 - (d - c) * 2), 1e-14)
    assert np.array_equal(s(a + 0.5, c + 0.25), s(b + 0.5, d + 0.25 - (d - c) * 2))
    # Periodicity makes the surface C^(p-1) across the seam: equal values and slopes.
    assert close(s(a, [c, c + 1]), s(b, [c, c + 1]), 1e-14)
    assert close(s(a, c + 1, 1, 0), s(b, c + 1, 1, 0), 1e-13)
    t = kw.NURBSSurface.closed(net, 2, 3, weights=RNG.uniform(0.5, 2, (5, 6)), u=False)
    assert not t.periodic_u and t.periodic_v
    assert close(t(0.5, 0.0), t(0.5, 6.0), 1e-14)


def test_bezier_patch_is_the_bernstein_tensor_product() -> None:
    net = RNG.uniform(-1, 1, (4, 3, 2))
    s = kw.BezierSurface(net)
    u, v = 0.3, 0.8
    bu = [math.comb(3, i) * u**i * (1 - u) ** (3 - i) for i in range(4)]
    bv = [math.comb(2, j) * v**j * (1 - v) ** (2 - j) for j in range(3)]
    assert close(s(u, v), np.einsum("i,j,ijd->d", bu, bv, net), 1e-15)
    assert s.degree == (3, 2) and s.domain_u == (0.0, 1.0)


def test_scalar_nets_drop_the_dimension() -> None:
    s = kw.BSplineSurface.clamped(RNG.uniform(size=(4, 5)), 2, 2)
    assert s.dim == 1 and s.control_net.shape == (4, 5)
    assert s([0.1, 0.2], [0.3, 0.4, 0.5]).shape == (2, 3)
    assert s.derivatives(0.5, [0.1, 0.2], 1).shape == (2, 2, 2)
    assert s(0.5, 0.5).shape == ()


@pytest.mark.parametrize("kind", ["bezier", "bspline", "nurbs", "closed"])
def test_value_semantics(kind: str) -> None:
    net = RNG.uniform(-1, 1, (4, 5, 3))
    s: kw.Surface
    if kind == "bezier":
        s = kw.BezierSurface(net)
    elif kind == "bspline":
        s = kw.BSplineSurface.clamped(net, 2, 3)
    elif kind == "nurbs":
        s = kw.NURBSSurface.clamped(net, 3, 2, weights=RNG.uniform(0.5, 2, (4, 5)))
    else:
        s = kw.BSplineSurface.closed(net, 2, 2, u=False)
    again = pickle.loads(pickle.dumps(s))
    assert again == s and hash(again) == hash(s) and type(again) is type(s)
    assert np.array_equal(again(0.3, 0.4), s(0.3, 0.4))
    assert repr(s).startswith(f"<{type(s).__name__} degree=")
    with pytest.raises(ValueError):
        s.control_net[0, 0, 0] = 1.0
    with pytest.raises(AttributeError):
        s.degree_u = 3  # type: ignore[misc]
    svg = s._repr_svg_()
    assert svg.startswith("<svg") and svg.count("<polyline") >= 18
    assert s != kw.BSplineSurface.clamped(net + 1, 1, 1)
