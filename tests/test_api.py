"""The public API's behaviour: shapes, immutability, comparison, repr, pickle, SVG,
knot vectors, basis functions, and exact values from independent sources.

Every expected value comes from outside knotwork, with its source in a comment: the
lecture notes' exercises (SEED-NOTES.md, never its errata), The NURBS Book (Piegl &
Tiller, 2nd ed.), closed forms written out here, or scipy.
"""

from __future__ import annotations

import math
import pickle
import xml.etree.ElementTree as ET
from typing import Any

import numpy as np
import pytest
import refdata
from scipy import interpolate, sparse, spatial

import knotwork as kw
from knotwork import Bezier, BSpline, KnotVector

EPS = np.finfo(float).eps
SVG_NS = "{http://www.w3.org/2000/svg}"

# The notes' degree 3 exercise on five points with its corrected nine knots (errata).
P5 = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0], [4.0, 1.0]])
K9 = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0]
# The NURBS Book, Ex. 2.3: U = {0,0,0,1,2,3,4,4,5,5,5}, degree 2 (tests/data/nurbs_book.json,
# shared with the Rust tests).
BOOK = refdata.load("nurbs_book")
NURBS_U = [float(x) for x in BOOK["knots"]]
# The README's minimal curve: the notes' degree 1 exercise on four points.
P4 = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]])
SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
# A cubic Bezier whose de Casteljau levels are dyadic (exact in floating point).
CUBIC = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])


def _close(actual: Any, expected: Any, atol: float = 1e-13, rtol: float = 1e-13) -> None:
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=atol)


# ---------------------------------------------------------------------------------------
# Shapes
# ---------------------------------------------------------------------------------------

U_SHAPES = [
    pytest.param(0.5, (), id="python-float"),
    pytest.param(np.float64(0.5), (), id="numpy-scalar"),
    pytest.param(np.array(0.5), (), id="0d-array"),
    pytest.param([0.0, 0.5, 1.0], (3,), id="list-m"),
    pytest.param(np.linspace(0, 1, 6).reshape(2, 3), (2, 3), id="array-a-b"),
    pytest.param(np.zeros((2, 1, 3)), (2, 1, 3), id="array-3d"),
    pytest.param(np.zeros(0), (0,), id="empty"),
]


@pytest.mark.parametrize(("u", "shape"), U_SHAPES)
def test_vector_curve_shapes(u: Any, shape: tuple[int, ...]) -> None:
    curve = BSpline(K9, P5, 3)
    assert curve(u).shape == (*shape, 2)
    assert Bezier(P5)(u).shape == (*shape, 2)
    assert curve.derivatives(u, 2).shape == (3, *shape, 2)


@pytest.mark.parametrize(("u", "shape"), U_SHAPES)
def test_scalar_spline_evaluates_to_the_shape_of_u_like_scipy(u: Any, shape: tuple) -> None:
    c = np.array([1.0, -2.0, 0.5, 3.0, 1.0])
    curve = BSpline(K9, c, 3)
    assert curve.control_points.shape == (5,)
    assert curve.dim == 1
    reference = interpolate.BSpline(np.array(K9), c, 3)(np.asarray(u, dtype=float))
    assert curve(u).shape == reference.shape == shape
    _close(curve(u), reference)
    assert curve.derivatives(u, 2).shape == (3, *shape)
    assert Bezier(c)(u).shape == shape


def test_basis_shapes() -> None:
    # Nine knots, degree 3: five basis functions.
    assert kw.basis(K9, 3, 0.5).shape == (5,)
    assert kw.basis(K9, 3, [0.5, 1.0]).shape == (2, 5)
    assert kw.basis(K9, 3, np.zeros((2, 3))).shape == (2, 3, 5)
    assert kw.basis_derivatives(K9, 3, [0.5, 1.0, 1.5], 2).shape == (3, 3, 5)
    assert kw.basis_derivatives(K9, 3, 0.5, 4).shape == (5, 5)
    assert kw.basis_function(K9, 3, 1, np.zeros((2, 3))).shape == (2, 3)
    assert kw.basis_function(K9, 3, 1, 0.5).shape == ()
    s = kw.basis_sparse(K9, 3, [0.5, 1.0, 1.5])
    assert s.values.shape == (3, 4)
    assert s.first.shape == (3,)
    assert kw.basis_sparse(K9, 3, [0.5, 1.0], nu=2).values.shape == (3, 2, 4)


def test_construction_levels_have_the_shapes_of_the_triangle() -> None:
    levels = Bezier(P5).de_casteljau(0.3)
    assert [level.shape for level in levels] == [(5, 2), (4, 2), (3, 2), (2, 2), (1, 2)]
    net = BSpline(K9, P5, 3).de_boor(1.5)
    # u = 1.5 lies in [knots[4], knots[5]): span 4, control points 1 .. 4.
    assert net.span == 4
    assert net.u == 1.5
    assert [level.shape for level in net.levels] == [(4, 2), (3, 2), (2, 2), (1, 2)]
    np.testing.assert_array_equal(net.levels[0], P5[1:5])
    _close(net.levels[-1][0], BSpline(K9, P5, 3)(1.5), atol=4 * EPS)


# ---------------------------------------------------------------------------------------
# Immutability, equality, hashing
# ---------------------------------------------------------------------------------------


def test_arrays_are_read_only() -> None:
    curve = BSpline(K9, P5, 3)
    with pytest.raises(ValueError, match="read-only"):
        curve.control_points[0, 0] = 5.0
    with pytest.raises(ValueError, match="read-only"):
        curve.knots[0] = -1.0
    with pytest.raises(ValueError, match="read-only"):
        curve.knot_vector.values[0] = -1.0
    with pytest.raises(ValueError, match="read-only"):
        BSpline(K9, P5[:, 0], 3).control_points[0] = 5.0
    with pytest.raises(ValueError, match="read-only"):
        Bezier(P5).control_points[1] = [9.0, 9.0]
    with pytest.raises(ValueError, match="read-only"):
        KnotVector(K9).values[:] = 0.0
    np.testing.assert_array_equal(curve.control_points, P5)
    np.testing.assert_array_equal(curve.knots, K9)


@pytest.mark.parametrize(
    "make",
    [
        pytest.param(lambda: BSpline(K9, P5, 3).control_points, id="bspline-points"),
        pytest.param(lambda: Bezier(P5).control_points, id="bezier-points"),
        pytest.param(lambda: BSpline(K9, P5[:, 0], 3).control_points, id="scalar-points"),
    ],
)
def test_read_only_arrays_cannot_be_made_writeable(make: Any) -> None:
    array = make()
    with pytest.raises(ValueError, match="WRITEABLE"):
        array.flags.writeable = True


