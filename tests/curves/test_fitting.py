"""knotwork.fit (issue 5): interpolation, least squares, fitting to a tolerance,
smoothing and Bezier fits, side by side with scipy.

scipy gets the same parameters ``x`` and knots ``t`` as knotwork (taken from the
knotwork curve), and the comparison is on the coefficients, relative to their size:
``1e-10`` as the issue asks (both solve the same banded system with pivoting; the
measured differences are below ``1e-14``). Interpolants pass through their points to
``1e-12`` times the data's size.

Looser tolerances, each explained where used: ``make_smoothing_spline`` solves the
normal equations in a natural-spline basis and drifts by up to ``1e-6`` from a dense
QR reference that knotwork matches to ``1e-10``; GCV optimisers (scipy's bounded Brent
search in ``lam``, knotwork's golden section in ``log lam``) stop at different points of
a flat minimum.
"""

from __future__ import annotations

import doctest

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline as ScipyBSpline
from scipy.interpolate import make_interp_spline, make_lsq_spline, make_smoothing_spline

import knotwork.curves.fitting
from knotwork import Bezier, BSpline, DegreeError, KnotError
from knotwork.errors import CurveError, ParameterError, ShapeError, WeightError
from knotwork.fit import fit, fit_bezier, fit_tolerance, interpolate, parameters, smooth

REL = 1e-10


def walk(n: int, dim: int, seed: int) -> np.ndarray:
    """A random walk: no two consecutive points equal."""
    rng = np.random.default_rng(seed)
    out: np.ndarray = np.cumsum(rng.normal(size=(n, dim)) + 0.3, axis=0)
    return out


def ring(n: int, seed: int, dim: int = 2) -> np.ndarray:
    """Points around a wobbly circle, each once."""
    rng = np.random.default_rng(seed)
    a = 2 * np.pi * (np.arange(n) + 0.4 * rng.random(n)) / n
    r = 3 + rng.random(n)
    pts: np.ndarray = np.c_[r * np.cos(a), r * np.sin(a)]
    if dim > 2:
        pts = np.c_[pts, rng.normal(size=(n, dim - 2))]
    return pts


def rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(np.asarray(a) - np.asarray(b)).max() / np.abs(b).max())


def test_doctests() -> None:
    result = doctest.testmod(knotwork.curves.fitting, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 10


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5, 7])
@pytest.mark.parametrize("parametrization", ["chord", "centripetal", "uniform"])
@pytest.mark.parametrize("knots", [None, "average", "not-a-knot"])
def test_interpolants_pass_through_every_point(
    degree: int, parametrization: str, knots: str | None
) -> None:
    for dim in (1, 2, 3):
        q = walk(17, dim, degree * 10 + dim)
        c = interpolate(q, degree, parametrization=parametrization, knots=knots)
        u = parameters(q, parametrization)  # type: ignore[arg-type]
        assert np.abs(c(u) - q).max() <= 1e-12 * np.abs(q).max()
        assert c.domain == (0.0, 1.0)
    # Scalar data make a scalar curve.
    y = walk(12, 1, 3)[:, 0]
    c = interpolate(y, degree, parametrization=np.linspace(0, 2, 12), knots=knots)
    assert c(np.linspace(0, 2, 12)).shape == (12,)
    assert np.abs(c(np.linspace(0, 2, 12)) - y).max() <= 1e-12 * np.abs(y).max()


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5, 6, 7])
def test_interpolation_matches_scipy(degree: int) -> None:
    q = walk(30, 3, degree)
    x = parameters(q)
    for knots in (None, "not-a-knot"):
        c = interpolate(q, degree, knots=knots)
        s = make_interp_spline(x, q, k=degree, t=c.knots)
        assert rel(c.control_points, s.c) < REL
    # With t=None scipy builds not-a-knot knots: the same ones.
    c = interpolate(q, degree, knots="not-a-knot")
    s = make_interp_spline(x, q, k=degree)
    np.testing.assert_array_equal(c.knots, s.t)
    assert rel(c.control_points, s.c) < REL
    # Given knots pass through unchanged.
    c2 = interpolate(q, degree, knots=s.t)
    np.testing.assert_array_equal(c2.knots, s.t)
    assert rel(c2.control_points, s.c) < REL


