"""knotwork.NURBS: exact conics, rational derivatives (A4.2), the toolbox operations in
homogeneous coordinates, value semantics, and the weight errors.

Expected values are closed forms: a circle's points lie at distance ``r`` from its
centre, its tangent is perpendicular to the radius and ``(C - O) . C'' = -|C'|^2``; an
ellipse satisfies its implicit equation; the end derivative of a rational curve is
``C'(0) = p / u_{p+1} * w_1 / w_0 * (P_1 - P_0)`` (The NURBS Book, eq. (4.9)); equal
weights give the B-spline (eq. (4.2)).
"""

from __future__ import annotations

import doctest
import math
import pickle
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import knotwork.curves.nurbs
from knotwork import BSpline, KnotError, ShapeError, WeightError
from knotwork.curves.nurbs import NURBS
from knotwork.errors import CurveError, DomainError, ParameterError

EPS = np.finfo(float).eps
U1000 = np.linspace(0.0, 1.0, 1000)
S2 = math.sqrt(2) / 2


def cubic() -> NURBS:
    """A rational cubic with a double knot and uneven weights."""
    knots = [0, 0, 0, 0, 0.5, 1, 1, 2, 3, 3, 3, 3]
    pts = [[0, 0], [1, 2], [2, 3], [3, 1], [4, 0], [5, 2], [6, 3], [7, 1]]
    return NURBS(knots, pts, 3, weights=[1.0, 0.5, 2.0, 1.5, 0.7, 3.0, 1.2, 1.0])


def closed() -> NURBS:
    return NURBS.closed([[0, 0], [1, 0], [2, 1], [1, 2], [0, 1]], 3, weights=[1, 2, 0.5, 1.5, 1])


def dense(c: NURBS, n: int = 1001) -> np.ndarray:
    a, b = c.domain
    return np.linspace(a, b, n)


def radius_error(pts: np.ndarray, center: np.ndarray, r: float) -> float:
    return float(np.max(np.abs(np.linalg.norm(pts - center, axis=-1) - r)) / r)


# --- exact conics -----------------------------------------------------------------------