def test_knots_cannot_be_made_writeable() -> None:
    with pytest.raises(ValueError, match="WRITEABLE"):
        BSpline(K9, P5, 3).knots.flags.writeable = True


def test_attributes_cannot_be_set() -> None:
    curve = BSpline(K9, P5, 3)
    for name, value in [("degree", 2), ("knots", K9), ("control_points", P5), ("domain", (0, 1))]:
        with pytest.raises(AttributeError):
            setattr(curve, name, value)
    with pytest.raises(AttributeError):
        curve.colour = "red"  # type: ignore[attr-defined]
    with pytest.raises(AttributeError):
        Bezier(P5).degree = 7  # type: ignore[misc]
    with pytest.raises(AttributeError):
        KnotVector(K9).extra = 1  # type: ignore[attr-defined]
    assert curve.degree == 3


def test_construction_copies_its_input() -> None:
    points = P5.copy()
    knots = np.array(K9)
    curve = BSpline(knots, points, 3)
    bezier = Bezier(points)
    u = np.linspace(0, 2, 9)
    before, before_bezier = curve(u), bezier(u / 2)
    points[:] = 99.0
    knots[4] = 1.5
    np.testing.assert_array_equal(curve(u), before)
    np.testing.assert_array_equal(curve.control_points, P5)
    np.testing.assert_array_equal(curve.knots, K9)
    np.testing.assert_array_equal(bezier(u / 2), before_bezier)


def test_operations_return_new_curves_and_leave_the_original() -> None:
    curve = BSpline.clamped([[0, 0], [1, 2], [3, 0]], 2)
    bezier = Bezier(CUBIC)
    u = np.linspace(0, 1, 11)
    before, before_bezier = curve(u), bezier(u)
    for result in (curve.reversed(), curve.derivative(), curve.derivative(0)):
        assert result is not curve
    for result in (bezier.reversed(), bezier.derivative(), *bezier.split(0.5)):
        assert result is not bezier
    assert bezier.to_bspline() is not bezier
    np.testing.assert_array_equal(curve(u), before)
    np.testing.assert_array_equal(bezier(u), before_bezier)
    np.testing.assert_array_equal(bezier.control_points, CUBIC)


def test_equality_and_hash() -> None:
    a = BSpline(K9, P5, 3)
    b = BSpline(KnotVector(K9), P5.tolist(), 3)
    assert a == b
    assert hash(a) == hash(b)
    assert len({a, b}) == 1
    assert a != BSpline(K9, P5 + np.array([0.0, 1e-12]), 3)
    assert a != BSpline([0, 0, 0, 0, 0.5, 2, 2, 2, 2], P5, 3)
    assert a != BSpline.clamped(P5, 2)
    assert a != Bezier(P5)
    assert a != "a curve"
    closed = BSpline.closed(SQUARE, 3)
    open_same_data = BSpline(closed.knots, closed.control_points, 3)
    assert closed != open_same_data
    assert closed == BSpline(closed.knots, closed.control_points, 3, periodic=True)
    assert Bezier(CUBIC) == Bezier(CUBIC.tolist())
    assert hash(Bezier(CUBIC)) == hash(Bezier(CUBIC.tolist()))
    assert Bezier(CUBIC) != Bezier(CUBIC[::-1])
    assert Bezier(CUBIC) != Bezier(CUBIC).to_bspline()
    assert KnotVector(K9) == KnotVector(np.array(K9))
    assert hash(KnotVector(K9)) == hash(KnotVector(K9))
    assert KnotVector(K9) != KnotVector(NURBS_U)
    assert KnotVector(KnotVector(K9)) == KnotVector(K9)


# ---------------------------------------------------------------------------------------
# repr, pickle, SVG
# ---------------------------------------------------------------------------------------


def test_repr() -> None:
    seven = np.arange(14.0).reshape(7, 2)
    # The issue's example: clamped(7, 3) has knots 0..4, so the domain is [0, 4].
    assert repr(BSpline.clamped(seven, 3)) == "<BSpline degree=3 dim=2 n_control=7 domain=[0, 4]>"
    assert (
        repr(BSpline.clamped(seven, 3, domain=(0.5, 1.25)))
        == "<BSpline degree=3 dim=2 n_control=7 domain=[0.5, 1.25]>"
    )
    # Unclamped: knots 0 .. n + p, domain [p, n].
    assert repr(BSpline.unclamped(P5, 3)) == "<BSpline degree=3 dim=2 n_control=5 domain=[3, 5]>"
    assert repr(BSpline(K9, P5[:, 0], 3)) == "<BSpline degree=3 dim=1 n_control=5 domain=[0, 2]>"
    assert (
        repr(BSpline.closed(SQUARE, 3))
        == "<BSpline degree=3 dim=2 n_control=7 domain=[0, 4] periodic>"
    )
    assert repr(Bezier(P5)) == "<Bezier degree=4 dim=2>"
    assert repr(Bezier([1, 2])) == "<Bezier degree=1 dim=1>"
    kv = KnotVector([0, 0, 1, 2, 3, 3])
    assert repr(kv) == "KnotVector([0.0, 0.0, 1.0, 2.0, 3.0, 3.0])"
    assert eval(repr(kv), {"KnotVector": KnotVector}) == kv


PICKLED = [
    pytest.param(lambda: BSpline(K9, P5, 3), id="bspline"),
    pytest.param(lambda: BSpline(K9, P5[:, 1], 3), id="scalar-bspline"),
    pytest.param(lambda: BSpline.unclamped(P5, 2), id="unclamped"),
    pytest.param(lambda: BSpline.closed(SQUARE, 3), id="closed"),
    pytest.param(lambda: BSpline.closed(P5[:, 0], 2), id="closed-scalar"),
    pytest.param(lambda: Bezier(CUBIC), id="bezier"),
    pytest.param(lambda: Bezier([0.0, 3.0, -1.0]), id="scalar-bezier"),
]


@pytest.mark.parametrize("make", PICKLED)
@pytest.mark.parametrize("protocol", [2, pickle.HIGHEST_PROTOCOL])
def test_pickle_round_trip(make: Any, protocol: int) -> None:
    curve = make()
    back = pickle.loads(pickle.dumps(curve, protocol=protocol))
    assert type(back) is type(curve)
    assert back == curve
    assert hash(back) == hash(curve)
    assert repr(back) == repr(curve)
    a, b = curve.domain
    u = np.linspace(a, b, 13)
    np.testing.assert_array_equal(back(u), curve(u))
    assert back(u).shape == curve(u).shape
    if isinstance(curve, BSpline) and curve.periodic:
        assert back.periodic
        # A closed curve wraps any u: one period beyond the domain.
        np.testing.assert_array_equal(back(u + (b - a)), curve(u + (b - a)))