@pytest.mark.parametrize("bc_type", ["natural", "clamped"])
def test_natural_and_clamped_cubics_match_scipy(bc_type: str) -> None:
    q = walk(20, 2, 5)
    x = parameters(q)
    c = interpolate(q, bc_type=bc_type)  # type: ignore[arg-type]
    s = make_interp_spline(x, q, k=3, bc_type=bc_type)
    np.testing.assert_array_equal(c.knots, s.t)
    assert rel(c.control_points, s.c) < REL
    order = 2 if bc_type == "natural" else 1
    for end in (0.0, 1.0):
        assert np.abs(c.derivatives(end, order)[order]).max() < 1e-9 * np.abs(q).max()


@pytest.mark.parametrize("degree", [2, 3, 4, 5])
def test_end_derivatives_match_scipy(degree: int) -> None:
    rng = np.random.default_rng(degree)
    q = walk(15, 2, degree + 40)
    x = parameters(q)
    d0, d1 = rng.normal(size=2) * 4, rng.normal(size=2) * 4
    c = interpolate(q, degree, end_derivatives=(d0, d1))
    s = make_interp_spline(x, q, k=degree, t=c.knots, bc_type=([(1, d0)], [(1, d1)]))
    assert rel(c.control_points, s.c) < REL
    np.testing.assert_allclose(c.derivatives(0.0, 1)[1], d0, rtol=1e-10)
    np.testing.assert_allclose(c.derivatives(1.0, 1)[1], d1, rtol=1e-10)
    # Derivatives of orders 1 .. k at one end, none at the other.
    k = degree - 1
    ds = rng.normal(size=(k, 2))
    c = interpolate(q, degree, end_derivatives=(ds, None))
    s = make_interp_spline(
        x, q, k=degree, t=c.knots, bc_type=([(i + 1, ds[i]) for i in range(k)], None)
    )
    assert rel(c.control_points, s.c) < REL


@pytest.mark.parametrize("degree", [1, 3, 5, 7])
def test_closed_interpolation_matches_scipy_periodic(degree: int) -> None:
    q = ring(15, degree)
    x = parameters(q, closed=True)
    c = interpolate(q, degree, closed=True)
    s = make_interp_spline(x, np.vstack([q, q[:1]]), k=degree, bc_type="periodic")
    u = np.linspace(0, 1, 301)
    assert rel(c(u), s(u)) < REL
    assert c.periodic and c.domain == (0.0, 1.0)


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5, 6])
@pytest.mark.parametrize("knots", [None, "average"])
def test_closed_interpolation_is_invariant_to_a_cyclic_shift(
    degree: int, knots: str | None
) -> None:
    n = degree + 8
    q = ring(n, degree, dim=3)
    c = interpolate(q, degree, closed=True, knots=knots)
    u = parameters(q, closed=True)
    assert np.abs(c(u[:-1]) - q).max() <= 1e-12 * np.abs(q).max()
    v = np.linspace(0, 1, 211)
    for s in range(1, n):
        cs = interpolate(np.roll(q, -s, axis=0), degree, closed=True, knots=knots)
        # The same point set, the parameter shifted by u_s: C_s(v) = C(v + u_s).
        assert np.abs(cs(v) - c(v + u[s])).max() <= 1e-12 * np.abs(q).max()


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5, 6, 7])
def test_closed_interpolation_is_smooth_across_the_seam(degree: int) -> None:
    q = ring(degree + 5, degree + 100)
    c = interpolate(q, degree, closed=True)
    a, b = c.domain
    # The pieces as an open curve: derivatives below the degree agree at the seam.
    open_curve = BSpline(c.knots, c.control_points, degree)
    da = open_curve.derivatives(a, degree - 1)
    db = open_curve.derivatives(b, degree - 1)
    scale = np.maximum(np.abs(da).max(axis=1, keepdims=True), 1.0)
    assert (np.abs(da - db) / scale).max() < 1e-10
    # And the order-p derivative jumps (a C^(p-1), not C^p, curve).
    dpa = open_curve.derivatives(a, degree)[degree]
    dpb = open_curve.derivatives(b, degree)[degree]
    assert np.abs(dpa - dpb).max() > 1e-6


