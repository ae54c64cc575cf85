"""Tests of knotwork.notes.symbolic: exact piecewise polynomials of B-splines and Bezier curves.

Reference values come with their source in a comment: the lecture notes
(``shared/seeds``, see ``SEED-NOTES.md``; never one of their errata), The NURBS Book,
closed forms derived by hand in the comments, and a naive float Cox-de Boor recursion
written here, independently of the module under test.
"""

from __future__ import annotations

import doctest
import math
import pickle
from decimal import Decimal
from fractions import Fraction as F

import pytest
import refdata
from hypothesis import given, settings
from hypothesis import strategies as st

from knotwork.errors import CurveError, DegreeError, DomainError, KnotError
from knotwork.notes import symbolic
from knotwork.notes.symbolic import (
    Polynomial,
    basis_pieces,
    bezier_matrix,
    bezier_pieces,
    check_knots,
    curve_pieces,
    knot_vector,
    uniform_matrix,
)

# --------------------------------------------------------------------------------------
# Independent references (test-only)
# --------------------------------------------------------------------------------------


def naive_basis(knots, i, p, u):
    """Literal Cox-de Boor in floats, the notes' (1.1)/(1.2) with 0/0 = 0.

    Half-open spans; the last non-empty span of the knot vector is closed on the right.
    """
    t = [float(x) for x in knots]
    if p == 0:
        if t[i] <= u < t[i + 1]:
            return 1.0
        last = max(j for j in range(len(t) - 1) if t[j] < t[j + 1])
        return 1.0 if (i == last and u == t[i + 1]) else 0.0
    left = 0.0
    if t[i + p] != t[i]:
        left = (u - t[i]) / (t[i + p] - t[i]) * naive_basis(knots, i, p - 1, u)
    right = 0.0
    if t[i + p + 1] != t[i + 1]:
        right = (t[i + p + 1] - u) / (t[i + p + 1] - t[i + 1]) * naive_basis(knots, i + 1, p - 1, u)
    return left + right


def fr(*values):
    """A tuple of Fractions (coefficients c0, c1, ...)."""
    return tuple(F(v) for v in values)


def eval_coeffs(coeffs, u):
    return sum(c * u**j for j, c in enumerate(coeffs))


def samples(a, b, n=12):
    """n + 1 rational points from a to b inclusive."""
    return [a + (b - a) * F(j, n) for j in range(n + 1)]


def value_from_left(fn, v):
    """Value (as a polynomial) of basis function ``fn`` just left of ``v``."""
    for pc in fn.pieces:
        if pc.interval[1] == v:
            return pc.polynomial
    return Polynomial(())


def value_from_right(fn, v):
    for pc in fn.pieces:
        if pc.interval[0] == v:
            return pc.polynomial
    return Polynomial(())


# --------------------------------------------------------------------------------------
# The notes' worked exercises (their knots and pieces: tests/data/notes.json, shared with
# the Rust tests)
# --------------------------------------------------------------------------------------

NOTES = refdata.load("notes")
BOOK = refdata.load("nurbs_book")


def exercise(degree, n_control):
    """The notes' exercise of ``degree`` on ``n_control`` points, from the fixtures."""
    return next(
        c for c in NOTES["exercises"] if (c["degree"], c["n_control"]) == (degree, n_control)
    )


def expected_pieces(case, i):
    """``[(interval, coefficients), ...]`` of basis function ``i`` of a fixture case."""
    return refdata.pieces(case["basis"][i])


@pytest.mark.parametrize(
    "case",
    [*NOTES["exercises"], {**BOOK["example_2_2"], "knots": BOOK["knots"], "degree": 2}],
    ids=[*(c["name"] for c in NOTES["exercises"]), "nurbs-book-ex-2.2"],
)
def test_every_basis_piece_of_the_references(case):
    # Every piece of every basis function, exactly: the notes' exercises and The NURBS
    # Book's Ex. 2.2, as the shared fixtures hold them.
    N = basis_pieces(case["knots"], case["degree"])
    assert len(N) == len(case["basis"])
    for i, fn in enumerate(N):
        assert [(pc.interval, pc.coefficients) for pc in fn.pieces] == expected_pieces(case, i)