def test_pickle_knot_vector() -> None:
    kv = KnotVector(NURBS_U)
    back = pickle.loads(pickle.dumps(kv))
    assert back == kv
    assert isinstance(back, KnotVector)
    assert back.span(2.5, 2) == 4
    assert not back.values.flags.writeable


SVG_CURVES = [
    pytest.param(lambda: BSpline(K9, P5, 3), id="bspline"),
    pytest.param(lambda: BSpline(K9, P5[:, 1], 3), id="scalar-bspline"),
    pytest.param(lambda: BSpline.closed(SQUARE, 3), id="closed"),
    pytest.param(lambda: BSpline.clamped(np.arange(12.0).reshape(4, 3) ** 2, 2), id="3d"),
    pytest.param(lambda: Bezier(CUBIC), id="bezier"),
    pytest.param(lambda: Bezier([[1.0, 1.0]]), id="bezier-one-point"),
    pytest.param(lambda: Bezier([[0.0, 1.0], [2.0, 1.0]]), id="bezier-flat"),
]


@pytest.mark.parametrize("make", SVG_CURVES)
def test_repr_svg_is_valid_svg(make: Any) -> None:
    text = make()._repr_svg_()
    assert isinstance(text, str)
    root = ET.fromstring(text)  # raises on malformed XML
    assert root.tag == f"{SVG_NS}svg"
    assert float(root.attrib["width"]) > 0
    assert float(root.attrib["height"]) > 0
    lines = root.findall(f".//{SVG_NS}polyline") + root.findall(f".//{SVG_NS}path")
    assert lines, "the curve and its polygon are drawn"
    numbers = [
        float(x)
        for line in root.findall(f".//{SVG_NS}polyline")
        for pair in line.attrib["points"].split()
        for x in pair.split(",")
    ]
    assert numbers
    assert all(math.isfinite(x) for x in numbers)
    assert "nan" not in text.lower()


# ---------------------------------------------------------------------------------------
# Knot vectors
# ---------------------------------------------------------------------------------------


def _notes_clamped(n_control: int, degree: int) -> list[float]:
    """The notes' equation (1.3) with n + 1 points and order k, written out literally."""
    n, k = n_control - 1, degree + 1
    out = []
    for i in range(n + k + 1):
        if i < k:
            out.append(0.0)
        elif i <= n:
            out.append(float(i - k + 1))
        else:
            out.append(float(n - k + 2))
    return out


def test_knot_vector_methods_on_the_nurbs_book_example() -> None:
    kv = KnotVector(NURBS_U)  # The NURBS Book, Ex. 2.3
    np.testing.assert_array_equal(kv.values, NURBS_U)
    assert kv.values.dtype == np.float64
    assert len(kv) == 11
    assert kv[3] == 1.0
    np.testing.assert_array_equal(np.asarray(kv), NURBS_U)
    assert kv.multiplicity(0) == 3
    assert kv.multiplicity(4) == 2
    assert kv.multiplicity(2.0) == 1
    assert kv.multiplicity(4.5) == 0
    np.testing.assert_array_equal(kv.distinct(), [0, 1, 2, 3, 4, 5])
    np.testing.assert_array_equal(kv.multiplicities(), [3, 1, 1, 1, 2, 3])
    assert kv.multiplicities().sum() == len(kv)
    assert kv.domain(2) == (0.0, 5.0)
    assert kv.domain(0) == (0.0, 5.0)
    assert kv.n_basis(2) == 8
    # The book's Ex. 2.3: u = 5/2 lies in span 4, [u_4, u_5) = [2, 3).
    assert kv.span(2.5, 2) == 4
    # Half-open spans [u_i, u_{i+1}): a knot belongs to the span it starts.
    assert kv.span(0.0, 2) == 2
    assert kv.span(1.0, 2) == 3
    assert kv.span(2.0, 2) == 4
    assert kv.span(3.999, 2) == 5
    assert kv.span(4.0, 2) == 7  # 4 is a double knot: [u_7, u_8) = [4, 5)
    # The last knot belongs to the last non-empty span, n = m - p - 1 = 7 (A2.1).
    assert kv.span(5.0, 2) == 7


def test_span_agrees_with_a_literal_search() -> None:
    rng = np.random.default_rng(7)
    knots = np.sort(np.r_[[0.0] * 4, rng.integers(1, 6, 10).astype(float), [6.0] * 4])
    kv, p = KnotVector(knots), 3
    n = len(knots) - p - 1
    for u in np.r_[np.unique(knots), rng.uniform(0, 6, 50)]:
        # The half-open rule with the last non-empty span closed on the right.
        expected = n - 1 if u == knots[n] else max(i for i in range(p, n) if knots[i] <= u)
        assert kv.span(u, p) == expected, u


@pytest.mark.parametrize(
    ("n_control", "degree"), [(5, 3), (4, 1), (3, 2), (8, 3), (6, 5), (1, 0), (4, 0)]
)
def test_clamped_is_the_notes_equation_1_3(n_control: int, degree: int) -> None:
    kv = KnotVector.clamped(n_control, degree)
    np.testing.assert_array_equal(kv.values, _notes_clamped(n_control, degree))
    assert len(kv) == n_control + degree + 1


@pytest.mark.parametrize(
    ("kind", "case"),
    [(kind, case) for kind in ("clamped", "unclamped")
     for case in refdata.load("notes")["knot_vectors"][kind]],
)  # fmt: skip
def test_the_notes_knot_vectors(kind: str, case: dict[str, Any]) -> None:
    # Equation (1.3) and the periodic u_i = i (tests/data/notes.json); where the notes
    # misprint the vector, knotwork's differs from the print.
    kv = getattr(KnotVector, kind)(case["n_control"], case["degree"])
    np.testing.assert_array_equal(kv.values, case["knots"])
    if "notes_print" in case:
        assert kv.values.tolist() != case["notes_print"]


def test_generators_give_the_issue_examples() -> None:
    # The errata: degree 3 on five points has nine knots, not the notes' eight.
    np.testing.assert_array_equal(KnotVector.clamped(5, 3).values, [0, 0, 0, 0, 1, 2, 2, 2, 2])
    np.testing.assert_array_equal(KnotVector.clamped(4, 1).values, [0, 0, 1, 2, 3, 3])
    # Periodic uniform: 0 .. n + k (the errata: eight knots for a cubic on four points).
    np.testing.assert_array_equal(KnotVector.unclamped(4, 3).values, np.arange(8.0))
    np.testing.assert_array_equal(KnotVector.unclamped(5, 2).values, np.arange(8.0))
    # The closed curve on n points: -degree .. n + degree, domain [0, n].
    np.testing.assert_array_equal(KnotVector.closed(4, 2).values, np.arange(-2.0, 7.0))
    assert KnotVector.closed(4, 3).domain(3) == (0.0, 4.0)