def test_quarter_circle_weights_one_sqrt2_over_2_one() -> None:
    # The NURBS Book, sec. 7.5: the 90-degree arc is the quadratic with weights (1, cos 45, 1).
    q = NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, S2, 1])
    assert radius_error(q(U1000), np.zeros(2), 1.0) <= 1e-15
    np.testing.assert_allclose(q(0.5), [S2, S2], rtol=0, atol=EPS / 2)
    # Eq. (4.9): C'(0) = 2 (w1 / w0) (P1 - P0) = (0, sqrt 2).
    np.testing.assert_allclose(q.derivatives(0.0, 1)[1], [0, math.sqrt(2)], rtol=0, atol=2 * EPS)
    a = NURBS.arc([0, 0], 1, 0, math.pi / 2)
    assert a.n_control == 3 and abs(a.weights[1] - S2) <= EPS
    np.testing.assert_allclose(a(U1000), q(U1000), rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("center", "r"), [([0.0, 0.0], 1.0), ([3.0, -2.0], 2.5), ([0.25, 0.5], 1e-3), ([1, 1], 1e3)]
)
def test_circle_points_are_on_the_circle(center: list[float], r: float) -> None:
    c = NURBS.circle(center, r)
    assert c.n_control == 9 and c.degree == 2 and c.domain == (0.0, 1.0)
    assert c.knots.tolist() == [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
    assert c.weights.tolist() == [1, S2, 1, S2, 1, S2, 1, S2, 1]
    # Relative to r; coordinates are rounded relative to |center| + r.
    scale = 1 + np.abs(center).sum() / r
    assert radius_error(c(U1000), np.array(center), r) <= 1e-15 * scale
    assert c(0).tolist() == c(1).tolist() == [center[0] + r, center[1]]


def test_circle_angles_increase() -> None:
    c = NURBS.circle([1, 2], 3)
    x, y = (c(U1000) - [1, 2]).T
    theta = np.unwrap(np.arctan2(y, x))
    assert np.all(np.diff(theta) > 0)
    assert abs(theta[-1] - 2 * math.pi) < 1e-15


@pytest.mark.parametrize(
    ("start", "end", "narcs"),
    [
        (0.0, math.pi / 2, 1),
        (0.3, 2.0, 2),
        (-1.0, 2.5, 3),
        (0.5, 5.5, 4),
        (2.0, 0.5, 1),  # clockwise
        (1.0, -3.0, 3),
        (0.7, 0.7 + 2 * math.pi, 4),
    ],
)
def test_arcs_end_at_their_angles(start: float, end: float, narcs: int) -> None:
    center, r = np.array([0.5, -1.5]), 2.0
    a = NURBS.arc(center, r, start, end)
    assert a.n_control == 2 * narcs + 1
    # A7.1: middle weights cos(dtheta / 2).
    assert np.allclose(a.weights[1::2], math.cos((end - start) / narcs / 2), rtol=0, atol=EPS)
    pts = a(U1000)
    assert radius_error(pts, center, r) <= 2e-15
    x, y = (pts - center).T
    theta = np.unwrap(np.arctan2(y, x))
    theta += round((start - theta[0]) / (2 * math.pi)) * 2 * math.pi
    assert abs(theta[0] - start) < 1e-15
    assert abs(theta[-1] - end) < 1e-14
    assert np.all(np.diff(theta) * np.sign(end - start) > 0)


def test_ellipse_points_are_on_the_ellipse() -> None:
    center, a, b, phi = np.array([1.0, -0.5]), 3.0, 1.25, 0.4
    major = a * np.array([math.cos(phi), math.sin(phi)])
    e = NURBS.ellipse(center, major, b)
    x, y = (e(U1000) - center).T
    s, t = x * math.cos(phi) + y * math.sin(phi), -x * math.sin(phi) + y * math.cos(phi)
    assert np.max(np.abs((s / a) ** 2 + (t / b) ** 2 - 1)) <= 2e-15
    # C(1/4) = center + B, B the major axis turned by +90 degrees and scaled to b.
    np.testing.assert_allclose(
        e(0.25), center + b * np.array([-math.sin(phi), math.cos(phi)]), rtol=0, atol=1e-15
    )
    # The same ellipse from the minor axis vector.
    e2 = NURBS.ellipse(center, major, b * np.array([-math.sin(phi), math.cos(phi)]))
    np.testing.assert_allclose(e2(U1000), e(U1000), rtol=0, atol=1e-15)


def test_circle_and_ellipse_in_3d() -> None:
    center, r = np.array([1.0, 2.0, 3.0]), 1.5
    c = NURBS.circle(center, r, plane=([1, 1, 0], [0, 0, 2]))
    assert c.dim == 3
    pts = c(U1000)
    assert radius_error(pts, center, r) <= 2e-15
    normal = np.array([1, -1, 0]) / math.sqrt(2)
    assert np.max(np.abs((pts - center) @ normal)) <= 1e-15
    # Without a plane: the plane of the first two axes.
    flat = NURBS.circle(center, r)
    assert np.max(np.abs(flat(U1000)[:, 2] - 3.0)) <= 2 * EPS * 3
    # An ellipse from perpendicular semi-axis vectors.
    e = NURBS.ellipse(center, [2, 0, 0], [0, 1, 1])
    d = e(U1000) - center
    assert np.max(np.abs((d[:, 0] / 2) ** 2 + (d[:, 1] ** 2 + d[:, 2] ** 2) / 2 - 1)) <= 4e-15
    with pytest.raises(ParameterError, match="must be perpendicular"):
        NURBS.circle(center, r, plane=([1, 0, 0], [1, 1, 0]))
    with pytest.raises(ShapeError, match="scalar minor radius"):
        NURBS.ellipse(center, [2, 0, 0], 1.0)


@pytest.mark.parametrize(
    ("call", "pattern"),
    [
        (lambda: NURBS.circle([0, 0], 0), r"^radius must be positive and finite, got radius = 0$"),
        (
            lambda: NURBS.circle([0, 0], -1),
            r"^radius must be positive and finite, got radius = -1$",
        ),
        (lambda: NURBS.arc([0, 0], 1, 1, 1), r"^end must differ from start"),
        (lambda: NURBS.arc([0, 0], 1, 0, 7), r"sweep 7\)$"),
        (lambda: NURBS.circle([0], 1), r"^center must have dimension at least 2"),
        (lambda: NURBS.ellipse([0, 0], [0, 0], 1), r"^\|major_axis\| must be positive"),
    ],
)
def test_conic_errors(call: object, pattern: str) -> None:
    with pytest.raises(CurveError, match=pattern):
        call()  # type: ignore[operator]


# --- derivatives --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("curve", "center"),
    [
        (NURBS.circle([0.5, -0.25], 2), [0.5, -0.25]),
        (NURBS.arc([0, 0], 1, 0.2, 3.9), [0.0, 0.0]),
    ],
)
def test_circle_tangent_is_perpendicular_to_the_radius(curve: NURBS, center: list[float]) -> None:
    p, d1, d2 = curve.derivatives(U1000, 2)
    rad = p - center
    speed2 = np.sum(d1 * d1, axis=1)
    r = np.linalg.norm(rad, axis=1)
    assert np.all(np.abs(np.sum(rad * d1, axis=1)) <= 1e-14 * r * np.sqrt(speed2))
    # Differentiate (C - O) . C' = 0: (C - O) . C'' = -|C'|^2.
    assert np.all(np.abs(np.sum(rad * d2, axis=1) + speed2) <= 1e-13 * speed2)