def test_notes_degree2_three_points_is_bezier():
    # Notes, "Example ... degree = 2 and 3 control points": knots (0,0,0,1,1,1),
    # N_{0,3} = (1-u)^2, N_{1,3} = 2u(1-u), N_{2,3} = u^2 on 0 <= u <= 1.
    case = exercise(2, 3)
    N = basis_pieces(case["knots"], 2)
    assert len(N) == 3
    expected = [expected_pieces(case, i)[0][1] for i in range(3)]
    for i, coeffs in enumerate(expected):
        assert N[i].index == i and N[i].degree == 2
        assert len(N[i].pieces) == 1
        piece = N[i].pieces[0]
        assert piece.interval == (F(0), F(1))
        assert piece.closed  # the last non-empty span, so u = 1 evaluates
        assert piece.coefficients == coeffs
    text = N.to_text(notation="order")
    assert "N_{0,3}(u) = (1 - u)^2" in text
    assert "N_{1,3}(u) = 2u(1 - u)" in text
    assert "N_{2,3}(u) = u^2" in text
    # The notes' polynomial form of the curve.
    curve = curve_pieces([0, 0, 0, 1, 1, 1], 2)
    assert "P(u) = (1 - u)^2 p_0 + 2u(1 - u) p_1 + u^2 p_2" in curve.to_text()
    assert [w.coefficients for w in curve.pieces[0].weights] == expected


def test_notes_degree1_four_points():
    # Notes, "Exercise ... degree = 1 and number of control points = 4": knots
    # (0,0,1,2,3,3); P(u) = (1-u)p0 + u p1 on [0,1], (2-u)p1 + (u-1)p2 on [1,2],
    # (3-u)p2 + (u-2)p3 on [2,3].
    curve = curve_pieces([0, 0, 1, 2, 3, 3], 1)
    assert [pc.interval for pc in curve] == [(0, 1), (1, 2), (2, 3)]
    assert [pc.closed for pc in curve] == [False, False, True]
    zero = ()
    assert [w.coefficients for w in curve[0].weights] == [fr(1, -1), fr(0, 1), zero, zero]
    assert [w.coefficients for w in curve[1].weights] == [zero, fr(2, -1), fr(-1, 1), zero]
    assert [w.coefficients for w in curve[2].weights] == [zero, zero, fr(3, -1), fr(-2, 1)]
    assert curve[1].active == (1, 2)
    text = curve.to_text()
    assert "P(u) = (1 - u) p_0 + u p_1" in text
    assert "P(u) = (2 - u) p_1 + (u - 1) p_2" in text
    assert "P(u) = (3 - u) p_2 + (u - 2) p_3" in text
    # The notes' intermediate results: N_{1,2} = u on [0,1), 2 - u on [1,2);
    # N_{2,2} = u - 1 on [1,2), 3 - u on [2,3).
    case = exercise(1, 4)
    N = basis_pieces(case["knots"], 1)
    assert [(pc.interval, pc.coefficients) for pc in N[1].pieces] == expected_pieces(case, 1)
    assert [(pc.interval, pc.coefficients) for pc in N[2].pieces] == expected_pieces(case, 2)


# Degree 3 on 5 points with the CORRECT nine knots (0,0,0,0,1,2,2,2,2) (the notes print
# eight: an erratum). Closed forms derived by hand with (1.1), on [0,1):
#   order 2:  N_{2,1} = 1 - u, N_{3,1} = u
#   order 3:  N_{1,2} = (1-u)^2, N_{2,2} = u(1-u) + (2-u)/2 u = 2u - 3u^2/2,
#             N_{3,2} = u/2 * u = u^2/2
#   order 4:  N_0 = (1-u)^3
#             N_1 = u (1-u)^2 + (2-u)/2 (2u - 3u^2/2) = (12u - 18u^2 + 7u^3)/4
#             N_2 = u/2 (2u - 3u^2/2) + (2-u)/2 u^2/2 = (6u^2 - 4u^3)/4
#             N_3 = u/2 u^2/2 = u^3/4,  N_4 = 0
#   check: the four sum to 1 (1 - 3u + 3u^2 - u^3 + 3u - 3u^2 + u^3).
# The knots are symmetric under u -> 2 - u, so on [1,2]: N_i(u) = N_{4-i}(2 - u).
def _n_deg3_left(i, u):
    return [
        (1 - u) ** 3,
        (12 * u - 18 * u**2 + 7 * u**3) / 4,
        (6 * u**2 - 4 * u**3) / 4,
        u**3 / 4,
        F(0),
    ][i]


def _n_deg3(i, u):
    return _n_deg3_left(i, u) if u < 1 else _n_deg3_left(4 - i, 2 - u)