def test_domain_maps_knots_affinely() -> None:
    # The notes' normalisation to [0, 1]: the integers 0..3 divided by 3.
    _close(
        KnotVector.clamped(4, 1, domain=(0, 1)).values, [0, 0, 1 / 3, 2 / 3, 1, 1], atol=0, rtol=EPS
    )
    np.testing.assert_array_equal(
        KnotVector.clamped(5, 3, domain=(2, 6)).values, [2, 2, 2, 2, 4, 6, 6, 6, 6]
    )
    # Unclamped: the domain [u_3, u_4] = [3, 4] becomes [0, 1]; the spacing stays 1.
    kv = KnotVector.unclamped(4, 3, domain=(0, 1))
    assert kv.domain(3) == (0.0, 1.0)
    np.testing.assert_array_equal(kv.values, np.arange(-3.0, 5.0))
    kv = KnotVector.unclamped(5, 3, domain=(-1, 1))
    assert kv.domain(3) == (-1.0, 1.0)
    np.testing.assert_array_equal(np.diff(kv.values), np.ones(8))


def test_a_mapped_curve_is_the_same_curve_reparametrised() -> None:
    s = np.linspace(0, 2, 17)
    a, b = -1.0, 3.0
    mapped = BSpline.clamped(P5, 3, domain=(a, b))
    assert mapped.domain == (a, b)
    _close(mapped(a + (b - a) * s / 2), BSpline.clamped(P5, 3)(s), atol=1e-14)


# ---------------------------------------------------------------------------------------
# Basis functions: sparse and dense agree; the notes' and the book's exact values
# ---------------------------------------------------------------------------------------


def test_sparse_basis_is_the_dense_basis() -> None:
    u = np.r_[np.linspace(0, 5, 21), [2.5, 4.0, 5.0]]
    dense = kw.basis(NURBS_U, 2, u)
    s = kw.basis_sparse(NURBS_U, 2, u)
    np.testing.assert_array_equal(s.to_dense(), dense)
    assert s.n_basis == 8
    kv = KnotVector(NURBS_U)
    np.testing.assert_array_equal(s.first, [kv.span(x, 2) - 2 for x in u])
    csr = s.to_scipy()
    assert isinstance(csr, sparse.csr_array)
    assert csr.shape == (len(u), 8)
    np.testing.assert_array_equal(csr.toarray(), dense)
    d = kw.basis_sparse(NURBS_U, 2, u, nu=3)
    np.testing.assert_array_equal(d.to_dense(), kw.basis_derivatives(NURBS_U, 2, u, 3))
    np.testing.assert_array_equal(d.to_scipy().toarray(), dense)


def test_basis_function_is_a_column_of_basis() -> None:
    u = np.linspace(0, 5, 41)
    dense = kw.basis(NURBS_U, 2, u)
    for i in range(8):
        np.testing.assert_array_equal(kw.basis_function(NURBS_U, 2, i, u), dense[:, i])


def test_degree_2_on_0_0_0_1_1_1_is_bernstein() -> None:
    # The notes' first exercise: N_{0,3} = (1-u)^2, N_{1,3} = 2u(1-u), N_{2,3} = u^2.
    u = np.linspace(0, 1, 17)
    expected = np.column_stack([(1 - u) ** 2, 2 * u * (1 - u), u**2])
    _close(kw.basis([0, 0, 0, 1, 1, 1], 2, u), expected, atol=2 * EPS)
    # The curve is the Bezier curve on the same points.
    pts = [[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]]
    bernstein = expected @ np.array(pts)
    _close(BSpline([0, 0, 0, 1, 1, 1], pts, 2)(u), bernstein, atol=8 * EPS)
    _close(Bezier(pts)(u), bernstein, atol=8 * EPS)


def test_degree_1_on_0_0_1_2_3_3_is_the_notes_piecewise_line() -> None:
    # The notes: (1-u)p0 + u p1 on [0,1], (2-u)p1 + (u-1)p2 on [1,2], (3-u)p2 + (u-2)p3.
    p0, p1, p2, p3 = P4
    u = np.linspace(0, 3, 25)
    expected = np.array(
        [
            (1 - x) * p0 + x * p1
            if x <= 1
            else (2 - x) * p1 + (x - 1) * p2
            if x <= 2
            else (3 - x) * p2 + (x - 2) * p3
            for x in u
        ]
    )
    curve = BSpline([0, 0, 1, 2, 3, 3], P4, 1)
    _close(curve(u), expected, atol=4 * EPS)
    # Knot points: P(u_i) is a control point, including the last knot.
    np.testing.assert_array_equal(curve([0.0, 1.0, 2.0, 3.0]), P4)


def test_degree_1_on_0_0_1_2_3_4_4_is_piecewise_linear() -> None:
    # The notes' degree 1 exercise on five points: on [i, i+1], (i+1-u) p_i + (u-i) p_{i+1}.
    pts = P5
    u = np.linspace(0, 4, 33)
    i = np.minimum(np.floor(u), 3).astype(int)
    expected = (i + 1 - u)[:, None] * pts[i] + (u - i)[:, None] * pts[i + 1]
    curve = BSpline([0, 0, 1, 2, 3, 4, 4], pts, 1)
    _close(curve(u), expected, atol=4 * EPS)
    np.testing.assert_array_equal(curve([0.0, 1.0, 2.0, 3.0, 4.0]), pts)


def test_degree_3_on_five_points_matches_scipy() -> None:
    # The notes' degree 3 exercise on the corrected nine knots, against scipy.
    u = np.r_[np.linspace(0, 2, 41), [1.0, 2.0]]
    reference = interpolate.BSpline(np.array(K9), P5, 3)(u)
    _close(BSpline(K9, P5, 3)(u), reference)
    _close(kw.basis(K9, 3, u), interpolate.BSpline.design_matrix(u, np.array(K9), 3).toarray())
    # Clamped: the curve passes through the first and last control points.
    np.testing.assert_array_equal(BSpline(K9, P5, 3)([0.0, 2.0]), P5[[0, -1]])


def _floats(values: list[Any]) -> list[float]:
    return [float(refdata.exact(v)) for v in values]