def test_derivatives_match_finite_differences() -> None:
    c, h = cubic(), 1e-4
    u = np.array([0.1, 0.75, 1.3, 2.2, 2.9])
    order = 4  # above the degree: a rational curve's derivatives do not vanish there
    d = c.derivatives(u, order)
    assert d.shape == (order + 1, 5, 2)
    fd = (c.derivatives(u + h, order - 1) - c.derivatives(u - h, order - 1)) / (2 * h)
    np.testing.assert_allclose(d[1:], fd, rtol=1e-5, atol=1e-5)
    np.testing.assert_array_equal(d[0], c(u))
    assert np.max(np.abs(d[4])) > 1  # not zero above the degree
    assert c.derivatives(0.5, 2).shape == (3, 2)
    # c(u, nu) is the nu-th of them (the finite differences above vouch for it), and
    # out= receives the same values.
    for nu in range(order + 1):
        np.testing.assert_array_equal(c(u, nu), d[nu])
        buffer = np.full((5, 2), np.nan)
        assert c(u, nu, out=buffer) is buffer
        np.testing.assert_array_equal(buffer, d[nu])
    assert c(0.5, 1).shape == (2,)
    every = np.full((order + 1, 5, 2), np.nan)
    assert c.derivatives(u, order, out=every) is every
    np.testing.assert_array_equal(every, d)
    # A large batch is filled in place (by the power form, another rounding): the values
    # of a small one.
    many = np.linspace(0.0, 3.0, 5001)
    np.testing.assert_allclose(c(many)[::1000], c(many[::1000]), rtol=0, atol=1e-13)
    big, small = c.derivatives(many, 2)[:, ::1000], c.derivatives(many[::1000], 2)
    np.testing.assert_allclose(big, small, rtol=1e-13, atol=1e-12)