def test_notes_degree3_five_points_on_the_right_nine_knots():
    knots = [0, 0, 0, 0, 1, 2, 2, 2, 2]
    N = basis_pieces(knots, 3, n_control=5, kind="clamped")
    assert len(N) == 5
    # The [0, 1) pieces, coefficients expanded from the closed forms above (the
    # fixture's, written from them).
    case = exercise(3, 5)
    assert case["knots"] == knots
    left = {i: expected_pieces(case, i)[0][1] for i in range(4)}
    for i, coeffs in left.items():
        assert N[i].pieces[0].interval == (0, 1)
        assert N[i].pieces[0].coefficients == coeffs
    assert [pc.interval for pc in N[4].pieces] == [(1, 2)]
    assert [pc.interval for pc in N[0].pieces] == [(0, 1)]
    for u in samples(F(0), F(2), 40):
        for i in range(5):
            assert N[i](u) == _n_deg3(i, u), (i, u)
            assert N[i](u) == pytest.approx(naive_basis(knots, i, 3, float(u)), abs=1e-14)


def test_notes_degree1_five_points():
    # Notes: degree 1, 5 control points, knots (0,0,1,2,3,4,4). Degree 1 basis functions
    # are hats, so (as in the 4-point exercise) P(u) = (j+1-u) p_j + (u-j) p_{j+1} on
    # [j, j+1], j = 0..3.
    curve = curve_pieces([0, 0, 1, 2, 3, 4, 4], 1, n_control=5, kind="clamped")
    assert len(curve) == 4
    for j, pc in enumerate(curve):
        assert pc.interval == (j, j + 1)
        assert pc.active == (j, j + 1)
        assert pc.weights[j].coefficients == fr(j + 1, -1)
        assert pc.weights[j + 1].coefficients == fr(-j, 1)
    assert "P(u) = (4 - u) p_3 + (u - 3) p_4" in curve.to_text()


# Notes, "Periodic uniform knot", cubic on 4 points normalised to 0 <= u <= 1:
# N_0 = (1-u)^3/6, N_1 = (3u^3 - 6u^2 + 4)/6, N_2 = (-3u^3 + 3u^2 + 3u + 1)/6, N_3 = u^3/6.
NOTES_PERIODIC = [refdata.exacts(c) for c in NOTES["periodic_uniform_cubic"]["basis"]]


def test_notes_periodic_uniform_cubic_one_span():
    # The right knots are 0..7 (the notes print 0..6, 8: an erratum); the curve's one
    # span is [u_3, u_4] = [3, 4], normalised by t = u - 3.
    knots = list(range(8))
    curve = curve_pieces(knots, 3, n_control=4, kind="unclamped")
    assert len(curve) == 1 and curve[0].interval == (3, 4)
    for j in range(4):
        local = curve[0].weights[j].shifted(3)
        assert local.coefficients == NOTES_PERIODIC[j]
        for t in samples(F(0), F(1)):
            assert curve[0].weights[j](3 + t) == eval_coeffs(NOTES_PERIODIC[j], t)
    text = Polynomial(NOTES_PERIODIC[1]).to_text()
    assert text == "1/6 (3u^3 - 6u^2 + 4)"  # as the notes write it
    assert Polynomial(NOTES_PERIODIC[2]).to_text() == "1/6 (-3u^3 + 3u^2 + 3u + 1)"
    assert Polynomial(NOTES_PERIODIC[0]).to_text(roots=[0, 1], interval=(0, 1)) == ("1/6 (1 - u)^3")


def test_uniform_matrix_degree3_is_the_notes_matrix():
    # Notes: M = 1/6 [[-1,3,-3,1],[3,-6,3,0],[-3,0,3,0],[1,4,1,0]].
    notes = [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]
    M = uniform_matrix(3)
    assert M.entries == tuple(tuple(F(x, 6) for x in row) for row in notes)
    assert M.denominator == 6
    assert M.integer_entries == tuple(tuple(row) for row in notes)
    text = M.to_text(notation="order")
    assert "order k = 4" in text and "1/6" in text
    assert "[u^3 u^2 u 1]" in text
    latex = M.to_latex()
    assert r"\frac{1}{6}\begin{pmatrix} -1 & 3 & -3 & 1" in latex
    assert "$$" in M.to_markdown()


def test_uniform_matrix_low_degrees():
    # Closed forms: degree 1 hats on one span, t and 1 - t: [[-1, 1], [1, 0]];
    # degree 2: (1-t)^2/2, (-2t^2 + 2t + 1)/2, t^2/2 -> 1/2 [[1,-2,1],[-2,2,0],[1,1,0]].
    assert uniform_matrix(0).entries == ((F(1),),)
    assert uniform_matrix(1).integer_entries == ((-1, 1), (1, 0))
    M2 = uniform_matrix(2)
    assert M2.denominator == 2
    assert M2.integer_entries == ((1, -2, 1), (-2, 2, 0), (1, 1, 0))