def test_nurbs_book_example_2_3() -> None:
    # U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2, u = 5/2: span 4 and N_{2,2} = 1/8, N_{3,2} = 6/8,
    # N_{4,2} = 1/8; the lower degrees N_{4,0} = 1, N_{3,1} = N_{4,1} = 1/2.
    ex = BOOK["example_2_3"]
    u, first, values = float(refdata.exact(ex["u"])), ex["first"], _floats(ex["values"])
    row = kw.basis(NURBS_U, 2, u)
    np.testing.assert_array_equal(row, [0.0] * first + values + [0.0] * (8 - first - 3))
    tri = kw.basis_triangle(NURBS_U, 2, u)
    assert tri.span == ex["span"]
    assert tri.u == 2.5
    assert [first for first, _ in tri.rows] == [r["first"] for r in ex["triangle"]]
    for (_, got), want in zip(tri.rows, ex["triangle"]):
        np.testing.assert_array_equal(got, _floats(want["values"]))
    s = kw.basis_sparse(NURBS_U, 2, [u])
    assert s.first.tolist() == [first]
    np.testing.assert_array_equal(s.values, [values])


def test_nurbs_book_example_2_4_derivatives() -> None:
    # On [2, 3) (Ex. 2.2): N_{2,2} = (3-u)^2/2, N_{3,2} = -11/2 + 5u - u^2, N_{4,2} = (u-2)^2/2;
    # Ex. 2.4: N'_{2,2} = u - 3, N'_{3,2} = 5 - 2u, N'_{4,2} = u - 2; second: 1, -2, 1.
    u = np.linspace(2, 3, 9)[:-1]
    d = kw.basis_derivatives(NURBS_U, 2, u, 3)
    on_2_3 = [
        next(p for p in f if p["interval"] == [2, 3])["coefficients"]
        for f in BOOK["example_2_2"]["basis"][2:5]
    ]
    powers = np.polynomial.polynomial.polyval
    c = [np.array(_floats(cs)) for cs in on_2_3]
    values = np.column_stack([powers(u, ci) for ci in c])
    first = np.column_stack([powers(u, np.polynomial.polynomial.polyder(ci)) for ci in c])
    second = np.column_stack([powers(u, np.polynomial.polynomial.polyder(ci, 2)) for ci in c])
    # Different roundings of the same polynomial: a few ulps of the largest term (~6).
    _close(d[0][:, 2:5], values, atol=8 * EPS)
    _close(d[1][:, 2:5], first, atol=8 * EPS)
    _close(d[2][:, 2:5], second, atol=8 * EPS)
    # Ex. 2.4 itself at u = 5/2.
    ex = BOOK["example_2_4"]
    at = kw.basis_derivatives(NURBS_U, 2, float(refdata.exact(ex["u"])), 2)[:, 2:5]
    _close(at, [_floats(row) for row in ex["derivatives"]], atol=8 * EPS)
    # Derivatives beyond the degree-th are zero.
    np.testing.assert_array_equal(d[3], np.zeros((len(u), 8)))
    # Zero outside the span's p + 1 functions.
    np.testing.assert_array_equal(d[:, :, :2], 0.0)
    np.testing.assert_array_equal(d[:, :, 5:], 0.0)


def test_partition_of_unity_including_the_last_knot() -> None:
    for knots, p in [(NURBS_U, 2), (K9, 3), ([0, 0, 1, 2, 3, 3], 1), (np.arange(10.0), 3)]:
        a, b = KnotVector(knots).domain(p)
        distinct = np.unique(knots)
        u = np.r_[np.linspace(a, b, 31), distinct[(distinct >= a) & (distinct <= b)]]
        _close(kw.basis(knots, p, u).sum(axis=-1), 1.0, atol=4 * EPS, rtol=0)


# ---------------------------------------------------------------------------------------
# Unclamped and closed curves against the notes' formulas
# ---------------------------------------------------------------------------------------

# The notes' matrix form of the periodic uniform cubic on one span:
# P(t) = [t^3 t^2 t 1] M [p_0 .. p_3]^T.
NOTES_M = np.array([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]) / 6


def _uniform_cubic_n04(t: Any) -> Any:
    """N_{0,4} on the knots 0, 1, 2, 3, 4 (uniform cubic), piecewise, zero outside."""
    t = np.asarray(t, dtype=float)
    return np.select(
        [(0 <= t) & (t < 1), (1 <= t) & (t < 2), (2 <= t) & (t < 3), (3 <= t) & (t < 4)],
        [
            t**3 / 6,
            (-3 * t**3 + 12 * t**2 - 12 * t + 4) / 6,
            (3 * t**3 - 24 * t**2 + 60 * t - 44) / 6,
            (4 - t) ** 3 / 6,
        ],
        0.0,
    )


def test_uniform_cubic_n04_agrees_with_the_notes_normalised_functions() -> None:
    # Sanity of the test's own reference: the four pieces of N_{0,4} are the notes'
    # N_3, N_2, N_1, N_0 of the normalised span (item 9).
    t = np.linspace(0, 1, 11)[:-1]
    notes = [
        (1 - t) ** 3 / 6,
        (3 * t**3 - 6 * t**2 + 4) / 6,
        (-3 * t**3 + 3 * t**2 + 3 * t + 1) / 6,
        t**3 / 6,
    ]
    for piece in range(4):
        _close(_uniform_cubic_n04(t + piece), notes[3 - piece], atol=4 * EPS)


@pytest.mark.parametrize("n_points", [4, 5, 7])
def test_closed_curve_is_the_notes_wrapped_sum(n_points: int) -> None:
    # The notes: P(u) = sum_i N_{0,k}((u - i) mod (n+1)) p_i on [0, n+1], k = 4.
    pts = np.random.default_rng(n_points).standard_normal((n_points, 2))
    curve = BSpline.closed(pts, 3)
    assert curve.periodic
    assert curve.domain == (0.0, float(n_points))
    u = np.r_[
        np.linspace(0, n_points, 8 * n_points + 1), [-1.3, n_points + 2.7, 0.5 + 3 * n_points]
    ]
    expected = sum(
        _uniform_cubic_n04((u - i) % n_points)[:, None] * pts[i] for i in range(n_points)
    )
    # Points ~N(0, 1), reference polynomials in expanded (not nested) form: ~1e-14.
    _close(curve(u), expected, atol=1e-13)
    # It is closed: the end of the domain is its start.
    _close(curve(float(n_points)), curve(0.0), atol=1e-15)


def test_closed_cubic_on_four_points_is_the_notes_matrix_form() -> None:
    # On [0, 1) the wrapped sum weighs p_1, p_2, p_3, p_0 with the notes' N_0 .. N_3.
    t = np.linspace(0, 1, 11)[:-1]
    powers = np.column_stack([t**3, t**2, t, np.ones_like(t)])
    expected = powers @ NOTES_M @ SQUARE[[1, 2, 3, 0]]
    _close(BSpline.closed(SQUARE, 3)(t), expected, atol=4 * EPS)