@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(min_value=4, max_value=20),
    degree=st.integers(min_value=1, max_value=5),
    seed=st.integers(min_value=0, max_value=10_000),
    shift=st.integers(min_value=1, max_value=19),
)
def test_cyclic_shift_property(n: int, degree: int, seed: int, shift: int) -> None:
    if n < degree + 1:
        n = degree + 1
    q = ring(n, seed)
    s = shift % n
    c = interpolate(q, degree, closed=True)
    cs = interpolate(np.roll(q, -s, axis=0), degree, closed=True)
    u = parameters(q, closed=True)
    v = np.linspace(0, 1, 50)
    assert np.abs(cs(v) - c(v + u[s])).max() <= 1e-11 * np.abs(q).max()


@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_least_squares_matches_scipy(degree: int) -> None:
    rng = np.random.default_rng(degree)
    q = walk(300, 2, degree + 7)
    x = parameters(q)
    for n_control in (degree + 1, 25, 150, 300):
        c = fit(q, n_control, degree, fix_ends=False)
        s = make_lsq_spline(x, q, c.knots, k=degree)
        assert rel(c.control_points, s.c) < REL, n_control
        w = rng.uniform(0.1, 3.0, size=300)
        c = fit(q, n_control, degree, fix_ends=False, weights=w)
        # scipy's weights multiply the residuals, knotwork's their squares.
        s = make_lsq_spline(x, q, c.knots, k=degree, w=np.sqrt(w))
        assert rel(c.control_points, s.c) < REL, n_control


def test_least_squares_constraints() -> None:
    x = np.linspace(0, 1, 80)
    q = np.c_[np.cos(3 * x), np.sin(2 * x), x**2]
    d0, d1 = np.array([0.5, 2.0, 0.0]), np.array([-1.0, 1.0, 2.0])
    c = fit(q, 10, 3, parametrization=x, end_tangents=(d0, d1))
    np.testing.assert_array_equal(c(0.0), q[0])
    np.testing.assert_array_equal(c(1.0), q[-1])
    np.testing.assert_allclose(c.derivatives(0.0, 1)[1], d0, atol=1e-12)
    np.testing.assert_allclose(c.derivatives(1.0, 1)[1], d1, atol=1e-12)
    # Fixed ends: the least squares over the other control points, against a dense
    # lstsq of the same problem.
    c = fit(q, 10, 3, parametrization=x)
    basis = ScipyBSpline.design_matrix(x, c.knots, 3).toarray()
    rhs = q - np.outer(basis[:, 0], q[0]) - np.outer(basis[:, -1], q[-1])
    inner = np.linalg.lstsq(basis[:, 1:-1], rhs, rcond=None)[0]
    assert rel(c.control_points[1:-1], inner) < REL


def test_least_squares_recovers_a_spline() -> None:
    t = np.r_[[0.0] * 4, 0.2, 0.45, 0.5, 0.8, [1.0] * 4]
    control = walk(8, 2, 1)
    truth = BSpline(t, control, 3)
    x = np.sort(np.r_[0.0, np.random.default_rng(2).random(500), 1.0])
    c = fit(truth(x), 8, 3, parametrization=x, knots=t)
    assert rel(c.control_points, control) < 1e-12


def test_fit_tolerance() -> None:
    x = np.linspace(0, 10, 2000)
    q = np.c_[x, np.sin(x) + 0.3 * np.cos(4 * x)]
    for tol in (1e-2, 1e-4, 1e-6):
        c, err = fit_tolerance(q, tol, full_output=True)
        d = np.linalg.norm(c(parameters(q)) - q, axis=1).max()
        assert d == err and err <= tol
        assert c.n_control < 400
    assert isinstance(fit_tolerance(q, 1e-3), BSpline)
    with pytest.raises(ParameterError, match="positive"):
        fit_tolerance(q, -1.0)


