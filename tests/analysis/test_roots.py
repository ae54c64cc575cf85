"""Roots, ``solve`` and extrema against scipy's ``PPoly.roots`` and exact rational roots.

scipy converts each random spline to its piecewise power form and finds the roots of
every piece by eigenvalues (``PPoly.roots(discontinuity=True)``, which also reports a
jump across zero at a breakpoint); knotwork subdivides Bezier segments. Both must list
the same roots in the domain. Multiplicities are checked against polynomials built
from exact rational roots, whose pieces :mod:`knotwork.notes.symbolic` factors exactly
(``Polynomial.rational_roots``).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from scipy.interpolate import PPoly

import knotwork as kw
from knotwork.errors import CurveError, ParameterError
from knotwork.notes import symbolic


def _scipy_roots(knots, c, p, lo, hi, value=0.0):  # type: ignore[no-untyped-def]
    pp = PPoly.from_spline((knots, c - value, p))
    r = pp.roots(discontinuity=True, extrapolate=False)
    r = np.unique(r[np.isfinite(r) & (r >= lo) & (r <= hi)])
    # A jump across zero at a domain end, into the pieces outside it, is no root of the
    # spline on its domain: keep the ends only where the domain's own piece vanishes.
    tol = 1e-12 * max(np.abs(c - value).max(), 1.0)
    inside = [lo, np.nextafter(hi, -np.inf)]
    keep = [(x > lo and x < hi) or abs(pp(inside[int(x == hi)])) <= tol for x in r]
    return r[np.asarray(keep, dtype=bool)]


@pytest.mark.parametrize("p", range(1, 8))
def test_roots_match_ppoly(spline, p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 3, p])
    for i in range(25):
        knots, c = spline(rng, p, 0)
        f = kw.BSpline(knots, c, p)
        lo, hi = f.domain
        ours, mult = f.roots(multiplicity=True)
        want = _scipy_roots(knots, c, p, lo, hi)
        assert len(ours) == len(want), f"{p},{i}: {ours} vs {want}"
        np.testing.assert_allclose(ours, want, rtol=0, atol=1e-9 * (hi - lo), err_msg=f"{p},{i}")
        # Each root is one (|f| at rounding level, from one side at a jump of the spline),
        # except a jump across zero at a knot (multiplicity 0).
        r = ours[mult > 0]
        gap = np.minimum(abs(f(r)), abs(f(np.maximum(np.nextafter(r, -np.inf), lo))))
        assert np.all(gap <= 1e-9 * np.abs(c).max())


@pytest.mark.parametrize("p", [1, 2, 3, 5])
def test_solve_one_coordinate_matches_ppoly(spline, p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 4, p])
    for i in range(15):
        knots, c = spline(rng, p, 2)
        curve = kw.BSpline(knots, c, p)
        lo, hi = curve.domain
        value = float(np.median(c[:, 1]))
        ours, mult = curve.solve(value, 1, multiplicity=True)
        want = _scipy_roots(knots, c[:, 1], p, lo, hi, value)
        assert len(ours) == len(want), f"{p},{i}"
        np.testing.assert_allclose(ours, want, rtol=0, atol=1e-9 * (hi - lo))
        # Each is a root of the value (from one side at a jump of the spline itself).
        r = ours[mult > 0]
        left = np.maximum(np.nextafter(r, -np.inf), lo)
        gap = np.minimum(abs(curve(r)[:, 1] - value), abs(curve(left)[:, 1] - value))
        assert np.all(gap <= 1e-9 * np.abs(c).max())


def _exact_roots(knots, control, p):  # type: ignore[no-untyped-def]
    """The roots of the exact pieces, ``{root: multiplicity}``, by the rational root
    theorem (``Polynomial.rational_roots``), the higher multiplicity at a shared knot."""
    pieces = symbolic.curve_pieces(knots, p)
    found: dict[Fraction, int] = {}
    for pc in pieces:
        poly = sum((w * Fraction(c) for w, c in zip(pc.weights, control)), symbolic.Polynomial(()))
        for r, mult in poly.rational_roots():
            if pc.interval[0] <= r <= pc.interval[1]:
                found[r] = max(found.get(r, 0), mult)
    return found


# Splines whose coefficients and knots are exact in binary, whose pieces have rational
# roots of known multiplicity: a product of linear factors in Bernstein form (integer
# coefficients), the notes' quadratic with a double root, and piecewise ones.
EXACT = [
    # (u - 1/2)^2 (u - 1/4) (u - 3/4) as a quartic Bezier: 1/4 (1), 1/2 (2), 3/4 (1).
    ([0] * 5 + [1] * 5, None, 4),
    ([0, 0, 0, 1, 1, 1], [1, -1, 1], 2),  # (1 - 2u)^2
    ([0, 0, 0, 1, 2, 2, 2], [1, -1, 1, 3], 2),  # (1 - u)(1 - 3u) on [0, 1]
    ([0, 0, 0, 0, 1, 2, 2, 2, 2], [0, 0, 0, 1, 1], 3),  # u^3 / 4 on [0, 1]: 0 (3)
]


def _bernstein_of_roots(roots: list[Fraction]) -> list[Fraction]:
    """Bernstein coefficients on [0, 1] of prod (u - r), exactly."""
    n = len(roots)
    poly = symbolic.Polynomial((1,))
    for r in roots:
        poly = poly * symbolic.Polynomial((-r, 1))
    a = list(poly.coefficients) + [Fraction(0)] * (n + 1 - len(poly.coefficients))
    return [
        sum(Fraction(math.comb(i, j), math.comb(n, j)) * a[j] for j in range(i + 1))
        for i in range(n + 1)
    ]


@pytest.mark.parametrize("case", range(len(EXACT)))
def test_multiplicities_match_exact_rational_roots(case):  # type: ignore[no-untyped-def]
    knots, control, p = EXACT[case]
    if control is None:  # (u - 1/2)^2 (u - 1/4)(u - 3/4), scaled to integer coefficients
        roots = [Fraction(1, 2), Fraction(1, 2), Fraction(1, 4), Fraction(3, 4)]
        exact = _bernstein_of_roots(roots)
        scale = math.lcm(*(b.denominator for b in exact))
        control = [scale * b for b in exact]
        assert all(float(b) == b for b in control)
    want = _exact_roots(knots, control, p)
    f = kw.BSpline(knots, [float(c) for c in control], p)
    u, m = f.solve(multiplicity=True)
    order = sorted(want)
    np.testing.assert_allclose(u, [float(r) for r in order], rtol=0, atol=1e-12)
    assert m.tolist() == [want[r] for r in order]


def test_double_root_of_the_notes_quadratic():
    # (1-u)^2 - 2u(1-u) + u^2 = (1 - 2u)^2 on the notes' knots (0,0,0,1,1,1).
    f = kw.BSpline([0, 0, 0, 1, 1, 1], [1, -1, 1], 2)
    u, m = f.solve(multiplicity=True)
    assert (u.tolist(), m.tolist()) == ([0.5], [2])
    assert symbolic.Polynomial((1, -4, 4)).rational_roots() == ((Fraction(1, 2), 2),)


def test_jump_across_zero_is_a_root_of_multiplicity_zero():
    # Degree 0: -1 on [0, 1), +2 on [1, 2]: scipy's discontinuity=True reports 1.
    f = kw.BSpline([0, 1, 2], [-1, 2], 0)
    u, m = f.solve(multiplicity=True)
    assert (u.tolist(), m.tolist()) == ([1.0], [0])
    assert _scipy_roots(np.array([0.0, 1, 2]), np.array([-1.0, 2]), 0, 0, 2).tolist() == [1.0]


@pytest.mark.parametrize("p", [2, 3, 4, 6])
def test_extrema_are_roots_of_the_derivative(spline, p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 5, p])
    for _ in range(10):
        knots, c = spline(rng, p, 0)
        f = kw.BSpline(knots, c, p)
        lo, hi = f.domain
        ext = f.extrema()
        d = PPoly.from_spline((knots, c, p)).derivative()
        inner = d.roots(discontinuity=True, extrapolate=False)
        inner = np.unique(inner[np.isfinite(inner) & (inner > lo) & (inner < hi)])
        # A double root of f' (no sign change) is no extremum: keep sign changes only.
        h = 1e-7 * (hi - lo)
        inner = inner[np.sign(d(inner - h)) != np.sign(d(inner + h))]
        # Knots of multiplicity degree + 1, where the spline itself jumps.
        values, counts = np.unique(knots, return_counts=True)
        jumps = values[(counts > p) & (values > lo) & (values < hi)]
        want = np.unique(np.concatenate([[lo, hi], inner, jumps]))
        np.testing.assert_allclose(ext, want, rtol=0, atol=1e-9 * (hi - lo))
        # The global extrema are among them (with both one-sided values at a jump).
        grid = np.linspace(lo, hi, 2001)
        sides = np.concatenate([f(ext), f(np.maximum(np.nextafter(ext, -np.inf), lo))])
        assert sides.max() >= f(grid).max() - 1e-12 * np.abs(c).max()
        assert sides.min() <= f(grid).min() + 1e-12 * np.abs(c).max()


# --- bad input --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "error", "argument", "rule"),
    [
        (lambda c: c.solve(float("nan"), 0), ParameterError, "value", "finite"),
        (lambda c: c.solve(0.0, 2), CurveError, "coordinate", None),
        (lambda c: c.solve(0.0), ParameterError, "coordinate", "given"),
        (lambda c: c.roots(), ParameterError, "curve", "scalar"),
        (lambda c: c.extrema(5), CurveError, "coordinate", None),
    ],
)
def test_bad_input(call, error, argument, rule):  # type: ignore[no-untyped-def]
    c = kw.BSpline.clamped([[0, 0], [1, 2], [3, 1]], 2)
    before = c.control_points.copy()
    with pytest.raises(error) as err:
        call(c)
    assert err.value.argument == argument
    if rule is not None:
        assert err.value.rule == rule
    np.testing.assert_array_equal(c.control_points, before)


def test_constant_stretch_has_infinitely_many_roots():
    f = kw.BSpline([0, 0, 1, 2, 3, 3], [1, 0, 0, 1], 1)
    with pytest.raises(CurveError) as err:
        f.roots()
    assert err.value.rule == "finitely_many"
    with pytest.raises(CurveError):
        symbolic.Polynomial(()).rational_roots()