def test_unclamped_cubic_on_four_points_is_the_notes_matrix_form() -> None:
    # Knots 0..7, domain [3, 4]: the notes' P(t) = [t^3 t^2 t 1] M [p_0..p_3]^T, t = u - 3.
    t = np.linspace(0, 1, 11)
    powers = np.column_stack([t**3, t**2, t, np.ones_like(t)])
    curve = BSpline.unclamped(P4, 3)
    assert curve.domain == (3.0, 4.0)
    _close(curve(3 + t), powers @ NOTES_M @ P4, atol=4 * EPS)
    # It does not pass through its end points (the notes): P(3) = (p0 + 4 p1 + p2) / 6.
    _close(curve(3.0), (P4[0] + 4 * P4[1] + P4[2]) / 6, atol=2 * EPS)


# ---------------------------------------------------------------------------------------
# Bezier curves
# ---------------------------------------------------------------------------------------

# De Casteljau on CUBIC by hand, dividing each segment in the ratio u : 1 - u.
DE_CASTELJAU = {
    0.25: [
        [[0.25, 0.5], [1.5, 2.0], [3.25, 1.5]],
        [[0.5625, 0.875], [1.9375, 1.875]],
        [[0.90625, 1.125]],
    ],
    0.5: [
        [[0.5, 1.0], [2.0, 2.0], [3.5, 1.0]],
        [[1.25, 1.5], [2.75, 1.5]],
        [[2.0, 1.5]],
    ],
    0.75: [
        [[0.75, 1.5], [2.5, 2.0], [3.75, 0.5]],
        [[2.0625, 1.875], [3.4375, 0.875]],
        [[3.09375, 1.125]],
    ],
}


def _bernstein(points: Any, u: Any) -> Any:
    """The notes' P(u) = sum_i C(n, i) u^i (1-u)^(n-i) p_i, written out."""
    points = np.asarray(points, dtype=float)
    n = len(points) - 1
    u = np.asarray(u, dtype=float)[..., None]
    return sum(math.comb(n, i) * u**i * (1 - u) ** (n - i) * points[i] for i in range(n + 1))


@pytest.mark.parametrize("u", [0.25, 0.5, 0.75])
def test_de_casteljau_levels_by_hand(u: float) -> None:
    levels = Bezier(CUBIC).de_casteljau(u)
    assert len(levels) == 4
    np.testing.assert_array_equal(levels[0], CUBIC)
    for level, expected in zip(levels[1:], DE_CASTELJAU[u]):
        # Dyadic numbers: every convex combination is exact in floating point.
        np.testing.assert_array_equal(level, expected)
    np.testing.assert_array_equal(Bezier(CUBIC)(u), DE_CASTELJAU[u][-1][0])
    _close(levels[-1][0], _bernstein(CUBIC, u), atol=2 * EPS)


def test_bezier_is_the_bernstein_form() -> None:
    u = np.linspace(0, 1, 21)
    _close(Bezier(CUBIC)(u), _bernstein(CUBIC, u), atol=16 * EPS)
    _close(Bezier(P5)(u), _bernstein(P5, u), atol=16 * EPS)
    # Passes through P_0 and P_n.
    np.testing.assert_array_equal(Bezier(P5)([0.0, 1.0]), P5[[0, -1]])


def test_split_is_the_construction() -> None:
    left, right = Bezier(CUBIC).split(0.25)
    levels = DE_CASTELJAU[0.25]
    # Left: the first point of each level; right: the last ones, from the bottom up.
    np.testing.assert_array_equal(
        left.control_points, [CUBIC[0], levels[0][0], levels[1][0], levels[2][0]]
    )
    np.testing.assert_array_equal(
        right.control_points, [levels[2][0], levels[1][1], levels[0][2], CUBIC[3]]
    )
    t = np.linspace(0, 1, 11)
    _close(left(t), _bernstein(CUBIC, 0.25 * t), atol=8 * EPS)
    _close(right(t), _bernstein(CUBIC, 0.25 + 0.75 * t), atol=8 * EPS)
    # Splitting at an end gives a degenerate piece and the curve itself.
    a, b = Bezier(CUBIC).split(0.0)
    np.testing.assert_array_equal(a.control_points, np.tile(CUBIC[0], (4, 1)))
    np.testing.assert_array_equal(b.control_points, CUBIC)


def test_bezier_derivative_and_end_tangents() -> None:
    curve = Bezier(CUBIC)
    d = curve.derivative()
    # The hodograph: n (p_{i+1} - p_i), a Bezier curve of degree n - 1.
    assert d.degree == 2
    np.testing.assert_array_equal(d.control_points, 3 * np.diff(CUBIC, axis=0))
    # End tangents n (P1 - P0) and n (Pn - Pn-1): the notes omit the factor n (errata).
    np.testing.assert_array_equal(d(0.0), 3 * (CUBIC[1] - CUBIC[0]))
    np.testing.assert_array_equal(d(1.0), 3 * (CUBIC[3] - CUBIC[2]))
    # Second derivative: n (n - 1) (p_{i+2} - 2 p_{i+1} + p_i).
    np.testing.assert_array_equal(curve.derivative(2).control_points, [[6, -12], [-6, -12]])
    # Beyond the degree: the zero curve.
    np.testing.assert_array_equal(curve.derivative(4)(np.linspace(0, 1, 5)), np.zeros((5, 2)))
    np.testing.assert_array_equal(curve.derivative(0).control_points, CUBIC)
    # Against the derivative of the Bernstein form:
    # P'(u) = 3[(1-u)^2 (p1-p0) + 2u(1-u)(p2-p1) + u^2 (p3-p2)].
    u = np.linspace(0, 1, 11)[:, None]
    q = np.diff(CUBIC, axis=0)
    expected = 3 * ((1 - u) ** 2 * q[0] + 2 * u * (1 - u) * q[1] + u**2 * q[2])
    _close(d(u[:, 0]), expected, atol=16 * EPS)
    # curve(u, nu) evaluates the same hodographs, and writes into out= on request.
    _close(curve(u[:, 0], 1), expected, atol=16 * EPS)
    # P''(u) = 6[(1-u)(p2 - 2 p1 + p0) + u (p3 - 2 p2 + p1)]: [6, -12] to [-6, -12].
    second = (1 - u) * np.array([6.0, -12.0]) + u * np.array([-6.0, -12.0])
    buffer = np.full((11, 2), np.nan)
    assert curve(u[:, 0], 2, out=buffer) is buffer
    _close(buffer, second, atol=16 * EPS)
    np.testing.assert_array_equal(curve(u[:, 0], 4), np.zeros((11, 2)))
    np.testing.assert_array_equal(curve(u[:, 0], 0), curve(u[:, 0]))


