"""Every evaluation kernel held to references that share no code with it.

The judges: ``tests/naive.py`` (de Boor's algorithm and the derivative curve in exact
rational arithmetic, ``fractions.Fraction``) and ``scipy.interpolate.BSpline`` on the
same knots and coefficients. Every kernel is forced in turn (``knotwork._core.
_force_kernel``: the power form, the Bernstein form, de Boor, the portable lanes), so
that each is proven on any machine. The bound tested is the one ``docs/accuracy.md``
documents; each defect of issue 10 has a regression test here that fails on the kernels
it was found in.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import knotwork as kw
from knotwork import _core


def _load_naive() -> Any:
    """tests/ is not a package (pytest runs with --import-mode=importlib): load by path."""
    path = Path(__file__).with_name("naive.py")
    spec = importlib.util.spec_from_file_location("knotwork_tests_naive", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


naive = sys.modules.get("knotwork_tests_naive") or _load_naive()


def corner_knots(spans: int, degree: int, corner: int) -> list[float]:
    """Clamped uniform knots ``k / spans`` with ``corner / spans`` repeated ``degree``
    times: a C0 corner there."""
    inner: list[float] = []
    for k in range(1, spans):
        inner += [k / spans] * (degree if k == corner else 1)
    return [0.0] * (degree + 1) + inner + [1.0] * (degree + 1)


@pytest.mark.parametrize("degree", [3, 4, 5])
@pytest.mark.parametrize("spans", [3, 6, 7, 10, 12])
def test_first_derivative_one_ulp_below_a_c0_corner(degree: int, spans: int) -> None:
    """Regression (issue 10, a wrong span one ulp below a knot): one ulp below a C0
    corner a batch took the right-hand span (the bucket guess rounded up and the search
    only moved forward), e.g. at 5/6 on knots k/6; the exact left-hand derivative is the
    judge, alone, in a sorted batch and in an unsorted one."""
    rng = np.random.default_rng(spans * 10 + degree)
    for corner in range(1, spans):
        t = corner_knots(spans, degree, corner)
        control = rng.uniform(-2, 2, (len(t) - degree - 1, 2))
        c = kw.BSpline(t, control, degree)
        u = float(np.nextafter(corner / spans, 0.0))
        want = np.array([float(x) for x in naive.exact_bspline(t, control, degree, u, 1)])
        sorted_batch = np.sort(np.r_[np.linspace(0, 1, 401), u])
        unsorted_batch = np.r_[rng.uniform(0, 1, 400), u]
        for batch in (np.array([u]), sorted_batch, unsorted_batch):
            at = int(np.flatnonzero(batch == u)[0])
            got = c(batch, 1)[at]
            np.testing.assert_allclose(
                got, want, rtol=1e-12, atol=1e-12, err_msg=f"{corner}/{spans}"
            )


EPS = float(np.finfo(float).eps) / 2  # the unit roundoff u = 2^-53

# Every kernel configuration: the library's choice with and without the AVX2 lanes, and
# each kernel forced for every curve.
CONFIGS = [
    ("auto", False),
    ("auto", True),
    ("power", False),
    ("power", True),
    ("bernstein", False),
    ("deboor", False),
]


@pytest.fixture(params=CONFIGS, ids=[f"{k}{'-portable' if p else ''}" for k, p in CONFIGS])
def config(request: pytest.FixtureRequest) -> Any:
    kernel, portable = request.param
    _core._force_kernel(kernel, portable)
    yield request.param
    _core._force_kernel("auto", False)


# ---------------------------------------------------------------------------------
# Generated curves: every degree 0..10 and a few high ones, every kind of knots.
# ---------------------------------------------------------------------------------


def knot_vectors(p: int, rng: np.random.Generator) -> list[tuple[str, list[float]]]:
    """Clamped, unclamped, non-uniform, non-dyadic uniform (k/3, k/6, k/10) knots, and
    each multiplicity 2 .. p + 1 at an interior knot (of k/6)."""
    spans = 4
    out: list[tuple[str, list[float]]] = []
    uniform = [k / 6 for k in range(1, spans)]
    out.append(("clamped k/6", [0.0] * (p + 1) + uniform + [spans / 6] * (p + 1)))
    for den in (3, 10):
        out.append((f"unclamped k/{den}", [k / den for k in range(2 * p + spans + 1)]))
    inner = sorted(rng.uniform(0.1, 0.9, spans - 1).tolist())
    out.append(("non-uniform", [0.0] * (p + 1) + inner + [1.0] * (p + 1)))
    for m in range(2, p + 2) if p <= 5 else (2, p, p + 1):
        knots = [0.0] * (p + 1) + [1 / 6] + [2 / 6] * m + [3 / 6] + [4 / 6] * (p + 1)
        out.append((f"multiplicity {m}", knots))
    return out


DEGREES = [*range(11), 15, 24, 25]


def generated() -> list[tuple[str, list[float], np.ndarray, int]]:
    rng = np.random.default_rng(2026)
    curves = []
    for p in DEGREES:
        for name, knots in knot_vectors(p, rng):
            if p > 10 and not name.startswith("clamped"):
                continue
            n = len(knots) - p - 1
            curves.append((f"p={p} {name}", knots, rng.uniform(-2, 2, (n, 2)), p))
    return curves


CURVES = generated()


class Exact:
    """The exact values of one curve at many parameters and orders, computed once."""

    def __init__(self, knots: list[float], control: np.ndarray, p: int) -> None:
        self.knots, self.control, self.p = knots, control.tolist(), p
        self.cache: dict[tuple[float, int], tuple[np.ndarray, float]] = {}

    def at(self, u: float, order: int) -> tuple[np.ndarray, float]:
        """``P^(order)(u)`` exactly (rounded once, to float) and the bound's scale."""
        key = (u, order)
        if key not in self.cache:
            if order > self.p:
                self.cache[key] = (np.zeros(len(self.control[0])), 0.0)
            else:
                value = naive.exact_bspline(self.knots, self.control, self.p, u, order)
                scale = naive.exact_bound_scale(self.knots, self.control, self.p, u, order)
                self.cache[key] = (np.array([float(v) for v in value]), float(scale))
        return self.cache[key]