def test_smoothing_matches_scipy_at_fixed_lam() -> None:
    rng = np.random.default_rng(1234)
    x = np.sort(rng.uniform(-2, 2, 200))
    y = x**3 + x**2 * np.sin(4 * x) + rng.normal(scale=1.5, size=200)
    grid = np.linspace(x[0], x[-1], 500)
    for lam in (1e-3, 0.1, 3.0):
        c = smooth(y, parametrization=x, lam=lam, penalty="second-derivative")
        s = make_smoothing_spline(x, y, lam=lam)
        # scipy drifts from the exact solution (its natural-basis normal equations: up
        # to 9e-7 relative here, growing with lam); the dense QR reference below is the
        # tight check.
        assert rel(c(grid), s(grid)) < 1e-5
        # Dense reference: lstsq of [B; sqrt(lam) D] with D the 2-point Gauss rows of
        # C'' on each span (exact for the piecewise-linear C'' of a cubic).
        t = c.knots
        basis = ScipyBSpline.design_matrix(x, t, 3).toarray()
        eye = np.eye(len(t) - 4)
        rows = []
        for a, b in zip(t[3:-4], t[4:-3]):
            if b > a:
                for g in (-1 / np.sqrt(3), 1 / np.sqrt(3)):
                    uu = (a + b) / 2 + (b - a) / 2 * g
                    rows.append(np.sqrt((b - a) / 2) * ScipyBSpline(t, eye, 3)(uu, nu=2))
        stacked = np.vstack([basis, np.sqrt(lam) * np.array(rows)])
        ref = np.linalg.lstsq(stacked, np.r_[y, np.zeros(len(rows))], rcond=None)[0]
        assert rel(c.control_points, ref) < REL


def test_smoothing_gcv_agrees_with_scipy() -> None:
    rng = np.random.default_rng(1234)
    x = np.sort(rng.uniform(-2, 2, 200))
    y = x**3 + x**2 * np.sin(4 * x) + rng.normal(scale=1.5, size=200)
    res = smooth(y, parametrization=x, penalty="second-derivative", full_output=True)
    s = make_smoothing_spline(x, y)
    grid = np.linspace(x[0], x[-1], 500)
    # Both minimise the same GCV score; the optimisers stop at different points of a
    # flat minimum (measured: 2e-7 of the range).
    assert np.abs(res.curve(grid) - s(grid)).max() < 1e-5 * np.ptp(y)
    assert 5 < res.dof < 20 and res.lam > 0


def test_smoothing_properties() -> None:
    rng = np.random.default_rng(3)
    x = np.linspace(0, 1, 300)
    truth = np.c_[np.sin(5 * x), np.cos(3 * x)]
    q = truth + rng.normal(scale=0.05, size=(300, 2))
    for penalty in ("difference", "second-derivative"):
        s = smooth(q, 30, parametrization=x, penalty=penalty, full_output=True)
        err = np.sqrt(((s.curve(x) - truth) ** 2).mean())
        assert err < 0.5 * 0.05, penalty
        assert 4 < s.dof < 30
        # lam -> infinity leaves the least-squares line in u (both penalties vanish
        # exactly on lines traversed uniformly).
        line = smooth(q, 30, parametrization=x, penalty=penalty, lam=1e12)
        ls = fit(q, 2, 1, parametrization=x, fix_ends=False)
        assert np.abs(line(x) - ls(x)).max() < 1e-6
        # lam = 0 is the plain least squares on the same knots.
        zero = smooth(q, 30, parametrization=x, penalty=penalty, lam=0.0)
        ref = fit(q, 30, 3, parametrization=x, fix_ends=False, knots=zero.knots)
        assert rel(zero.control_points, ref.control_points) < REL
    with pytest.raises(DegreeError, match="second-derivative"):
        smooth(q, degree=1, penalty="second-derivative")
    with pytest.raises(ParameterError, match="penalty"):
        smooth(q, penalty="third")  # type: ignore[call-overload]


def test_fit_bezier() -> None:
    u = np.linspace(0, 1, 40) ** 1.2
    b = Bezier([[0, 0], [1, 3], [4, 3], [5, 0], [6, 2]])
    q = b(u)
    for fix_ends in (True, False):
        f = fit_bezier(q, 4, parametrization=u, fix_ends=fix_ends)
        assert isinstance(f, Bezier)
        assert rel(f.control_points, b.control_points) < 1e-12
    # Noisy data: the unconstrained fit is the dense Bernstein least squares.
    rng = np.random.default_rng(0)
    qn = q + rng.normal(scale=0.1, size=q.shape)
    f = fit_bezier(qn, 4, parametrization=u, fix_ends=False)
    bern = ScipyBSpline.design_matrix(u, np.r_[[0.0] * 5, [1.0] * 5], 4).toarray()
    ref = np.linalg.lstsq(bern, qn, rcond=None)[0]
    assert rel(f.control_points, ref) < REL
    f = fit_bezier(qn, 3)
    np.testing.assert_array_equal(f.control_points[0], qn[0])
    with pytest.raises(DegreeError, match="too few"):
        fit_bezier(q[:3], 4)