@pytest.mark.parametrize("p", range(8))
def test_uniform_matrix_rows_give_partition_of_unity(p):
    # sum_j M[r][j] is the coefficient of t^(p-r) of sum_j N_j = 1: so 1 for the
    # constant row and 0 otherwise; and the weights at t = 0 are the basis values at a
    # knot of the uniform B-spline, 1/p! times the Eulerian numbers (degree 3: 1,4,1,0).
    M = uniform_matrix(p)
    for r, row in enumerate(M.entries):
        assert sum(row) == (1 if r == p else 0)
    eulerian = {0: [1], 1: [1, 0], 2: [1, 1, 0], 3: [1, 4, 1, 0], 4: [1, 11, 11, 1, 0]}
    if p in eulerian:
        assert list(M.entries[p]) == [F(e, math.factorial(p)) for e in eulerian[p]]


def test_bezier_matrix_and_pieces():
    # The cubic Bezier matrix (Foley, van Dam et al., eq. 11.28):
    # [[-1,3,-3,1],[3,-6,3,0],[-3,3,0,0],[1,0,0,0]].
    assert bezier_matrix(3).integer_entries == (
        (-1, 3, -3, 1),
        (3, -6, 3, 0),
        (-3, 3, 0, 0),
        (1, 0, 0, 0),
    )
    assert bezier_matrix(3).denominator == 1
    # Notes: P(u) = (1-u)^3 p0 + 3u(1-u)^2 p1 + 3u^2(1-u) p2 + u^3 p3.
    cubic = bezier_pieces(3)
    assert [w.coefficients for w in cubic[0].weights] == [
        fr(1, -3, 3, -1),
        fr(0, 3, -6, 3),
        fr(0, 0, 3, -3),
        fr(0, 0, 0, 1),
    ]
    assert "(1 - u)^3 p_0 + 3u(1 - u)^2 p_1 + 3u^2(1 - u) p_2 + u^3 p_3" in cubic.to_text()
    # Notes: the quadratic Bezier form.
    assert "(1 - u)^2 p_0 + 2u(1 - u) p_1 + u^2 p_2" in bezier_pieces(2).to_text()


@pytest.mark.parametrize("p", range(9))
def test_bernstein_closed_form_on_bezier_knots(p):
    # Knots (0,..,0,1,..,1): N_{i,p} = C(p,i) u^i (1-u)^(p-i) (notes: "Bezier curves are
    # special cases of B-spline curves"); expanded with the binomial theorem here.
    knots = [0] * (p + 1) + [1] * (p + 1)
    N = basis_pieces(knots, p)
    for i in range(p + 1):
        coeffs = [F(0)] * (p + 1)
        for s in range(p - i + 1):
            coeffs[i + s] = F(math.comb(p, i) * math.comb(p - i, s) * (-1) ** s)
        assert N[i].pieces[0].coefficients == Polynomial(tuple(coeffs)).coefficients
    # bezier_pieces (Bernstein directly) agrees with the Cox-de Boor route.
    assert bezier_pieces(p)[0].weights == curve_pieces(knots, p)[0].weights


def test_nurbs_book_example_2_3():
    # The NURBS Book, Ex. 2.3: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2, u = 5/2 lies in span 4;
    # the non-zero values are N_{2,2} = 1/8, N_{3,2} = 6/8, N_{4,2} = 1/8.
    knots = BOOK["knots"]
    ex = BOOK["example_2_3"]
    N = basis_pieces(knots, 2)
    values = [N[i](ex["u"]) for i in range(len(N))]
    nonzero = [0] * ex["first"] + list(refdata.exacts(ex["values"]))
    assert values == nonzero + [0] * (len(N) - len(nonzero))
    assert curve_pieces(knots, 2).weights_at(F(5, 2)) == tuple(values)
    # The NURBS Book, Ex. 2.2 (same knots): N_{3,2} = (u-1)^2/2 on [1,2),
    # -11/2 + 5u - u^2 on [2,3), (4-u)^2/2 on [3,4); N_{1,2} = 2u - 3u^2/2 on [0,1),
    # (2-u)^2/2 on [1,2); N_{7,2} = (u-4)^2 on [4,5].
    book = BOOK["example_2_2"]
    assert [(pc.interval, pc.coefficients) for pc in N[3].pieces] == expected_pieces(book, 3)
    assert [pc.coefficients for pc in N[1].pieces] == [c for _, c in expected_pieces(book, 1)]
    assert [(pc.interval, pc.coefficients, pc.closed) for pc in N[7].pieces] == [
        (*expected_pieces(book, 7)[0], True)
    ]


# --------------------------------------------------------------------------------------
# Repeated knots of every multiplicity (where sympy's bspline_basis goes wrong)
# --------------------------------------------------------------------------------------