EXACT = {name: Exact(t, c, p) for name, t, c, p in CURVES}


def orders(p: int) -> list[int]:
    """Every derivative order up to the degree + 1 (zero there) for low degrees; the
    first, the second and the last two above."""
    return list(range(p + 2)) if p <= 6 else [0, 1, 2, p - 1, p, p + 1]


def bound(p: int, order: int, scale: float) -> float:
    """The documented bound (docs/accuracy.md): ``(4 q + 4 k + 8) u 3^q M`` with
    ``q = p - k`` and ``M`` the scale from ``naive.exact_bound_scale``."""
    q = max(p - order, 0)
    return (4 * q + 4 * order + 8) * EPS * 3.0**q * scale


@pytest.mark.parametrize(("name", "knots", "control", "p"), CURVES, ids=[c[0] for c in CURVES])
def test_every_kernel_within_its_bound_of_the_exact_value(
    config: Any, name: str, knots: list[float], control: np.ndarray, p: int
) -> None:
    """Values and derivatives of every order at each knot, one ulp either side, between
    and outside the domain, against exact rational arithmetic."""
    c = kw.BSpline(knots, control, p)
    us = np.array(naive.knot_parameters(knots, p))
    exact = EXACT[name]
    for order in orders(p):
        got = c(us, order, extrapolate=True)
        for u, g in zip(us, got):
            want, scale = exact.at(float(u), order)
            err = float(np.max(np.abs(g - want)))
            assert err <= bound(p, order, scale), (
                f"{name} {config} order {order} u={u!r}: {g} vs {want}, error {err:.3e}, "
                f"bound {bound(p, order, scale):.3e}"
            )


# ---------------------------------------------------------------------------------
# One parameter, one answer.
# ---------------------------------------------------------------------------------


