"""Side by side with ``scipy.interpolate.BSpline`` on 1,100 random curves.

Every curve comes from a seeded ``numpy.random.Generator`` (one seed per degree), so a
failure names a reproducible case: degree 0-10, knot vectors with repeated knots
(multiplicity up to ``degree + 1`` at the ends and in the interior, so some curves are
clamped, some unclamped, some discontinuous), dimension 1-4 and the scalar ``(n,)``
form. Parameters: every distinct knot of the domain including its last one, one ulp
below each knot, midpoints and random points between knots.

scipy is the reference: values, ``nu=`` derivatives, ``BSpline.derivative``,
``BSpline.design_matrix`` and ``extrapolate=True`` are computed by scipy alone.

Tolerances. Values: ``1e-13 * max |P_i|`` (de Boor and scipy both form convex
combinations, so each is within a few ``p * eps`` of the exact value). Derivatives and
extrapolated values are not convex combinations: the sum ``sum_i N^(k)_i(u) P_i``
cancels terms as large as ``sum_i |N^(k)_i(u)| * max |P_i|``, and rounding is relative
to that size, not to the result. So their tolerance is ``1e-13`` times that size, with
``N^(k)_i`` evaluated by scipy (for ``k = 0`` in the domain it is exactly ``1e-13 *
max |P_i|`` again, by partition of unity and non-negativity).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest
from scipy.interpolate import BSpline as ScipyBSpline

import knotwork as kw

CURVES_PER_DEGREE = 100
DEGREES = range(11)
REL = 1e-13


@dataclass
class Case:
    """One random curve, its scipy twin and the parameters to check."""

    seed: tuple[int, int]
    knots: np.ndarray
    control: np.ndarray  # (n,) for a scalar curve, else (n, dim)
    degree: int
    scalar: bool

    @property
    def scipy(self) -> ScipyBSpline:
        return ScipyBSpline(self.knots, self.control, self.degree, extrapolate=False)

    @property
    def curve(self) -> kw.BSpline:
        return kw.BSpline(self.knots, self.control, self.degree)

    @property
    def domain(self) -> tuple[float, float]:
        n = len(self.knots) - self.degree - 1
        return float(self.knots[self.degree]), float(self.knots[n])

    @property
    def scale(self) -> float:
        return float(np.max(np.abs(self.control)))

    def __repr__(self) -> str:  # what a failure prints: enough to rebuild the case
        return (
            f"Case(seed={self.seed}, degree={self.degree}, knots={self.knots.tolist()}, "
            f"control={self.control.tolist()})"
        )


def _multiplicities(rng: np.random.Generator, total: int, p: int) -> list[int]:
    """Knot multiplicities summing to ``total``: ends 1..p+1, interior 1..p+1."""
    start = int(rng.integers(1, p + 2))
    end = int(rng.integers(1, p + 2))
    if rng.random() < 0.3:  # clamped at both ends, the common case
        start = end = p + 1
    left = total - start - end
    interior = []
    repeat_chance = rng.random()  # some vectors are all simple, some full of repeats
    while left > 0:
        r = int(rng.integers(2, p + 2)) if p > 0 and rng.random() < repeat_chance else 1
        r = min(r, left)
        interior.append(r)
        left -= r
    return [start, *interior, end]


def _random_case(rng: np.random.Generator, p: int, index: int) -> Case:
    while True:
        n = p + 1 + int(rng.integers(0, 9))
        mults = _multiplicities(rng, n + p + 1, p)
        style = rng.integers(3)
        if style == 0:  # integer knots: the notes' uniform vectors
            values = np.arange(len(mults), dtype=float)
        else:  # non-uniform, shifted and scaled
            gaps = rng.uniform(0.05, 1.0, len(mults) - 1)
            values = np.concatenate([[0.0], np.cumsum(gaps)])
            values = values * 10.0 ** rng.uniform(-1, 1) + rng.uniform(-10, 10)
        knots = np.repeat(values, mults)
        if knots[p] < knots[n]:  # non-empty domain
            break
    dim = int(rng.integers(1, 5))
    scalar = dim == 1 and bool(rng.random() < 0.5)
    control = rng.normal(size=(n,) if scalar else (n, dim)) * 10.0 ** rng.uniform(-3, 3)
    return Case((p, index), knots, control, p, scalar)


def _cases(p: int) -> list[Case]:
    rng = np.random.default_rng([20261213, p])
    return [_random_case(rng, p, i) for i in range(CURVES_PER_DEGREE)]


CASES = {p: _cases(p) for p in DEGREES}


def _boundary_spans(knots: np.ndarray, p: int) -> tuple[int, int]:
    """The first and the last non-empty span of the domain ``[t_p, t_n]``."""
    n = len(knots) - p - 1
    first = int(np.searchsorted(knots, knots[p], side="right")) - 1
    last = int(np.searchsorted(knots, knots[n], side="left")) - 1
    return first, last


def scipy_eval(
    knots: np.ndarray, c: np.ndarray, p: int, u: np.ndarray, nu: int = 0, extrapolate: bool = False
) -> np.ndarray:
    """scipy's value (or ``nu``-th derivative), with one of its limits worked around.

    scipy looks for ``u = t_n`` (and, extrapolating, for ``u > t_n``) in the span
    ``[t_(n-1), t_n)``, and for ``u < t_p`` in ``[t_p, t_(p+1))``. Where a boundary knot
    is repeated inside the domain (``t_(n-1) = t_n`` or ``t_p = t_(p+1)``) that span is
    empty and scipy returns 0. There the reference is scipy again, on the one-span
    spline of the last (first) non-empty span: knots ``t_(j-p) .. t_(j+p+1)``, control
    points ``P_(j-p) .. P_j``, which is the same polynomial on that span.
    """
    u = np.asarray(u, dtype=float)
    out = ScipyBSpline(knots, c, p, extrapolate=extrapolate)(u, nu=nu)
    n = len(knots) - p - 1
    first, last = _boundary_spans(knots, p)
    for span, usual, mask in ((first, p, u < knots[p]), (last, n - 1, u >= knots[n])):
        if span == usual or not mask.any():
            continue
        piece = ScipyBSpline(knots[span - p : span + p + 2], c[span - p : span + 1], p, True)
        out[mask] = piece(u[mask], nu=nu)
    return out


def _params(case: Case, rng: np.random.Generator) -> np.ndarray:
    """Every distinct knot of the domain (its end included), one ulp below each,
    midpoints between knots and random points."""
    a, b = case.domain
    knots = np.unique(case.knots)
    inside = knots[(knots >= a) & (knots <= b)]
    below = np.nextafter(inside[1:], -np.inf)
    mids = (inside[:-1] + inside[1:]) / 2
    rand = rng.uniform(a, b, 16)
    u = np.concatenate([inside, below, mids, rand, [b, a]])
    assert u.min() >= a and u.max() <= b
    return u


def _rng(case: Case) -> np.random.Generator:
    return np.random.default_rng([7, *case.seed])


def _ref(case: Case, u: np.ndarray, nu: int = 0, extrapolate: bool = False) -> np.ndarray:
    return scipy_eval(case.knots, case.control, case.degree, u, nu, extrapolate)


def _eye(case: Case, u: np.ndarray, nu: int = 0, extrapolate: bool = False) -> np.ndarray:
    """Every basis function (or its ``nu``-th derivative) at ``u``, ``(len(u), n)``, by scipy."""
    n = len(case.knots) - case.degree - 1
    return scipy_eval(case.knots, np.eye(n), case.degree, u, nu, extrapolate)


def _tol(case: Case, u: np.ndarray, nu: int, extrapolate: bool = False) -> np.ndarray:
    """``1e-13 * max |P_i| * max(1, sum_i |N^(nu)_i(u)|)`` per parameter (see the module
    docstring), broadcastable against ``(len(u),)`` or ``(len(u), dim)``."""
    size = np.sum(np.abs(_eye(case, u, nu, extrapolate)), axis=-1)
    tol = np.maximum(size, 1.0) * case.scale * REL
    return tol if case.scalar else tol[:, None]


def _check(got: np.ndarray, want: np.ndarray, tol: np.ndarray, what: object) -> None:
    assert got.shape == want.shape, what
    err = np.abs(got - want)
    assert np.all(err <= tol), (what, float(np.max(err / tol)))


def test_there_are_at_least_1000_curves() -> None:
    cases = [c for p in DEGREES for c in CASES[p]]
    assert len(cases) >= 1000
    # The generator reaches what the module docstring promises.
    assert any(c.scalar for c in cases)
    assert {c.control.shape[1] for c in cases if not c.scalar} == {1, 2, 3, 4}
    interior_full = clamped = unclamped_end = 0
    for c in cases:
        values, counts = np.unique(c.knots, return_counts=True)
        assert counts.max() <= c.degree + 1
        assert c.domain[0] < c.domain[1]
        interior_full += int(c.degree > 0 and np.any(counts[1:-1] == c.degree + 1))
        clamped += int(counts[0] == counts[-1] == c.degree + 1)
        unclamped_end += int(c.domain[1] < values[-1])
    assert min(interior_full, clamped, unclamped_end) > 100


def test_the_workaround_is_needed() -> None:
    """scipy alone returns 0 at the domain's end when ``t_(n-1) = t_n`` (see scipy_eval)."""
    t = np.array([0.0, 1.0, 2.0, 2.0, 3.0])  # degree 1, domain [1, 2], 2 repeated inside it
    c = np.array([1.0, 2.0, 3.0])
    assert ScipyBSpline(t, c, 1)(2.0) == 0.0
    assert scipy_eval(t, c, 1, np.array([2.0, 2.5]), extrapolate=True).tolist() == [2.0, 2.5]