def test_errors_name_the_cause() -> None:
    q = walk(10, 2, 0)
    dup = np.vstack([q[:4], q[3:]])
    with pytest.raises(ParameterError, match=r"points\[4\] = points\[3\]"):
        interpolate(dup)
    interpolate(dup, parametrization="uniform")  # distinct parameters: fine
    with pytest.raises(ParameterError, match="repeats points"):
        interpolate(np.vstack([q, q[:1]]), closed=True)
    with pytest.raises(DegreeError, match="too few for degree 5"):
        interpolate(q[:4], 5)
    # A closed curve needs two distinct points; fewer than degree + 1 is fine (issue 16:
    # the basis functions wrap around the period, tests/analysis/test_interpolation_ends.py).
    with pytest.raises(DegreeError, match="at least 2"):
        interpolate(q[:1], 3, closed=True)
    bad = q.copy()
    bad[3, 1] = np.nan
    for f in (interpolate, lambda p: fit(p, 5), lambda p: smooth(p), fit_tolerance_1):
        with pytest.raises(ParameterError, match=r"points\[3\]\[1\] = NaN"):
            f(bad)
    # Schoenberg-Whitney: no data under the last basis functions.
    x = np.r_[np.linspace(0, 0.4, 9), 1.0]
    with pytest.raises(KnotError, match="Schoenberg-Whitney"):
        fit(q, 6, 2, parametrization=x, knots=[0, 0, 0, 0.5, 0.7, 0.9, 1, 1, 1], fix_ends=False)
    with pytest.raises(KnotError, match="Schoenberg-Whitney"):
        interpolate(
            q[:5], 2, parametrization=[0, 0.1, 0.2, 0.3, 1], knots=[0, 0, 0, 0.8, 0.9, 1, 1, 1]
        )
    # Nearly coincident parameters: ill-conditioned, with the estimate.
    with pytest.raises(ParameterError, match=r"condition estimate \d\.\d+e\d+"):
        interpolate(
            q[:5],
            3,
            parametrization=[0, 0.3, 0.3 + 1e-13, 0.6, 1],
            knots=[0, 0, 0, 0, 0.3 + 5e-14, 1, 1, 1, 1],
        )
    with pytest.raises(ParameterError, match="strictly increasing"):
        interpolate(q[:4], 2, parametrization=[0, 0.5, 0.5, 1])
    with pytest.raises(DegreeError, match="cubics"):
        interpolate(q, 4, bc_type="natural")
    with pytest.raises(ParameterError, match="not both"):
        interpolate(q, bc_type="natural", end_derivatives=([0, 0], None))
    with pytest.raises(ShapeError, match="end_derivatives"):
        interpolate(q, end_derivatives=([0, 0, 0], None))
    with pytest.raises(ParameterError, match="parametrization"):
        interpolate(q, parametrization="arc")
    with pytest.raises(ParameterError, match="n_control"):
        fit(q, 11)
    with pytest.raises(WeightError, match="non-negative"):
        fit(q, 5, weights=-np.ones(10))
    with pytest.raises(ShapeError, match="points"):
        interpolate(np.zeros((2, 2, 2)))
    with pytest.raises(CurveError):
        fit(q, 5, end_tangents=([1.0, 0.0], None), fix_ends=False)


def fit_tolerance_1(p: np.ndarray) -> BSpline:
    return fit_tolerance(p, 1e-3)


def test_linear_cost_structure() -> None:
    """Not a timing test: the fitted systems stay banded at any size (the solvers'
    band widths depend on the degree only), checked through the results' exactness on
    a large input. The timings are in the issue's report."""
    x = np.linspace(0, 1, 100_000)
    q = np.c_[np.sin(20 * x), np.cos(13 * x)]
    c = interpolate(q, 3, parametrization=x)
    assert np.abs(c(x) - q).max() < 1e-12
    f = fit(q, 5_000, 3, parametrization=x)
    assert np.abs(f(x) - q).max() < 1e-6