def one_answer_curves() -> list[tuple[str, Any]]:
    rng = np.random.default_rng(7)
    out: list[tuple[str, Any]] = []
    out.append(("clamped p=25", kw.BSpline.clamped(rng.uniform(-2, 2, (30, 3)), 25)))
    for p in (0, 1, 2, 3, 5):
        n = p + 9
        pts = rng.uniform(-2, 2, (n, 3))
        out.append((f"clamped p={p}", kw.BSpline.clamped(pts, p)))
        out.append((f"knots k/6 p={p}", kw.BSpline([k / 6 for k in range(n + p + 1)], pts, p)))
        if p >= 1:
            out.append((f"closed p={p}", kw.BSpline.closed(pts, p)))
            t = kw.BSpline.clamped(pts, p).knots
            out.append((f"NURBS p={p}", kw.NURBS(t, pts, rng.uniform(0.5, 2, n), p)))
        out.append((f"Bezier p={p}", kw.Bezier(rng.uniform(-2, 2, (p + 1, 3)))))
    return out


ONE_ANSWER = one_answer_curves()


def batch_for(curve: Any) -> np.ndarray:
    """More parameters than the threads' threshold: the knots, one ulp either side,
    random ones, sorted and then shuffled, inside the domain."""
    a, b = curve.domain
    rng = np.random.default_rng(1)
    knots = np.asarray(getattr(curve, "knots", [a, b]), dtype=float)
    knots = knots[(knots >= a) & (knots <= b)]
    near = np.r_[knots, np.nextafter(knots, -np.inf), np.nextafter(knots, np.inf)]
    near = near[(near >= a) & (near <= b)]
    u = np.r_[np.linspace(a, b, 17000), near]
    return np.r_[np.sort(u), rng.permutation(u)]


def queries(curve: Any) -> list[tuple[str, Any]]:
    """Every method that takes many parameters, as ``f(u)``."""
    p = curve.degree
    qs: list[tuple[str, Any]] = [("call", lambda u: curve(u))]
    qs += [(f"nu={k}", lambda u, k=k: curve(u, k)) for k in range(1, min(p, 3) + 2)]
    if hasattr(curve, "derivatives"):
        qs.append(("derivatives", lambda u: curve.derivatives(u, min(p, 3) + 1)))
    if p >= 2:
        qs += [("curvature", curve.curvature), ("tangent", curve.tangent)]
    if isinstance(curve, kw.BSpline) and not curve.periodic:
        t, q = curve.knots, curve.degree
        qs.append(("basis", lambda u: kw.basis(t, q, u)))
        qs.append(("basis_derivatives", lambda u: kw.basis_derivatives(t, q, u, 2)))
    return qs


def assert_same_bits(got: np.ndarray, want: np.ndarray, what: str) -> None:
    assert got.shape == want.shape and got.tobytes() == want.tobytes(), what