@pytest.mark.parametrize("p", DEGREES)
def test_values_on_and_between_knots(p: int) -> None:
    for case in CASES[p]:
        u = _params(case, _rng(case))
        _check(case.curve(u), _ref(case, u), REL * case.scale, case)
        # The domain's end evaluates (the last non-empty span is closed on the right),
        # and a scalar u gives one point.
        b = np.array([case.domain[1]])
        _check(case.curve(b[0]), _ref(case, b)[0], REL * case.scale, case)


@pytest.mark.parametrize("p", DEGREES)
def test_derivatives_in_one_pass(p: int) -> None:
    for case in CASES[p]:
        u = _params(case, _rng(case))
        got = case.curve.derivatives(u, 3)
        assert got.shape == (4, *_ref(case, u).shape), case
        for nu in range(4):  # nu > p included: those are zero
            _check(got[nu], _ref(case, u, nu), _tol(case, u, nu), (nu, case))


DERIVATIVE_PARAMS = [
    pytest.param(p, k, id=f"p{p}-k{k}") for p in DEGREES for k in range(1, min(p, 3) + 1)
]


@pytest.mark.parametrize(("p", "k"), DERIVATIVE_PARAMS)
def test_derivative_curve(p: int, k: int) -> None:
    for case in CASES[p]:
        u = _params(case, _rng(case))
        d = case.curve.derivative(k)
        assert d.degree == p - k
        got = d(u)
        _check(got, _ref(case, u, k), _tol(case, u, k), (k, case))
        try:  # scipy refuses interior knots of multiplicity above p - k + 1
            scipy_d = case.scipy.derivative(k)
        except ValueError:
            continue
        if case.knots[-p - 2] < case.domain[1]:  # the workaround above is not needed
            _check(got, scipy_d(u), _tol(case, u, k), (k, case))


