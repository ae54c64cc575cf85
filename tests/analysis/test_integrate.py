"""Antiderivatives and integrals against scipy, exact fractions and closed forms.

scipy is the reference for random splines (degrees 0-7, repeated knots, scalar and
vector coefficients): ``BSpline.antiderivative`` for the antiderivative and
``BSpline.integrate`` for integrals over the domain, extrapolated and periodic ranges.
An integral is a difference ``F(b) - F(a)`` of antiderivative values, each rounded
relative to its own size, so the tolerance is ``1e-14`` times the antiderivative's
size at the ends (its largest coefficient, and its values at ``a`` and ``b``), by
scipy's numbers alone.

Exact references: :mod:`knotwork.notes.symbolic` integrates the notes' exercises piece
by piece in fractions, and ``int N_{i,p} = (t_{i+p+1} - t_i) / (p + 1)`` is the closed
form it must agree with.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from scipy.interpolate import BSpline as ScipyBSpline
from scipy.interpolate import PPoly

import knotwork as kw
from knotwork.errors import ControlPointError, DegreeError, DomainError, ParameterError
from knotwork.notes import symbolic

DEGREES = range(8)
PER_DEGREE = 25
REL = 1e-14


def _cases(spline, p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([20261222, 16, p])
    for i in range(PER_DEGREE):
        dim = int(rng.integers(0, 4))
        knots, c = spline(rng, p, dim)
        yield i, rng, knots, c


def _size(ad: ScipyBSpline, *x: float) -> float:
    """What ``F(b) - F(a)`` rounds against: the antiderivative of ``sum |c_i| N_i``
    over the knots (the running sums' size), and ``sum_i |N_i(x)| |Q_i|`` at the ends
    (the size of the sum that evaluates ``F``; outside the domain the ``N_i`` of the
    end span grow and alternate), with scipy's basis functions."""
    t, k = ad.t, ad.k
    n = len(t) - k - 1
    q = np.abs(ad.c[:n]).reshape(n, -1)
    sizes = [float(np.max(np.sum(np.abs(np.diff(ad.c[:n], axis=0)), axis=0)))]
    for u in x:
        # The span that evaluates u: the first or last non-empty one of the domain, its
        # k + 1 functions on their own 2k + 2 knots (scipy's design matrix of the whole
        # vector would pick an empty span next to a repeated end knot).
        spans = [j for j in range(k, n) if t[j] < t[j + 1]]
        j = next((j for j in spans if u < t[j + 1]), spans[-1])
        j = max(j, spans[0])
        basis = ScipyBSpline.design_matrix([u], t[j - k : j + k + 2], k, extrapolate=True)
        sizes.append(float(np.max(np.abs(basis.toarray()) @ q[j - k : j + 1])))
    return max(*sizes, 1e-300)


def _quirk(knots: np.ndarray, p: int) -> bool:
    """Whether ``t[p] = t[p+1]`` or ``t[n-1] = t[n]``: scipy (1.17) then evaluates at
    the domain's ends, and extrapolates beyond them, in the empty interval next to
    them (an antiderivative is 0 there; ``PPoly``, quadrature and exact fractions
    agree with knotwork), so its integrals reaching those ends are off."""
    n = len(knots) - p - 1
    return bool(knots[n - 1] == knots[n] or knots[p] == knots[p + 1])


def _pp_integral(knots, c, p, a, b):  # type: ignore[no-untyped-def]
    """``int_a^b`` by scipy's ``PPoly.from_spline`` (one coordinate at a time)."""
    if c.ndim == 1:
        return PPoly.from_spline((knots, c, p)).integrate(a, b)
    return np.array([PPoly.from_spline((knots, col, p)).integrate(a, b) for col in c.T])


def _exact_integral(knots, c, p, a, b):  # type: ignore[no-untyped-def]
    """``int_a^b`` in exact rationals: the float knots, coefficients and ends read as
    the fractions they are, integrated piece by piece by ``knotwork.notes.symbolic``."""
    pieces = symbolic.curve_pieces([Fraction(float(x)) for x in knots], p)
    x, y = Fraction(a), Fraction(b)
    sign, x, y = (1, x, y) if x <= y else (-1, y, x)
    lo, hi = pieces.domain
    w = [Fraction(0)] * pieces.n_control
    if max(x, lo) < min(y, hi):
        w = list(pieces.integral(max(x, lo), min(y, hi)))
    # Outside the domain the end spans' polynomials continue (extrapolate=True).
    for piece, s, e in [(pieces[0], x, min(y, lo)), (pieces[-1], max(x, hi), y)]:
        if s < e:
            for i in piece.active:
                w[i] += piece.weights[i].integral(s, e)
    w = [sign * v for v in w]
    cols = c.reshape(len(c), -1).T
    values = [float(sum(wi * Fraction(float(ci)) for wi, ci in zip(w, col))) for col in cols]
    return np.array(values[0] if c.ndim == 1 else values)


def _periodic_reference(knots, c, p, a, b):  # type: ignore[no-untyped-def]
    """The periodic integral from scipy's ``PPoly`` integrals: by definition, whole
    periods plus the rest wrapped into one period."""
    n = len(knots) - p - 1
    ts, te = knots[p], knots[n]
    period = te - ts
    sign, a, b = (1.0, a, b) if a <= b else (-1.0, b, a)
    whole, rest = divmod(b - a, period)
    start = ts + (a - ts) % period
    total = whole * _pp_integral(knots, c, p, ts, te)
    if start + rest <= te:
        total = total + _pp_integral(knots, c, p, start, start + rest)
    else:
        total = total + _pp_integral(knots, c, p, start, te)
        total = total + _pp_integral(knots, c, p, ts, ts + start + rest - te)
    return sign * total


@pytest.mark.parametrize("p", DEGREES)
def test_antiderivative_matches_scipy(spline, p):  # type: ignore[no-untyped-def]
    for i, rng, knots, c in _cases(spline, p):
        ours = kw.BSpline(knots, c, p)
        for order in (1, 2):
            ref = ScipyBSpline(knots, c, p).antiderivative(order)
            f = ours.antiderivative(order)
            n = len(ref.t) - ref.k - 1
            assert f.degree == ref.k == p + order
            np.testing.assert_array_equal(f.knots, ref.t, err_msg=f"case {p},{i}")
            scale = _size(ref)
            np.testing.assert_allclose(
                f.control_points.reshape(ref.c[:n].shape),
                ref.c[:n],
                rtol=0,
                atol=REL * scale,
                err_msg=f"case {p},{i} order {order}",
            )
            # Not at the domain's end: where t[n-1] = t[n] there, scipy evaluates in the
            # empty last interval (0 for an antiderivative); the integrals below use b.
            a, b = f.domain
            u = np.concatenate([rng.uniform(a, b, 20), [a]])
            np.testing.assert_allclose(f(u), ref(u), rtol=0, atol=REL * scale)


@pytest.mark.parametrize("p", DEGREES)
def test_integrate_in_domain_matches_scipy(spline, p):  # type: ignore[no-untyped-def]
    for i, rng, knots, c in _cases(spline, p):
        ours, ref = kw.BSpline(knots, c, p), ScipyBSpline(knots, c, p)
        ad = ref.antiderivative()
        lo, hi = ours.domain
        ends = [(lo, hi), (hi, lo), *rng.uniform(lo, hi, (5, 2)).tolist()]
        for j, (a, b) in enumerate(ends):
            got = ours.integrate(a, b)
            if _quirk(knots, p):
                want = _pp_integral(knots, c, p, a, b)
            else:  # a, b inside: extrapolate=True only picks scipy's antiderivative path
                want = ref.integrate(a, b, extrapolate=True)
            tol = REL * _size(ad, a, b)
            np.testing.assert_allclose(got, want, rtol=0, atol=tol, err_msg=f"{p},{i}: {a},{b}")
            if j < 3:  # exact fractions are slow: the whole domain, reversed, one more
                exact = _exact_integral(knots, c, p, a, b)
                np.testing.assert_allclose(got, exact, rtol=0, atol=tol, err_msg=f"{p},{i}")


@pytest.mark.parametrize("p", DEGREES)
def test_integrate_extrapolated_matches_scipy(spline, p):  # type: ignore[no-untyped-def]
    for i, _rng, knots, c in _cases(spline, p):
        ours, ref = kw.BSpline(knots, c, p), ScipyBSpline(knots, c, p, extrapolate=True)
        ad = ref.antiderivative()
        lo, hi = ours.domain
        width = hi - lo
        for a, b in [(lo - 0.3 * width, hi + 0.2 * width), (hi + 0.25 * width, lo + 0.5 * width)]:
            got = ours.integrate(a, b, extrapolate=True)
            tol = REL * _size(ad, a, b)
            if not _quirk(knots, p):
                want = ref.integrate(a, b, extrapolate=True)
                np.testing.assert_allclose(got, want, rtol=0, atol=tol, err_msg=f"{p},{i}: {a},{b}")
            exact = _exact_integral(knots, c, p, a, b)
            np.testing.assert_allclose(got, exact, rtol=0, atol=tol, err_msg=f"{p},{i}: {a},{b}")
        with pytest.raises(DomainError) as err:
            ours.integrate(lo - width, hi)
        assert (err.value.argument, err.value.rule) == ("a", "in_domain")


@pytest.mark.parametrize("p", DEGREES)
def test_integrate_periodic_matches_scipy(spline, p):  # type: ignore[no-untyped-def]
    for i, _rng, knots, c in _cases(spline, p):
        ours = kw.BSpline(knots, c, p)
        ref = ScipyBSpline(knots, c, p, extrapolate="periodic")
        ad = ScipyBSpline(knots, c, p).antiderivative()
        lo, hi = ours.domain
        width = hi - lo
        for a, b in [
            (lo - 2.3 * width, hi + 1.6 * width),
            (lo + 0.7 * width, lo + 1.2 * width),
            (hi + 3.1 * width, lo - 0.4 * width),
        ]:
            got = ours.integrate(a, b, extrapolate="periodic")
            want = (
                _periodic_reference(knots, c, p, a, b) if _quirk(knots, p) else ref.integrate(a, b)
            )
            periods = abs(b - a) / width + 2
            tol = REL * periods * _size(ad, lo, hi)
            np.testing.assert_allclose(got, want, rtol=0, atol=tol, err_msg=f"{p},{i}: {a},{b}")


@pytest.mark.parametrize("p", [1, 2, 3, 5])
def test_closed_curve_integrates_periodically(p):  # type: ignore[no-untyped-def]
    # On integer knots every N_{0,k}(u - i) integrates to 1 over a period, so one
    # period integrates to the sum of the points (the notes' closed periodic curve).
    rng = np.random.default_rng([16, p])
    points = rng.normal(size=(p + 3, 2))
    c = kw.BSpline.closed(points, p)
    n = len(points)
    total = points.sum(axis=0)
    scale = np.abs(points).sum()
    np.testing.assert_allclose(c.integrate(0, n), total, rtol=0, atol=REL * scale)
    np.testing.assert_allclose(c.integrate(0.5, 0.5 + n), total, rtol=0, atol=REL * scale)
    np.testing.assert_allclose(c.integrate(-2 * n, n), 3 * total, rtol=0, atol=4 * REL * scale)
    np.testing.assert_allclose(c.integrate(n, 0), -total, rtol=0, atol=REL * scale)


# The notes' exercises (with the erratum's nine knots for degree 3 on five points).
EXERCISES = [
    ((0, 0, 0, 1, 1, 1), 2),
    ((0, 0, 1, 2, 3, 3), 1),
    ((0, 0, 0, 0, 1, 2, 2, 2, 2), 3),
    ((0, 0, 1, 2, 3, 4, 4), 1),
    ((0, 1, 2, 3, 4, 5, 6, 7), 3),
]


@pytest.mark.parametrize(("knots", "p"), EXERCISES)
def test_basis_integrals_exactly(knots, p):  # type: ignore[no-untyped-def]
    funcs = symbolic.basis_pieces(knots, p)
    for i, f in enumerate(funcs):
        assert f.integral() == Fraction(knots[i + p + 1] - knots[i], p + 1)
    # The numeric antiderivative's coefficients are the running sums of these.
    n = len(knots) - p - 1
    f_num = kw.BSpline(knots, np.ones(n), p).antiderivative()
    running = [Fraction(0)]
    for f in funcs:
        running.append(running[-1] + f.integral())
    assert f_num.control_points.tolist() == [float(x) for x in running]


@pytest.mark.parametrize(("knots", "p"), EXERCISES)
def test_curve_integrals_exactly(knots, p):  # type: ignore[no-untyped-def]
    pieces = symbolic.curve_pieces(knots, p)
    n = pieces.n_control
    a, b = pieces.domain
    points = [[Fraction(i * i - 3, 1), Fraction(2 * i + 1, 3)] for i in range(n)]
    curve = kw.BSpline(knots, np.array(points, dtype=float), p)
    for lo, hi in [(a, b), (a + Fraction(1, 4), b - Fraction(3, 8)), (b, a)]:
        w = pieces.integral(lo, hi)
        exact = [sum(w[i] * points[i][k] for i in range(n)) for k in range(2)]
        got = curve.integrate(float(lo), float(hi))
        for g, e in zip(got, exact):
            assert abs(Fraction(g) - e) <= Fraction(4, 2**52) * max(1, abs(e))


def test_polynomial_integrals_are_exact():
    # int_0^1 (1 - u)^3 du = 1/4, int_{1/3}^{2} u^2 = (8 - 1/27) / 3.
    assert symbolic.Polynomial((1, -3, 3, -1)).integral(0, 1) == Fraction(1, 4)
    assert symbolic.Polynomial((0, 0, 1)).integral("1/3", 2) == Fraction(215, 81)
    f = symbolic.Polynomial((5, 0, 3)).antiderivative()
    assert f.coefficients == (0, 5, 0, 1)
    assert f.derivative() == symbolic.Polynomial((5, 0, 3))


def test_exact_integral_outside_domain_is_refused():
    pieces = symbolic.curve_pieces([0, 0, 1, 2, 3, 3], 1)
    with pytest.raises(DomainError) as err:
        pieces.integral(0, 4)
    assert (err.value.argument, err.value.rule) == ("b", "in_domain")


# --- bad input: typed errors naming argument, rule and value; the curve untouched ------


def _line() -> kw.BSpline:
    return kw.BSpline([0, 0, 1, 2, 2], [[0, 0], [1, 2], [3, 1]], 1)


@pytest.mark.parametrize(
    ("call", "error", "argument", "rule", "value"),
    [
        (lambda c: c.integrate(float("nan"), 1), ParameterError, "a", "finite", None),
        (lambda c: c.integrate(0, float("inf")), ParameterError, "b", "finite", float("inf")),
        (lambda c: c.integrate(0, 3), DomainError, "b", "in_domain", 3.0),
        (
            lambda c: c.integrate(0, 1, extrapolate="yes"),
            ParameterError,
            "extrapolate",
            "one_of",
            "yes",
        ),
        (lambda c: c.antiderivative(-1), ParameterError, "nu", None, -1),
        (lambda c: c.antiderivative(10**12), DegreeError, "nu", "size_limit", 10**12),
    ],
)
def test_bad_input(call, error, argument, rule, value):  # type: ignore[no-untyped-def]
    c = _line()
    before = (c.knots.copy(), c.control_points.copy())
    with pytest.raises(error) as err:
        call(c)
    assert err.value.argument == argument
    if rule is not None:
        assert err.value.rule == rule
    if value is not None:
        assert err.value.value == value
    np.testing.assert_array_equal(c.knots, before[0])
    np.testing.assert_array_equal(c.control_points, before[1])


def test_overflow_is_a_typed_error():
    c = kw.BSpline([0, 0, 1e300, 1e300], [1e300, 1e300], 1)
    with pytest.raises(ControlPointError) as err:
        c.antiderivative()
    assert err.value.rule == "representable"
    with pytest.raises(ControlPointError):
        c.integrate(0, 1e300)