@pytest.mark.parametrize(("name", "curve"), ONE_ANSWER, ids=[c[0] for c in ONE_ANSWER])
def test_one_parameter_one_answer(config: Any, name: str, curve: Any) -> None:
    """``f(u)[i] == f(u[i])`` bit for bit for every query, with one thread and four,
    shuffled, and into ``out=``."""
    u = batch_for(curve)
    singles = u[:: max(1, len(u) // 20)]
    for what, f in queries(curve):
        try:
            kw.set_num_threads(1)
            one_thread = np.asarray(f(u))
            kw.set_num_threads(4)
            many = np.asarray(f(u))
        except kw.CurveError:
            continue  # an undefined frame (zero speed) somewhere: not this test's subject
        finally:
            kw.set_num_threads(0)
        assert_same_bits(many, one_thread, f"{name} {what}: threads")
        axis = 1 if what in ("derivatives", "basis_derivatives") else 0
        index = {x: i for i, x in enumerate(u)}
        for x in singles:
            alone = np.asarray(f(np.array([x])))
            row = np.take(many, [index[x]], axis=axis)
            assert_same_bits(alone, row, f"{name} {what} at u={x!r}")
            scalar = np.asarray(f(float(x)))
            assert_same_bits(scalar.reshape(alone.shape), alone, f"{name} {what} scalar u={x!r}")


@pytest.mark.parametrize(("name", "curve"), ONE_ANSWER[:12], ids=[c[0] for c in ONE_ANSWER[:12]])
def test_one_answer_with_out(config: Any, name: str, curve: Any) -> None:
    u = batch_for(curve)
    want = curve(u)
    out = np.full_like(want, np.nan)
    curve(u, out=out)
    assert_same_bits(out, want, f"{name} out=")
    if hasattr(curve, "derivatives"):
        d = curve.derivatives(u, 2)
        out = np.full_like(d, np.nan)
        curve.derivatives(u, 2, out=out)
        assert_same_bits(out, d, f"{name} derivatives out=")


def test_paths_agree_on_the_power_form_to_the_bit() -> None:
    """The AVX2 lanes and the portable ones compute the same bits (no fused
    multiply-adds), for every kernel."""
    rng = np.random.default_rng(3)
    for p in (1, 2, 3, 5, 8):
        c = kw.BSpline.clamped(rng.uniform(-2, 2, (40, 3)), p)
        u = np.r_[np.linspace(0, c.domain[1], 5001), rng.uniform(0, c.domain[1], 5001)]
        for kernel in ("auto", "power", "bernstein", "deboor"):
            _core._force_kernel(kernel, False)
            fast = c(u, extrapolate=True)
            _core._force_kernel(kernel, True)
            portable = c(u, extrapolate=True)
            _core._force_kernel("auto", False)
            assert_same_bits(portable, fast, f"p={p} {kernel}")


# ---------------------------------------------------------------------------------
# The defects of issue 10, each pinned.
# ---------------------------------------------------------------------------------


def test_constant_bezier_is_its_point_exactly() -> None:
    """Regression: a constant degree-7 Bezier curve evaluated to 0.9999999999999999 in an
    array (the scaled Bernstein form) and exactly 1 alone."""
    for n in (1, 3, 7, 20, 60):
        for value in (1.0, 0.1, -3.7e-5, 1e300):
            b = kw.Bezier(np.full((n + 1, 2), value))
            u = np.linspace(0, 1, 1001)
            assert np.all(b(u) == value), (n, value)
            assert np.all(b(0.3) == value)


def test_elevated_line_stays_on_its_line() -> None:
    """A degree-elevated line: a coordinate all its points share is reproduced exactly,
    equal coordinates stay equal, and the others stay within rounding of the line."""
    line = kw.Bezier([[0.0, 0.5, 0.0], [1.0, 0.5, 1.0]])
    for times in (1, 4, 9):
        e = line.elevate(times)
        u = np.linspace(0, 1, 777)
        pts = e(u)
        assert np.all(pts[:, 1] == 0.5)
        assert np.array_equal(pts[:, 0], pts[:, 2])
        assert np.max(np.abs(pts[:, 0] - u)) <= 4 * (times + 1) * EPS


def test_high_degree_bezier_near_the_largest_floats_is_finite() -> None:
    """Regression: a degree-50 Bezier curve with coordinates near 1e300 gave NaN in a
    batch (C(50, 25) 1e300 overflows) but finite values one point at a time."""
    rng = np.random.default_rng(50)
    pts = rng.uniform(1e300, 2e300, (51, 2))
    b = kw.Bezier(pts)
    u = np.linspace(0, 1, 500)
    batch = b(u)
    assert np.all(np.isfinite(batch))
    exact = [float(naive.exact_bezier(pts.tolist(), float(x))[0]) for x in u[::50]]
    np.testing.assert_allclose(batch[::50, 0], exact, rtol=1e-13)
    np.testing.assert_array_equal(np.array([b(x) for x in u]), batch)


def sin_interpolant() -> tuple[Any, Any]:
    scipy_interpolate = pytest.importorskip("scipy.interpolate")
    x = np.linspace(0, 1, 100) ** 3
    s = scipy_interpolate.make_interp_spline(x, np.sin(20 * x), k=3)
    return s, kw.BSpline(s.t, s.c[:, None], 3)


def test_extrapolation_does_not_depend_on_the_batch() -> None:
    """Regression: b(-1.0, extrapolate=True) on the not-a-knot cubic interpolant of
    sin(20 x) at x = linspace(0, 1, 100)**3 was 1314.532 alone (relative error 9e-4) and
    right to 3e-8 in a batch of 400; derivatives() on one point likewise. The exact
    value and the documented bound are the judges, scipy a second opinion."""
    s, b = sin_interpolant()
    exact = naive.exact_bspline(s.t.tolist(), s.c[:, None].tolist(), 3, -1.0)
    want = float(exact[0])
    alone = b(-1.0, extrapolate=True)[0]
    batch = b(np.r_[-1.0, np.linspace(0, 1, 399)], extrapolate=True)[0, 0]
    assert alone == batch
    scale = float(naive.exact_bound_scale(s.t.tolist(), s.c[:, None].tolist(), 3, -1.0, 0))
    assert abs(alone - want) <= bound(3, 0, scale)
    assert abs(alone - want) <= 3e-8 * abs(want)
    assert abs(alone - want) <= 10 * abs(float(s(-1.0)) - want) + 1e-8 * abs(want)
    ders = b.derivatives(-1.0, 2, extrapolate=True)
    many = b.derivatives(np.r_[-1.0, np.linspace(0, 1, 399)], 2, extrapolate=True)
    assert_same_bits(ders, many[:, :1].reshape(ders.shape), "derivatives")
    for k in range(3):
        want_k = float(naive.exact_bspline(s.t.tolist(), s.c[:, None].tolist(), 3, -1.0, k)[0])
        assert abs(ders[k][0] - want_k) <= 1e-7 * abs(want_k), k


def test_far_extrapolation_is_finite_and_accurate() -> None:
    """Regression: c(1e16, extrapolate=True) was off by orders of magnitude and
    c(-1e18, extrapolate=True) NaN where scipy is finite (the basis recursion's
    denominators (t - u) + (u - t') cancelled)."""
    scipy_interpolate = pytest.importorskip("scipy.interpolate")
    pts = [[0.0], [1.0], [3.0], [2.0], [5.0]]
    c = kw.BSpline.clamped(pts, 3)
    ref = scipy_interpolate.BSpline(np.asarray(c.knots), np.ravel(pts), 3)
    for u in (1e16, -1e18, 1e100, -3e7):
        want = float(naive.exact_bspline(list(c.knots), pts, 3, u)[0])
        got = c(u, extrapolate=True)[0]
        assert np.isfinite(got)
        assert abs(got - want) <= 1e-14 * abs(want), u
        np.testing.assert_allclose(got, ref(u), rtol=1e-13)


def test_knots_1e200_apart() -> None:
    """Regression: knots spaced 1e-200 apart gave NaN everywhere (the power form's
    coefficients were derivatives times h^j: h^3 underflows, N''' overflows)."""
    for p in (1, 2, 3, 5):
        t = [k * 1e-200 for k in range(2 * p + 6)]
        n = len(t) - p - 1
        pts = np.arange(float(n))[:, None] ** 2
        c = kw.BSpline(t, pts, p)
        a, b = c.domain
        u = np.linspace(a, b, 300)
        got = c(u)
        assert np.all(np.isfinite(got))
        for x, g in zip(u[::37], got[::37]):
            want = float(naive.exact_bspline(t, pts.tolist(), p, float(x))[0])
            assert abs(g[0] - want) <= 64 * EPS * n * n, (p, x)
        assert np.all(np.isfinite(c(u, 1)))  # first derivatives near 1e200, finite


def test_coordinates_near_the_largest_floats() -> None:
    """Control points near 1.7e308 (the studio answered 500: the per-span forms
    overflowed) evaluate finitely, within the bound of the exact value, on every path."""
    pts = [[0.0, 0.0], [1.7e308, 1.7e308], [-1.7e308, 1.0], [1.0, 1.0]]
    c = kw.BSpline.clamped(pts, 3)
    u = np.linspace(0, 1, 201)
    for kernel in ("auto", "power", "bernstein", "deboor"):
        _core._force_kernel(kernel, False)
        got = c(u)
        _core._force_kernel("auto", False)
        assert np.all(np.isfinite(got)), kernel
        for x, g in zip(u[::20], got[::20]):
            want = [float(v) for v in naive.exact_bspline(list(c.knots), pts, 3, float(x))]
            scale = float(naive.exact_bound_scale(list(c.knots), pts, 3, float(x), 0))
            assert np.max(np.abs(g - want)) <= bound(3, 0, scale), (kernel, x)