@pytest.mark.parametrize("p", DEGREES)
def test_call_with_nu_and_out(p: int) -> None:
    """``curve(u, nu)`` is scipy's ``spl(u, nu)``; ``out=`` gets the same values."""
    for case in CASES[p]:
        u = _params(case, _rng(case))
        for nu in range(4):  # nu > p included: those are zero
            ref = _ref(case, u, nu)
            _check(case.curve(u, nu), ref, _tol(case, u, nu), (nu, case))
            buffer = np.full(ref.shape, np.nan)
            assert case.curve(u, nu, out=buffer) is buffer
            np.testing.assert_array_equal(buffer, case.curve(u, nu))
        every = np.full((4, *_ref(case, u).shape), np.nan)
        assert case.curve.derivatives(u, 3, out=every) is every
        np.testing.assert_array_equal(every, case.curve.derivatives(u, 3))


@pytest.mark.parametrize("p", DEGREES)
def test_large_batches(p: int) -> None:
    """From 4096 points the result array is filled in place (and the core may run in
    parallel): the same bits as small batches, scipy's values, every row written."""
    for case in CASES[p][:8]:
        rng = _rng(case)
        u = np.concatenate([_params(case, rng), rng.uniform(*case.domain, 20_000)])
        rng.shuffle(u)
        got = case.curve(u)
        _check(got, _ref(case, u), _tol(case, u, 0), case)
        pieces = np.concatenate([case.curve(piece) for piece in np.array_split(u, 16)])
        np.testing.assert_array_equal(got, pieces)
        ders = case.curve.derivatives(u, 2)
        for nu in range(3):
            _check(ders[nu], _ref(case, u, nu), _tol(case, u, nu), (nu, case))
        _check(case.curve(u, 1), ders[1], _tol(case, u, 1), case)  # another path