def test_bezier_out_and_unsorted_parameters() -> None:
    # Parameters in any order, both halves of [0, 1] mixed (the kernel picks each
    # half's form per parameter), into a reused buffer: the Bernstein form's values.
    u = np.random.default_rng(4).permutation(np.linspace(0, 1, 5001))
    for points in (CUBIC, P5, np.random.default_rng(5).uniform(-1, 1, (11, 3))):
        curve = Bezier(points)
        buffer = np.full((len(u), np.shape(points)[1]), np.nan)
        assert curve(u, out=buffer) is buffer
        _close(buffer, _bernstein(points, u), atol=32 * EPS * np.max(np.abs(points)))
        np.testing.assert_array_equal(buffer[np.argsort(u)], curve(np.sort(u)))
        np.testing.assert_array_equal(curve(u[:100]), buffer[:100])  # a small batch


def test_bezier_reversed_is_the_same_curve_backwards() -> None:
    curve = Bezier(P5)
    back = curve.reversed()
    np.testing.assert_array_equal(back.control_points, P5[::-1])
    u = np.linspace(0, 1, 21)
    _close(back(u), curve(1 - u), atol=8 * EPS)
    assert back.reversed() == curve


def test_bezier_to_bspline() -> None:
    curve = Bezier(CUBIC)
    spline = curve.to_bspline()
    assert isinstance(spline, BSpline)
    assert spline.degree == 3
    # A Bezier curve is the clamped B-spline on 0 (n+1 times), 1 (n+1 times).
    np.testing.assert_array_equal(spline.knots, [0, 0, 0, 0, 1, 1, 1, 1])
    np.testing.assert_array_equal(spline.control_points, CUBIC)
    u = np.linspace(0, 1, 33)
    _close(spline(u), curve(u), atol=8 * EPS)
    scalar = Bezier([0.0, 2.0, -1.0]).to_bspline()
    assert scalar.control_points.shape == (3,)
    assert scalar(0.5).shape == ()


def test_bezier_of_degree_1000_is_finite_and_accurate() -> None:
    n = 1000
    s = np.arange(n + 1) / n
    # Linear precision of the Bernstein basis: sum (i/n) B_{n,i}(u) = u and
    # sum (i/n)^2 B_{n,i}(u) = u^2 + u(1-u)/n (the moments of the binomial distribution).
    curve = Bezier(np.column_stack([s, s**2]))
    assert curve.degree == n
    u = np.linspace(0, 1, 101)
    p = curve(u)
    assert np.all(np.isfinite(p))
    # De Casteljau's forward error grows like n * eps (here 1e3 * 1.1e-16 ~ 1e-13).
    _close(p[:, 0], u, atol=2e-13, rtol=0)
    _close(p[:, 1], u**2 + u * (1 - u) / n, atol=2e-13, rtol=0)


def test_bezier_of_degree_1000_lies_in_the_convex_hull() -> None:
    pts = np.random.default_rng(1000).uniform(-1, 1, (1001, 2))
    p = Bezier(pts)(np.linspace(0, 1, 201))
    assert np.all(np.isfinite(p))
    hull = spatial.Delaunay(pts)
    assert np.all(hull.find_simplex(p) >= 0)


def test_bezier_extrapolate_continues_the_polynomial() -> None:
    u = np.array([-0.5, -0.1, 1.1, 2.0])
    _close(Bezier(CUBIC)(u, extrapolate=True), _bernstein(CUBIC, u), atol=1e-13)


# ---------------------------------------------------------------------------------------
# Derivatives and extrapolation against scipy
# ---------------------------------------------------------------------------------------


def _random_spline(
    rng: np.random.Generator, degree: int, dim: int, max_mult: int | None = None
) -> tuple[Any, Any]:
    """Clamped knots with repeated interior knots (multiplicity <= max_mult <= degree)."""
    top = max(degree, 1) if max_mult is None else max_mult
    interior = np.repeat(np.sort(rng.uniform(0, 1, 4)), rng.integers(1, top + 1, 4))
    knots = np.r_[[0.0] * (degree + 1), interior, [1.0] * (degree + 1)]
    n = len(knots) - degree - 1
    return knots, rng.standard_normal((n, dim))


DEGREE_PARAMS = [pytest.param(p, id=f"degree-{p}") for p in range(6)]


def test_derivative_of_the_minimal_linear_spline() -> None:
    # P(u) = u on [0, 1]: P' = 1, a degree 0 spline on the knots 0, 1.
    d = BSpline([0, 0, 1, 1], [0.0, 1.0], 1).derivative()
    assert d.degree == 0
    np.testing.assert_array_equal(d.knots, [0.0, 1.0])
    np.testing.assert_array_equal(d([0.0, 0.5, 1.0]), [1.0, 1.0, 1.0])


def test_first_derivative_of_a_quadratic_agrees_with_derivatives() -> None:
    rng = np.random.default_rng(2)
    knots, c = _random_spline(rng, 2, 2)
    curve = BSpline(knots, c, 2)
    u = np.r_[np.linspace(0, 1, 23), knots]
    d = curve.derivative()
    assert d.degree == 1
    expected = interpolate.BSpline(knots, c, 2).derivative()(u)
    _close(d(u), curve.derivatives(u, 1)[1], atol=1e-13 * (np.abs(expected).max() + 1))
    _close(d(u), expected, atol=1e-13 * (np.abs(expected).max() + 1))


@pytest.mark.parametrize("degree", DEGREE_PARAMS)
def test_derivative_curve_agrees_with_derivatives(degree: int) -> None:
    rng = np.random.default_rng(degree)
    knots, c = _random_spline(rng, degree, 2)
    curve = BSpline(knots, c, degree)
    u = np.r_[np.linspace(0, 1, 23), knots]
    table = curve.derivatives(u, degree + 1)
    reference = interpolate.BSpline(knots, c, degree)
    for k in range(1, degree + 2):
        d = curve.derivative(k)
        assert d.degree == max(degree - k, 0)
        scale = np.abs(table[k]).max() + 1
        _close(d(u), table[k], atol=1e-13 * scale)
        if k <= _scipy_orders(knots, degree):
            _close(d(u), reference.derivative(k)(u), atol=1e-13 * scale)


def _scipy_orders(knots: Any, degree: int) -> int:
    """How often scipy's BSpline.derivative can differentiate: it divides by
    t[i+p+1] - t[i+1] at each step, so an interior knot of multiplicity m allows
    p - m + 1 derivatives (its own limitation, not a property of the spline)."""
    _, counts = np.unique(knots[degree + 1 : len(knots) - degree - 1], return_counts=True)
    m = int(counts.max()) if len(counts) else 1
    return degree - m + 1