def _repeated(p, r):
    """Clamped knots on [0, 4] with a knot of multiplicity r at 1 and a simple one at 5/2."""
    return [0] * (p + 1) + [1] * r + [F(5, 2)] + [4] * (p + 1)


@pytest.mark.parametrize(("p", "r"), [(p, r) for p in range(1, 5) for r in range(1, p + 2)])
def test_repeated_knots_every_multiplicity(p, r):
    knots = _repeated(p, r)
    N = basis_pieces(knots, p)
    curve = curve_pieces(knots, p)
    assert len(N) == len(knots) - p - 1
    # Partition of unity, exactly, as polynomials on every span of the domain.
    for pc in curve:
        assert sum(pc.weights, Polynomial(())) == Polynomial((1,))
    # Values against the naive float recursion, and non-negativity.
    for u in samples(F(0), F(4), 48):
        for i, fn in enumerate(N):
            value = fn(u)
            assert value >= 0
            assert float(value) == pytest.approx(naive_basis(knots, i, p, float(u)), abs=1e-13)
    # Continuity C^(p-r) at the knot 1 of multiplicity r (de Boor; the notes' C^(p-1)
    # at simple knots), and not C^(p-r+1): the derivative of order p-r+1 jumps.
    v = F(1)
    for d in range(p - r + 1):
        for fn in N:
            left = value_from_left(fn, v).derivative(d)(v)
            right = value_from_right(fn, v).derivative(d)(v)
            assert left == right, (fn.index, d)
    jumps = [
        value_from_left(fn, v).derivative(p - r + 1)(v)
        != value_from_right(fn, v).derivative(p - r + 1)(v)
        for fn in N
    ]
    assert any(jumps)
    # Local support: pieces only inside [u_i, u_{i+p+1}], one per non-empty span there.
    kv = [F(x) for x in knots]
    for i, fn in enumerate(N):
        spans = [j for j in range(i, i + p + 1) if kv[j] < kv[j + 1]]
        assert [pc.span for pc in fn.pieces] == spans
        assert fn.support == (kv[i], kv[i + p + 1])


def test_full_multiplicity_interior_knot_is_discontinuous():
    # Multiplicity p + 1 = 3 at u = 1, degree 2: two Bezier pieces, C^-1 at 1; with the
    # half-open rule u = 1 belongs to the right piece only.
    knots = [0, 0, 0, 1, 1, 1, 2, 2, 2]
    N = basis_pieces(knots, 2)
    assert N[2](1) == 0 and N[3](1) == 1
    assert N[2]("0.999") == F(999, 1000) ** 2


def test_end_of_domain_evaluates():
    # The last non-empty span is closed: at u = u_m the last clamped function is 1.
    N = basis_pieces([0, 0, 0, 1, 2, 2, 2], 2)
    assert [fn(2) for fn in N] == [0, 0, 0, 1]
    assert [fn(0) for fn in N] == [1, 0, 0, 0]
    with pytest.raises(DomainError, match=r"u must lie in the knot range \[0, 2\], got 3"):
        N[0](3)


def test_unclamped_vector_without_kind_is_a_valid_non_uniform_vector():
    # The notes' misprinted periodic vector (0..6, 8) is a legal non-uniform knot vector;
    # only the claim "periodic uniform" (kind="unclamped") makes it an error.
    knots = [0, 1, 2, 3, 4, 5, 6, 8]
    curve = curve_pieces(knots, 3)
    assert sum(curve[0].weights, Polynomial(())) == Polynomial((1,))
    with pytest.raises(KnotError):
        curve_pieces(knots, 3, kind="unclamped")


# --------------------------------------------------------------------------------------
# Property tests
# --------------------------------------------------------------------------------------


@st.composite
def knot_vectors(draw):
    p = draw(st.integers(0, 4))
    n_distinct = draw(st.integers(2, 6))
    gaps = draw(
        st.lists(
            st.fractions(F(1, 4), F(3), max_denominator=6),
            min_size=n_distinct - 1,
            max_size=n_distinct - 1,
        )
    )
    start = draw(st.fractions(F(-2), F(2), max_denominator=4))
    values = [start]
    for g in gaps:
        values.append(values[-1] + g)
    mults = draw(st.lists(st.integers(1, p + 1), min_size=n_distinct, max_size=n_distinct))
    knots = [v for v, m in zip(values, mults) for _ in range(m)]
    return knots, p