def test_equal_weights_are_the_bspline() -> None:
    b = BSpline.clamped([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]], 3)
    u = np.linspace(0, 2, 501)
    for w in (1.0, 2.5):
        n = NURBS.from_bspline(b, [w] * 5)
        assert not n.is_rational
        np.testing.assert_allclose(n(u), b(u), rtol=0, atol=4 * EPS * 4)
        np.testing.assert_allclose(n.derivatives(u, 2), b.derivatives(u, 2), rtol=0, atol=1e-13)
        assert n.to_bspline() == b
    # The homogeneous curve of weights 1 is the B-spline with a coordinate of ones.
    h = NURBS.from_bspline(b).homogeneous
    assert h.dim == 3 and np.all(h.control_points[:, 2] == 1)
    with pytest.raises(WeightError, match=r"weights\[1\] = 1\.5 != weights\[0\] = 0\.5"):
        closed().to_bspline()


# --- the toolbox ------------------------------------------------------------------------


CURVES = [cubic(), closed(), NURBS.circle([0.5, 1.0], 2.0)]
IDS = ["cubic", "closed", "circle"]


@pytest.mark.parametrize("c", CURVES, ids=IDS)
def test_insert_refine_elevate_keep_the_curve(c: NURBS) -> None:
    a, b = c.domain
    u, x = dense(c), a + (b - a) * np.arange(1, 12) / 12.7
    ins = c.insert_knot(a + 0.37 * (b - a), 2)
    assert ins.n_control == c.n_control + 2 and ins.periodic == c.periodic
    np.testing.assert_allclose(ins(u), c(u), rtol=0, atol=1e-13)
    np.testing.assert_allclose(c.refine(x)(u), c(u), rtol=0, atol=1e-13)
    e = c.elevate(2)
    assert e.degree == c.degree + 2
    np.testing.assert_allclose(e(u), c(u), rtol=0, atol=1e-13)


@pytest.mark.parametrize("c", CURVES, ids=IDS)
def test_decomposition_keeps_the_curve(c: NURBS) -> None:
    segs = c.to_beziers()
    bp = c.breakpoints
    assert len(segs) == len(bp) - 1
    t = np.linspace(0, 1, 101)
    for s, lo, hi in zip(segs, bp[:-1], bp[1:]):
        assert s.degree == c.degree and s.n_control == c.degree + 1
        np.testing.assert_allclose(s(t), c(lo + t * (hi - lo)), rtol=0, atol=1e-13)
    back = NURBS.from_beziers(segs, bp)
    np.testing.assert_allclose(back(dense(c)), c(dense(c)), rtol=0, atol=1e-13)


@pytest.mark.parametrize("c", CURVES, ids=IDS)
def test_split_subcurve_join_reverse_reparametrize(c: NURBS) -> None:
    a, b = c.domain
    m = a + 0.37 * (b - a)
    left, right = c.split(m)
    assert left.domain == (a, m) and right.domain == (m, b)
    for piece in (left, right):
        u = dense(piece, 301)
        np.testing.assert_allclose(piece(u), c(u), rtol=0, atol=1e-13)
    joined = left.join(right)
    np.testing.assert_allclose(joined(dense(c)), c(dense(c)), rtol=0, atol=1e-13)
    sub = c.subcurve(a + 0.2 * (b - a), a + 0.9 * (b - a))
    np.testing.assert_allclose(sub(dense(sub)), c(dense(sub)), rtol=0, atol=1e-13)
    u = dense(c)
    rev = c.reversed()
    np.testing.assert_allclose(rev(a + b - u), c(u), rtol=0, atol=1e-13)
    np.testing.assert_allclose(rev.reversed()(u), c(u), rtol=0, atol=1e-13)
    re = c.reparametrize(-1, 1)
    assert re.domain == (-1.0, 1.0)
    np.testing.assert_allclose(re(np.linspace(-1, 1, 1001)), c(u), rtol=0, atol=1e-13)
    assert c.to_clamped().periodic is False