@pytest.mark.parametrize("simple", [True, False], ids=["simple-knots", "repeated-knots"])
@pytest.mark.parametrize("degree", range(6))
def test_derivatives_match_scipy(degree: int, simple: bool) -> None:
    rng = np.random.default_rng(100 + degree)
    knots, c = _random_spline(rng, degree, 3, max_mult=1 if simple else None)
    curve = BSpline(knots, c, degree)
    # On and between the knots, the last one included; at a knot scipy and knotwork both
    # take the derivative from the right (the left limit at the end of the domain).
    u = np.r_[np.linspace(0, 1, 37), np.unique(knots)]
    table = curve.derivatives(u, degree + 2)
    reference = interpolate.BSpline(knots, c, degree)
    orders = _scipy_orders(knots, degree)
    if simple:
        assert orders == degree
    for k in range(orders + 1):
        expected = reference.derivative(k)(u) if k else reference(u)
        _close(table[k], expected, atol=1e-13 * (np.abs(expected).max() + 1))
    np.testing.assert_array_equal(table[degree + 1 :], 0.0)


def test_scalar_derivatives() -> None:
    curve = BSpline.clamped([0.0, 1.0, 4.0], 2)
    # P(u) = 2u(1-u) + 4u^2 = 2u + 2u^2 on [0, 1]: P' = 2 + 4u, P'' = 4.
    u = np.linspace(0, 1, 5)
    np.testing.assert_allclose(curve.derivatives(u, 2), [2 * u + 2 * u**2, 2 + 4 * u, 4 + 0 * u])
    d = curve.derivative()
    assert d.control_points.tolist() == [2.0, 6.0]
    _close(d(u), 2 + 4 * u, atol=4 * EPS)


@pytest.mark.parametrize("degree", [1, 2, 3, 4])
def test_extrapolate_matches_scipy(degree: int) -> None:
    rng = np.random.default_rng(200 + degree)
    knots, c = _random_spline(rng, degree, 2, max_mult=1)
    curve = BSpline(knots, c, degree)
    reference = interpolate.BSpline(knots, c, degree, extrapolate=True)
    u = np.array([-0.75, -0.1, -1e-9, 1 + 1e-9, 1.2, 1.9])
    expected = reference(u)
    _close(curve(u, extrapolate=True), expected, atol=1e-13 * (np.abs(expected).max() + 1))
    for k in range(1, degree + 1):
        _close(
            curve.derivatives(u, k, extrapolate=True)[k],
            reference.derivative(k)(u),
            atol=1e-13 * (np.abs(reference.derivative(k)(u)).max() + 1),
        )
    # Inside the domain extrapolate=True changes nothing.
    inside = np.linspace(0, 1, 9)
    np.testing.assert_array_equal(curve(inside, extrapolate=True), curve(inside))
    scalar = BSpline(knots, c[:, 0], degree)
    _close(scalar(u, extrapolate=True), expected[:, 0], atol=1e-13 * (np.abs(expected).max() + 1))


def test_unclamped_extrapolation_matches_scipy() -> None:
    curve = BSpline.unclamped(P5, 3)
    reference = interpolate.BSpline(np.arange(9.0), P5, 3, extrapolate=True)
    u = np.array([0.0, 2.5, 5.5, 8.0])
    _close(curve(u, extrapolate=True), reference(u), atol=1e-12)


@pytest.mark.parametrize("seed", range(30))
def test_values_at_every_knot_match_scipy(seed: int) -> None:
    rng = np.random.default_rng(300 + seed)
    degree, dim = int(rng.integers(0, 8)), int(rng.integers(1, 5))
    knots, c = _random_spline(rng, degree, dim)
    curve = BSpline(knots, c, degree)
    u = np.r_[np.unique(knots), np.linspace(0, 1, 15)]
    expected = interpolate.BSpline(knots, c, degree)(u)
    _close(curve(u), expected, atol=1e-13 * (np.abs(c).max() + 1))


# --- the derivative count is `nu`; `order=` (the notes' word for degree + 1) is its old name
QUADRATIC = [[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]]  # P'(u) = 2(1 - u)(1, 2) + 2u(2, -2)


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        # P'(1/2) = (1, 2) + (2, -2) = (3, 0) and P''(u) = 2((2, -2) - (1, 2)) = (2, -8).
        (lambda: Bezier(QUADRATIC).derivatives(0.5, order=2),
         lambda: Bezier(QUADRATIC).derivatives(0.5, nu=2),
         [[1.25, 1.0], [3.0, 0.0], [2.0, -8.0]]),
        (lambda: Bezier(QUADRATIC).derivative(order=1)(0.5),
         lambda: Bezier(QUADRATIC).derivative(nu=1)(0.5), [3.0, 0.0]),
        # The clamped quadratic on three points is the same Bezier curve.
        (lambda: BSpline.clamped(QUADRATIC, 2).derivative(order=2)(0.25),
         lambda: BSpline.clamped(QUADRATIC, 2).derivative(nu=2)(0.25), [2.0, -8.0]),
        # The NURBS Book Ex. 2.3 at u = 5/2: N_{2,2}, N_{3,2}, N_{4,2} = 1/8, 3/4, 1/8, and
        # the derivatives -1/2, 0, 1/2 (N_{2,2} = (3 - u)^2 / 2, N_{4,2} = (u - 2)^2 / 2).
        (lambda: kw.basis_derivatives(NURBS_U, 2, 2.5, order=1)[1][2:5],
         lambda: kw.basis_derivatives(NURBS_U, 2, 2.5, nu=1)[1][2:5], [-0.5, 0.0, 0.5]),
        (lambda: kw.basis_sparse(NURBS_U, 2, [2.5], order=1).values[1, 0],
         lambda: kw.basis_sparse(NURBS_U, 2, [2.5], nu=1).values[1, 0], [-0.5, 0.0, 0.5]),
    ],
    ids=["derivatives", "bezier-derivative", "bspline-derivative", "basis-derivatives",
         "basis-sparse"],
)  # fmt: skip
def test_order_keyword_still_works_and_warns(old: Any, new: Any, expected: Any) -> None:
    with pytest.warns(DeprecationWarning, match=r"order=.*deprecated.*nu"):
        before = old()
    _close(before, expected)
    np.testing.assert_array_equal(before, new())


def test_nu_and_order_together_are_refused() -> None:
    with pytest.raises(TypeError, match="nu= and its deprecated name order="):
        Bezier(QUADRATIC).derivatives(0.5, nu=1, order=1)


def test_the_derivative_count_is_named_nu_everywhere() -> None:
    import inspect

    for function in (kw.Bezier.derivatives, kw.NURBS.derivatives, kw.BSpline.derivative,
                     kw.Bezier.derivative, kw.basis_derivatives, kw.basis_sparse):  # fmt: skip
        params = inspect.signature(function).parameters
        assert "nu" in params and "order" not in params, function