@settings(max_examples=80, deadline=None)
@given(knot_vectors(), st.data())
def test_property_against_naive_recursion(kp, data):
    knots, p = kp
    if len(knots) < p + 2:
        with pytest.raises(KnotError):
            basis_pieces(knots, p)
        return
    N = basis_pieces(knots, p)
    for _ in range(6):
        j = data.draw(st.integers(0, 24))
        u = knots[0] + (knots[-1] - knots[0]) * F(j, 24)
        for i, fn in enumerate(N):
            exact = fn(u)
            assert exact >= 0
            assert float(exact) == pytest.approx(naive_basis(knots, i, p, float(u)), abs=1e-12)
    n_basis = len(knots) - p - 1
    if n_basis >= p + 1 and knots[p] < knots[n_basis]:
        for pc in curve_pieces(knots, p):
            assert sum(pc.weights, Polynomial(())) == Polynomial((1,))
            assert len(pc.active) <= p + 1
            assert all(pc.span - p <= i <= pc.span for i in pc.active)


def test_agrees_with_the_float_core():
    # The symbolic pieces against the compiled core (knotwork.basis), at rational points.
    import knotwork

    cases = [
        ([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2),
        ([0, 0, 0, 0, 1, 2, 2, 2, 2], 3),
        (list(range(8)), 3),
        ([0, 0, 0, 0, 1, 1, 3, 3, 3, 3], 3),
        ([0, 0, "0.25", "0.5", "0.5", 1, 1], 1),
    ]
    for knots, p in cases:
        N = basis_pieces(knots, p)
        kv = [F(x) for x in knots]
        us = samples(kv[0], kv[-1], 37)
        table = knotwork.basis([float(x) for x in kv], p, [float(u) for u in us])
        for row, u in zip(table, us):
            assert [float(fn(u)) for fn in N] == pytest.approx(list(row), abs=1e-14)


# --------------------------------------------------------------------------------------
# Closed curves and knot vectors
# --------------------------------------------------------------------------------------


def test_knot_vectors_of_the_notes():
    # Eq. (1.3): k=2, n=3 -> (0,0,1,2,3,3); degree 3 / 5 points -> 9 knots; degree 1 /
    # 5 points -> (0,0,1,2,3,4,4); periodic cubic on 4 points -> 0..7.
    vectors = NOTES["knot_vectors"]
    for kind in ("clamped", "unclamped"):
        for case in vectors[kind]:
            got = knot_vector(kind, case["n_control"], case["degree"])
            assert got == refdata.exacts(case["knots"]), (kind, case)
    assert knot_vector("unclamped", 4, 3) == fr(*range(8))
    assert knot_vector("closed", 4, 2) == fr(*range(-2, 7))


def _cardinal(p, t):
    """The uniform B-spline N_{0,p+1} on the knots 0..p+1, closed forms (de Boor)."""
    if not 0 <= t < p + 1:
        return F(0)
    if p == 2:
        return [t**2 / 2, (-2 * t**2 + 6 * t - 3) / 2, (3 - t) ** 2 / 2][int(t)]
    if p == 3:
        return [
            t**3 / 6,
            (-3 * t**3 + 12 * t**2 - 12 * t + 4) / 6,
            (3 * t**3 - 24 * t**2 + 60 * t - 44) / 6,
            (4 - t) ** 3 / 6,
        ][int(t)]
    raise AssertionError(p)


@pytest.mark.parametrize(("n_points", "p"), [(4, 2), (5, 3), (6, 3)])
def test_closed_curve_is_the_notes_formula(n_points, p):
    # Notes, "Closed periodic": P(u) = sum_i N_{0,k}((u - i) mod (n+1)) p_i, 0<=u<=n+1.
    knots = knot_vector("closed", n_points, p)
    curve = curve_pieces(knots, p, n_control=n_points, kind="closed")
    assert curve.kind == "closed" and curve.n_control == n_points
    assert curve.domain == (0, n_points)
    for u in samples(F(0), F(n_points), 6 * n_points):
        weights = curve.weights_at(u)
        # At the closed end u = n + 1 the period repeats: the weights of u = 0.
        expected = tuple(_cardinal(p, (u - i) % n_points) for i in range(n_points))
        assert weights == expected, u
    assert "Closed B-spline curve" in curve.to_text()


# --------------------------------------------------------------------------------------
# Validation that speaks to students
# --------------------------------------------------------------------------------------


def test_erratum_eight_knots_for_degree3_five_points():
    # The notes print (0,0,0,0,1,2,2,2) for degree 3 and 5 points: 9 knots are needed.
    with pytest.raises(KnotError) as info:
        curve_pieces([0, 0, 0, 0, 1, 2, 2, 2], 3, n_control=5)
    msg = str(info.value)
    assert "n + k + 1" in msg and "= 9 (in the notes' notation" in msg and "got 8" in msg
    assert "n + 1 = 5" in msg and "k = degree + 1 = 4" in msg
    assert "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in msg
    assert "erratum" in msg
    assert isinstance(info.value, ValueError)
    # Claimed clamped without the count: the short end is named and the vector given.
    with pytest.raises(KnotError) as info:
        basis_pieces([0, 0, 0, 0, 1, 2, 2, 2], 3, kind="clamped")
    msg = str(info.value)
    assert "last knot k = degree + 1 = 4 times: knot 2 appears 3 times" in msg
    assert "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in msg and "n + 1 = 5" in msg and "erratum" in msg


def test_erratum_periodic_knots():
    # The notes print (0,1,2,3,4,5,6,8) for the periodic cubic on 4 points: it is 0..7.
    for kwargs in ({}, {"n_control": 4}):
        with pytest.raises(KnotError) as info:
            curve_pieces([0, 1, 2, 3, 4, 5, 6, 8], 3, kind="unclamped", **kwargs)
        msg = str(info.value)
        assert "evenly spaced" in msg
        assert "knots[7] - knots[6] = 8 - 6 = 2" in msg
        assert "(0, 1, 2, 3, 4, 5, 6, 7)" in msg
        assert "erratum" in msg
    # A wrong count for a periodic vector gives the periodic vector.
    with pytest.raises(KnotError, match=r"\(0, 1, 2, 3, 4, 5, 6, 7\)"):
        curve_pieces([0, 1, 2, 3, 4, 5, 6], 3, n_control=4, kind="unclamped")


def test_decreasing_knots_message_names_index_and_values():
    # DESIGN.md's example message.
    with pytest.raises(
        KnotError, match=r"^knots must be non-decreasing: knots\[4\] = 0.3 < knots\[3\] = 0.5$"
    ):
        basis_pieces(["0", "0.1", "0.2", "0.5", "0.3", "1"], 1)


def test_float_knots():
    # Floats that are exactly their decimal are accepted, exactly.
    N = basis_pieces([0.0, 0.0, 0.25, 1.0, 1.0], 1)
    assert N[1].pieces[0].interval == (F(0), F(1, 4))
    # 0.1 is not 1/10: refused, with the exact value and the way to say 1/10.
    with pytest.raises(KnotError) as info:
        basis_pieces([0, 0.1, 1], 1)
    msg = str(info.value)
    assert "knots[1] = 0.1" in msg and "3602879701896397/36028797018963968" in msg
    assert "'0.1'" in msg
    with pytest.raises(KnotError, match="finite"):
        basis_pieces([0, float("nan"), 1], 1)
    with pytest.raises(KnotError, match="bool"):
        basis_pieces([0, True, 2], 1)
    with pytest.raises(KnotError, match=r"'0\.5\.5'"):
        basis_pieces([0, "0.5.5", 1], 1)


def test_exact_inputs_stay_exact():
    # Decimal strings, Decimals and Fractions all give the same exact knots.
    a = check_knots(["0", "0", "0.5", "1", "1"], 1)
    b = check_knots([Decimal("0"), 0, Decimal("0.5"), F(1), 1], 1)
    assert a == b == fr(0, 0, F(1, 2), 1, 1)
    assert all(type(x) is F for x in a)
    N = basis_pieces(["0", "0", "1/3", "1", "1"], 1)
    assert N[0].pieces[0].coefficients == fr(1, -3)


@pytest.mark.parametrize(
    ("args", "kwargs", "error", "pattern"),
    [
        (([0, 0, 1, 1], -1), {}, DegreeError, "non-negative integer, got -1"),
        (([0, 0, 1, 1], 1.5), {}, DegreeError, "non-negative integer, got 1.5"),
        (
            ([0, 0, 0, 0, 1, 1], 2),
            {},
            KnotError,
            r"knot 0 appears 4 times, knots\[0\] .. knots\[3\]",
        ),
        (([0, 1], 1), {}, KnotError, "at least degree \\+ 2 = 3 values"),
        (([1, 1, 1], 1), {}, KnotError, "two distinct values"),
        (([0, 0, 1, 1], 1), {"n_control": 1}, DegreeError, "at least degree \\+ 1 = 2 control"),
        (([0, 0, 1, 1], 1), {"kind": "open"}, KnotError, "notes' word for kind='clamped'"),
        (([0, 0, 1, 1], 1), {"kind": "wiggly"}, KnotError, "one of 'clamped'"),
        (("0011", 1), {}, KnotError, "sequence of numbers"),
    ],
)
def test_validation_errors(args, kwargs, error, pattern):
    with pytest.raises(error, match=pattern):
        basis_pieces(*args, **kwargs)


def test_curve_needs_enough_control_points_and_a_domain():
    # Notes: "k cannot exceed the number of control points, n + 1".
    with pytest.raises(DegreeError, match="n \\+ 1 = len\\(knots\\) - degree - 1 = 2"):
        curve_pieces([0, 0, 0, 1, 1], 2)
    with pytest.raises(KnotError, match=r"domain .* = \[1, 1\] must not be empty"):
        curve_pieces([0, 1, 1, 2], 1)
    with pytest.raises(DegreeError):
        knot_vector("clamped", 3, 3)
    with pytest.raises(KnotError, match=r"n_control \+ 2 degree \+ 1 = 9"):
        curve_pieces(list(range(8)), 2, n_control=4, kind="closed")


def test_clamped_kind_checks_the_interior():
    with pytest.raises(KnotError, match="evenly spaced"):
        check_knots([0, 0, 1, 3, 3], 1, kind="clamped")
    with pytest.raises(KnotError, match=r"interior knots .* are simple"):
        check_knots([0, 0, 1, 1, 2, 2], 1, kind="clamped")
    # Normalised to [0, 1] is still the notes' clamped uniform vector.
    assert check_knots(["0", "0", "0.25", "0.5", "0.75", "1", "1"], 1, kind="clamped")


# --------------------------------------------------------------------------------------
# Rendering
# --------------------------------------------------------------------------------------


def test_rendering_both_notations_and_formats():
    N = basis_pieces([0, 0, 0, 1, 1, 1], 2)
    assert "N_{0,2}(u)" in N.to_text() and "N_{0,3}" not in N.to_text()
    assert "N_{0,3}(u)" in N.to_text(notation="order")
    assert "order k = 3 (degree 2)" in N.to_text(notation="order")
    md = N.to_markdown(notation="order")
    assert "$$" in md and r"N_{0,3}(u) = \begin{cases} (1 - u)^{2} & 0 \le u \le 1" in md
    tex = N[1].to_latex()
    assert tex == (
        r"N_{1,2}(u) = \begin{cases} 2u(1 - u) & 0 \le u \le 1 \\ "
        r"0 & \text{otherwise} \end{cases}"
    )
    assert str(N[0]) == N[0].to_text()
    curve = curve_pieces([0, 0, 1, 2, 3, 3], 1)
    assert r"(2 - u)\,p_{1} + (u - 1)\,p_{2} & 1 \le u < 2" in curve.to_latex()
    assert "order k = 2" in curve.to_markdown(notation="order")
    with pytest.raises(CurveError, match="notation must be 'degree' or 'order'"):
        N.to_text(notation="k")


def test_rendering_fractions_and_multi_piece_functions():
    N = basis_pieces([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2)
    text = N[3].to_text()
    # (u-1)^2/2 on [1,2), -11/2 + 5u - u^2 = 1/2 (-2u^2 + 10u - 11) on [2,3), (4-u)^2/2.
    rows = [" ".join(line.split()) for line in text.splitlines()]
    assert rows == [
        "N_{3,2}(u) = 1/2 (u - 1)^2 for 1 <= u < 2",
        "1/2 (-2u^2 + 10u - 11) for 2 <= u < 3",
        "1/2 (4 - u)^2 for 3 <= u < 4",
        "0 otherwise",
    ]
    latex = N[3].to_latex()
    assert r"\frac{1}{2}(u - 1)^{2} & 1 \le u < 2" in latex


def test_values_are_pickleable_and_comparable():
    N = basis_pieces([0, 0, 1, 2, 2], 1)
    assert pickle.loads(pickle.dumps(N)) == N
    assert pickle.loads(pickle.dumps(N)).knots == N.knots
    c = curve_pieces([0, 0, 1, 2, 2], 1)
    assert pickle.loads(pickle.dumps(c)) == c
    assert uniform_matrix(2) == uniform_matrix(2) != bezier_matrix(2)


def test_polynomial_arithmetic():
    p = Polynomial((1, 2))
    q = Polynomial(("1/2", 0, 3))
    assert (p * q).coefficients == fr(F(1, 2), 1, 3, 6)
    assert (p - p).coefficients == () and (p - p).degree == -1
    assert (2 - p).coefficients == fr(1, -2)
    assert q.derivative().coefficients == fr(0, 6)
    assert q.derivative(3).is_zero()
    assert Polynomial((0, 0, 1)).shifted(-1).coefficients == fr(1, -2, 1)
    assert p(0.5) == 2.0 and isinstance(p(0.5), float)
    assert p("1/3") == F(5, 3)


def test_doctests():
    result = doctest.testmod(symbolic, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 10 and result.failed == 0