def test_derivative_of_degree_zero_is_zero() -> None:
    for case in CASES[0]:
        u = _params(case, _rng(case))
        np.testing.assert_array_equal(case.curve.derivative(1)(u), case.scipy(u, nu=1))


def _outside(case: Case, rng: np.random.Generator) -> np.ndarray:
    """Parameters up to half the domain's width before and after it."""
    a, b = case.domain
    w = b - a
    u = np.concatenate([rng.uniform(a - w / 2, a, 4), rng.uniform(b, b + w / 2, 4)])
    return u[(u < a) | (u > b)]


def _starts_repeated(case: Case) -> bool:
    """``t_p = t_(p+1)``: the start of the domain is repeated inside it."""
    return bool(case.knots[case.degree] == case.knots[case.degree + 1])


def _check_extrapolated(case: Case, u: np.ndarray) -> None:
    got = case.curve(u, extrapolate=True)
    _check(got, _ref(case, u, 0, True), _tol(case, u, 0, True), case)
    ders = case.curve.derivatives(u, 2, extrapolate=True)
    for nu in range(3):
        _check(ders[nu], _ref(case, u, nu, True), _tol(case, u, nu, True), (nu, case))
        got_nu = case.curve(u, nu, extrapolate=True)
        _check(got_nu, _ref(case, u, nu, True), _tol(case, u, nu, True), (nu, case))


@pytest.mark.parametrize("p", DEGREES)
def test_extrapolate(p: int) -> None:
    for case in CASES[p]:
        rng = _rng(case)
        u = _outside(case, rng)
        with pytest.raises(kw.DomainError):
            case.curve(u)
        _check_extrapolated(case, u)
        # Inside the domain extrapolate=True changes nothing.
        inside = _params(case, rng)
        np.testing.assert_array_equal(case.curve(inside, extrapolate=True), case.curve(inside))


def test_extrapolate_before_repeated_start() -> None:
    # Minimal case: knots [0, 1, 1, 2, 3], degree 1, points [1, 2, 3] is P(u) = u + 1 on
    # its domain [1, 2]; continued to u = 0.5 it is 1.5 (not NaN from the empty span).
    cases = [c for p in DEGREES for c in CASES[p] if _starts_repeated(c)]
    assert len(cases) > 50
    for case in cases:
        u = _outside(case, _rng(case))
        _check_extrapolated(case, u[u < case.domain[0]])


@pytest.mark.parametrize("p", DEGREES)
def test_basis_matches_design_matrix(p: int) -> None:
    # design_matrix covers the domain [t_p, t_n] only, its end included.
    for case in CASES[p]:
        u = _params(case, _rng(case))
        want = ScipyBSpline.design_matrix(u, case.knots, p).toarray()
        fix = u == case.domain[1]  # scipy's limit at t_n, see scipy_eval
        want[fix] = _eye(case, u[fix])
        sparse = kw.basis_sparse(case.knots, p, u)
        assert sparse.values.shape == (len(u), p + 1)
        as_scipy = sparse.to_scipy()
        assert as_scipy.shape == want.shape
        np.testing.assert_allclose(as_scipy.toarray(), want, rtol=0, atol=REL, err_msg=repr(case))
        np.testing.assert_allclose(sparse.to_dense(), want, rtol=0, atol=REL, err_msg=repr(case))
        dense = kw.basis(case.knots, p, u)
        np.testing.assert_allclose(dense, want, rtol=0, atol=REL, err_msg=repr(case))


@pytest.mark.parametrize("p", DEGREES)
def test_basis_derivatives(p: int) -> None:
    for case in CASES[p][:40]:
        u = _params(case, _rng(case))
        got = kw.basis_derivatives(case.knots, p, u, 3)
        sparse = kw.basis_sparse(case.knots, p, u, nu=3)
        for nu in range(4):
            want = _eye(case, u, nu)
            size = np.maximum(np.sum(np.abs(want), axis=-1, keepdims=True), 1.0)
            _check(got[nu], want, REL * size, (nu, case))
            _check(sparse.to_dense()[nu], want, REL * size, (nu, case))


def test_dense_basis_at_the_domain_end() -> None:
    checked = 0
    for p in DEGREES:
        for case in CASES[p]:
            b = case.domain[1]
            if b == case.knots[-1]:
                continue
            u = np.array([b])
            for nu in range(min(p, 3) + 1):
                want = _eye(case, u, nu)
                got = kw.basis_derivatives(case.knots, p, u, nu)[nu]
                size = np.maximum(np.sum(np.abs(want)), 1.0)
                checked += 1
                _check(got, want, REL * size, (nu, case))
    assert checked > 0