@pytest.mark.parametrize("c", CURVES[:2], ids=IDS[:2])
def test_removal_after_insertion_restores(c: NURBS) -> None:
    a, b = c.domain
    u = a + 0.61 * (b - a)
    back = c.insert_knot(u, 2).remove_knot(u, 2)
    assert back.n_control == c.n_control
    np.testing.assert_allclose(back.knots, c.knots, rtol=0, atol=1e-14)
    np.testing.assert_allclose(back.control_points, c.control_points, rtol=0, atol=1e-13)
    np.testing.assert_allclose(back.weights, c.weights, rtol=0, atol=1e-13)


def test_removal_reports_its_bound() -> None:
    c = cubic()
    ins = c.insert_knot(1.5)
    pts = ins.control_points.copy()
    pts[5, 0] += 1e-3
    nudged = NURBS(ins.knots, pts, 3, weights=ins.weights)
    curve, removed, bound = nudged.remove_knot(1.5, tol=0.1, full_output=True)
    u = dense(c, 4001)
    dev = np.max(np.abs(curve(u) - nudged(u)))
    assert removed == 1 and 0 < dev <= bound <= 0.1
    with pytest.raises(KnotError, match=r"can be removed only 0 of 1 time\(s\)"):
        nudged.remove_knot(1.5, tol=dev / 10)
    s, n, bound = c.refine([0.25, 1.5, 2.5]).simplify(1e-10, full_output=True)
    assert n == 3 and bound <= 1e-10
    np.testing.assert_allclose(s(u), c(u), rtol=0, atol=1e-12)


def test_transform_moves_points_keeps_weights() -> None:
    c = cubic()
    m, off = np.array([[0, -2], [1, 0.5], [1, 1]]), np.array([1, 2, 3])
    t = c.transform(m, off)
    assert t.dim == 3 and np.array_equal(t.weights, c.weights)
    u = dense(c)
    np.testing.assert_allclose(t(u), c(u) @ m.T + off, rtol=0, atol=1e-13)
    # A circle under a similarity is a circle.
    rot = np.array([[0.6, -0.8], [0.8, 0.6]])
    moved = NURBS.circle([0, 0], 1).transform(2 * rot, [3, 4])
    assert radius_error(moved(U1000), np.array([3.0, 4.0]), 2.0) <= 4e-15
    with pytest.raises(ShapeError, match=r"matrix must have shape \(out_dim, 2\)"):
        c.transform(np.eye(3))


def test_operation_errors_are_typed() -> None:
    c = cubic()
    with pytest.raises(KnotError, match="at most degree = 3"):
        c.insert_knot(1.0, 2)
    with pytest.raises(DomainError):
        c.insert_knot(3.5)
    with pytest.raises(KnotError, match="must be a knot to be removed"):
        c.remove_knot(0.3)
    with pytest.raises(CurveError, match="must start where this curve ends"):
        c.join(c)
    with pytest.raises(DomainError):
        c(3.5)
    with pytest.raises(TypeError):
        c.join(BSpline.clamped([[7, 1], [8, 0]], 1))  # type: ignore[arg-type]


def test_extrapolation_refuses_a_vanishing_denominator() -> None:
    # w(u) = (1-u)^2 + 20 u (1-u) + u^2: w(1.02) = 0.6328 > 0, w(-1) = -35.
    c = NURBS([0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], 2, weights=[1, 10, 1])
    assert c(1.02, extrapolate=True).shape == (2,)
    with pytest.raises(DomainError, match="positive weight"):
        c(-1.0, extrapolate=True)


# --- value semantics ----------------------------------------------------------------------


def test_value_semantics() -> None:
    c = NURBS.circle([0, 0], 1)
    assert repr(c) == "<NURBS degree=2 dim=2 n_control=9 domain=[0, 1]>"
    assert repr(closed()) == "<NURBS degree=3 dim=2 n_control=8 domain=[0, 5] periodic>"
    assert c == NURBS.circle([0, 0], 1) and hash(c) == hash(NURBS.circle([0, 0], 1))
    assert c != NURBS.circle([0, 0], 2) and c != c.to_beziers()[0]
    for curve in (c, closed(), cubic()):
        back = pickle.loads(pickle.dumps(curve))
        assert back == curve
        np.testing.assert_array_equal(back(dense(curve)), curve(dense(curve)))
    with pytest.raises(ValueError, match="read-only"):
        c.weights[0] = 2.0
    with pytest.raises(ValueError, match="read-only"):
        c.control_points[0, 0] = 2.0
    with pytest.raises(AttributeError):
        c.foo = 1  # type: ignore[attr-defined]
    svg = ET.fromstring(c._repr_svg_())
    assert svg.tag.endswith("svg")
    # Shapes: scalar u -> (dim,), (m,) -> (m, dim), (2, 3) -> (2, 3, dim).
    assert c(0.5).shape == (2,) and c(U1000).shape == (1000, 2)
    assert c(np.zeros((2, 3))).shape == (2, 3, 2)
    # A scalar rational function.
    s = NURBS([0, 0, 1, 1], [0.0, 1.0], 1, weights=[1, 3])
    assert s(0.5).shape == () and abs(float(s(0.5)) - 0.75) < 1e-16
    assert s.control_points.shape == (2,)


# --- weight errors --------------------------------------------------------------------------


KN, PTS = [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]]


@pytest.mark.parametrize(
    ("weights", "pattern"),
    [
        ([1, 0, 1], r"^weights must be positive: weights\[1\] = 0 "),
        ([1, 1, -2.5], r"^weights must be positive: weights\[2\] = -2\.5 "),
        ([math.nan, 1, 1], r"^weights must be finite: weights\[0\] = NaN$"),
        ([1, math.inf, 1], r"^weights must be finite: weights\[1\] = inf$"),
        ([1, 1], r"^weights must hold one weight per control point: n_control = 3, got 2 "),
        ([[1, 1, 1]], r"^weights must be one-dimensional, got an array of shape \(1, 3\)$"),
        (["a", "b", "c"], r"^weights must hold real numbers"),
    ],
)
def test_weight_errors_name_the_weight(weights: object, pattern: str) -> None:
    with pytest.raises(WeightError, match=pattern):
        NURBS(KN, PTS, 2, weights=weights)  # type: ignore[arg-type]


def test_other_construction_errors() -> None:
    with pytest.raises(WeightError, match=r"weights\[1\] = -1"):
        NURBS.from_bspline(BSpline.clamped(PTS, 2), [1, -1, 1])
    with pytest.raises(KnotError, match=r"weights\[1\] must equal weights\[4\]"):
        NURBS(
            [-2, -1, 0, 1, 2, 3, 4, 5],
            [[2, 0], [0, 0], [1, 0], [2, 0], [0, 0]],
            2,
            weights=[1, 2, 3, 1, 3],
            periodic=True,
        )
    with pytest.raises(KnotError, match="knots must number"):
        NURBS([0, 0, 1, 1], PTS, 2, weights=[1, 1, 1])


def test_the_old_call_form_weights_before_degree_still_builds_the_same_curve() -> None:
    new = NURBS(KN, PTS, 2, weights=[1, 2, 1])
    assert NURBS(KN, PTS, [1, 2, 1], 2) == new  # type: ignore[arg-type]
    assert NURBS.closed(PTS, [1, 2, 1], 2) == NURBS.closed(PTS, 2, weights=[1, 2, 1])  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="weights once, by name"):
        NURBS(KN, PTS, [1, 2, 1], 2, weights=[1, 2, 1])  # type: ignore[arg-type]


def test_weights_left_out_are_all_one() -> None:
    c = NURBS(KN, PTS, 2)
    assert c.weights.tolist() == [1.0, 1.0, 1.0]
    # Equal to the B-spline up to the rounding of the division by sum N_i w_i = 1 (ulps).
    np.testing.assert_allclose(c([0.2, 0.7]), BSpline(KN, PTS, 2)([0.2, 0.7]), rtol=1e-15)


def test_doctests() -> None:
    result = doctest.testmod(knotwork.curves.nurbs, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 30
