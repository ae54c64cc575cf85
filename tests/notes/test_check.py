"""knotwork.notes.check: the notes' properties measured on curves.

Every valid curve of the notes must pass every applicable item; curves that break a
property on purpose (subclasses whose evaluation or derivatives are wrong) must fail
exactly the items that measure it. Expected intervals and continuity orders are
computed here from the knots, independently of the module under test.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from numpy.typing import ArrayLike
from scipy.spatial import ConvexHull

import knotwork as kw
from knotwork.notes.check import (
    BASIS_ATOL,
    CheckItem,
    Report,
    check,
    convex_hull_2d,
    crossings,
    hull_distance_2d,
)

EIGHT = [[0, 0], [1, 2], [2, 2], [3, 0], [4, 1], [5, 3], [6, 0], [7, 1]]
ZIGZAG = [[0, 0], [1, 2], [2, 0], [3, 2], [4, 0], [5, 2]]
NECK = [[0, 0], [0, 3], [1, 4], [2, 4], [3, 3], [3, 1], [4, 0], [5, 0], [6, 1], [6, 3]]
NECK += [[7, 4], [8, 4]]  # twelve points: the notes' degree 11 curve


def notes_curves() -> dict[str, Any]:
    """The curves of the notes' exercises and figures (with the errata corrected)."""
    return {
        "degree 2, 3 points (0,0,0,1,1,1)": kw.BSpline(
            [0, 0, 0, 1, 1, 1], [[0, 0], [1, 2], [3, 0]], 2
        ),
        "degree 1, 4 points (0,0,1,2,3,3)": kw.BSpline(
            [0, 0, 1, 2, 3, 3], [[0, 0], [1, 1], [2, 0], [3, 1]], 1
        ),
        "degree 3, 5 points (0,0,0,0,1,2,2,2,2)": kw.BSpline(
            [0, 0, 0, 0, 1, 2, 2, 2, 2], [[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]], 3
        ),
        "degree 1, 5 points (0,0,1,2,3,4,4)": kw.BSpline(
            [0, 0, 1, 2, 3, 4, 4], [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], 1
        ),
        "periodic cubic, 4 points (0..7)": kw.BSpline(
            [0, 1, 2, 3, 4, 5, 6, 7], [[0, 0], [1, 0], [1, 1], [0, 1]], 3
        ),
        "degree 3, 8 points: five segments": kw.BSpline.clamped(EIGHT, 3),
        "unclamped degree 3, 8 points": kw.BSpline.unclamped(EIGHT, 3),
        "closed degree 3, 5 points": kw.BSpline.closed(EIGHT[:5], 3),
        "closed degree 2, square": kw.BSpline.closed([[0, 0], [1, 0], [1, 1], [0, 1]], 2),
        "Bezier degree 3": kw.Bezier([[0, 0], [1, 2], [3, 2], [4, 0]]),
        "Bezier degree 11 (the neck)": kw.Bezier(NECK),
        "degree 5 and 7 on 8 points": kw.BSpline.clamped(EIGHT, 5),
        "degree 7 on 8 points (a Bezier curve)": kw.BSpline.clamped(EIGHT, 7),
        "scalar clamped cubic": kw.BSpline.clamped([0, 1, 4, 2, 3], 3),
        "3-D quartic": kw.BSpline.clamped(
            np.random.default_rng(3).normal(size=(9, 3)), 4, domain=(0, 1)
        ),
        "non-uniform, repeated knots": kw.BSpline(
            [0, 0, 0, 0, 0.3, 0.3, 1.7, 2, 2, 2, 4, 4, 4, 4],
            np.random.default_rng(4).normal(size=(10, 2)),
            3,
        ),
    }


@pytest.mark.parametrize("name", list(notes_curves()))
def test_every_item_passes_on_the_notes_curves(name: str) -> None:
    curve = notes_curves()[name]
    report = check(curve)
    assert report.passed, report.to_text()
    assert report.failures == ()
    assert all(isinstance(item, CheckItem) for item in report.items)


# ----------------------------------------------------------------- geometry helpers


def test_convex_hull_matches_scipy() -> None:
    rng = np.random.default_rng(0)
    for n in (3, 5, 20, 200):
        pts = rng.normal(size=(n, 2))
        ours = convex_hull_2d(pts)
        theirs = pts[ConvexHull(pts).vertices]
        assert {tuple(p) for p in ours} == {tuple(p) for p in theirs}
        # counter-clockwise: positive signed area
        x, y = ours[:, 0], ours[:, 1]
        assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) > 0


def test_convex_hull_degenerate() -> None:
    assert convex_hull_2d([[1, 1], [1, 1]]).tolist() == [[1.0, 1.0]]
    assert convex_hull_2d([[0, 0], [1, 1], [2, 2], [0.5, 0.5]]).tolist() == [
        [0.0, 0.0],
        [2.0, 2.0],
    ]


def test_hull_distance() -> None:
    square = convex_hull_2d([[0, 0], [2, 0], [2, 2], [0, 2]])
    got = hull_distance_2d(square, [[1, 1], [3, 1], [3, 3], [2, 2], [-1, 1]])
    assert got == pytest.approx([0, 1, np.sqrt(2), 0, 1])
    segment = convex_hull_2d([[0, 0], [2, 0]])
    assert hull_distance_2d(segment, [[1, 0], [1, 1], [3, 0]]) == pytest.approx([0, 1, 1])


def test_crossings_of_a_hand_made_polygon() -> None:
    zigzag = np.array(ZIGZAG, dtype=float)
    # The line y = 1 cuts each of the five edges once.
    assert crossings(zigzag[:, 1] - 1) == 5
    # The line x = 2.5 cuts the polygon once; y = 3 misses it.
    assert crossings(zigzag[:, 0] - 2.5) == 1
    assert crossings(zigzag[:, 1] - 3) == 0
    # A vertex on the line is not a crossing by itself: (+, 0, +) touches only.
    assert crossings([1, 0, 1]) == 0
    assert crossings([1, 0, -1]) == 1
    # Closed: the closing edge (5, 2) -> (0, 0) crosses y = 1 too.
    assert crossings(zigzag[:, 1] - 1, closed=True) == 6


def test_variation_diminishing_on_the_zigzag() -> None:
    curve = kw.BSpline.clamped(ZIGZAG, 3)
    item = check(curve).item("variation diminishing")
    assert item.passed
    n_curve, n_poly = item.details["worst"]
    assert n_curve <= n_poly
    # Independently: the line y = 1 crosses the polygon 5 times, the cubic fewer.
    u = np.linspace(*curve.domain, 2001)
    assert crossings(curve(u)[:, 1] - 1) <= crossings(np.array(ZIGZAG)[:, 1] - 1.0)


# ----------------------------------------------------------------- end points


def test_end_items_not_applicable_to_unclamped_curves() -> None:
    report = check(kw.BSpline.unclamped(EIGHT, 3))
    for name in ("end-point interpolation", "end tangents"):
        item = report.item(name)
        assert item.status == "n/a"
        assert not item.applicable
        assert not item.passed
    assert report.passed  # n/a items neither pass nor fail the report


def test_end_items_not_applicable_to_closed_curves() -> None:
    report = check(kw.BSpline.closed(EIGHT[:5], 3))
    assert report.item("end-point interpolation").status == "n/a"
    assert report.item("end tangents").status == "n/a"


def test_end_tangents_of_non_uniform_clamped_knots() -> None:
    knots = [0, 0, 0, 0, 0.5, 2, 3.5, 4, 4, 4, 4]
    pts = np.array(EIGHT[:7], dtype=float)
    curve = kw.BSpline(knots, pts, 3)
    item = check(curve).item("end tangents")
    assert item.passed and item.measured <= 1e-12
    # Independently: p / (u_{p+1} - u_1) (P_1 - P_0), and at the end with u_{m-1}, u_{m-p-1}.
    start = 3 / (knots[4] - knots[1]) * (pts[1] - pts[0])
    end = 3 / (knots[9] - knots[6]) * (pts[6] - pts[5])
    assert curve.derivatives(0.0, 1)[1] == pytest.approx(start)
    assert curve.derivatives(4.0, 1)[1] == pytest.approx(end)


class HalfTangentBezier(kw.Bezier):
    """A Bezier curve whose hodograph is the notes' erratum: P_1 - P_0, not n (P_1 - P_0)."""

    def derivative(self, order: int = 1) -> kw.Bezier:
        d = super().derivative(order)
        return kw.Bezier(np.asarray(d.control_points) / self.degree)


def test_end_tangent_fails_for_the_erratum() -> None:
    curve = HalfTangentBezier([[0, 0], [1, 2], [3, 2], [4, 0]])
    item = check(curve).item("end tangents")
    assert item.status == "FAIL"
    assert item.measured == pytest.approx(2 / 3)  # |P' - 3 d| / |3 d| with P' = d


def test_end_points_clamped_at_one_end_only() -> None:
    # Clamped at the start (u_1 = u_2 = u_3 = 0), unclamped at the end.
    curve = kw.BSpline([0, 0, 0, 0, 1, 2, 3, 4, 5], EIGHT[:5], 3)
    item = check(curve).item("end-point interpolation")
    assert item.passed and item.applicable
    assert len(item.details["errors"]) == 1


# ----------------------------------------------------------------- basis


def test_partition_of_unity_and_non_negativity_are_measured() -> None:
    report = check(kw.BSpline([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], np.ones((8, 2)), 2))
    unity, nonneg = report.item("partition of unity"), report.item("non-negativity")
    assert unity.passed and 0 <= unity.measured <= BASIS_ATOL
    assert nonneg.passed and nonneg.measured >= -BASIS_ATOL
    assert "incl. every knot" in unity.explanation


# ----------------------------------------------------------------- continuity


def _knots_with(degree: int, r: int) -> list[float]:
    """Clamped knots on [0, 3] with the knot 1 repeated r times and 2 simple."""
    return [0.0] * (degree + 1) + [1.0] * r + [2.0] + [3.0] * (degree + 1)


@pytest.mark.parametrize(("degree", "r"), [(p, r) for p in range(1, 6) for r in range(1, p + 2)])
def test_continuity_order_is_p_minus_r(degree: int, r: int) -> None:
    knots = _knots_with(degree, r)
    n = len(knots) - degree - 1
    pts = np.random.default_rng(10 * degree + r).normal(size=(n, 2))
    report = check(kw.BSpline(knots, pts, degree))
    item = report.item("continuity at u = 1")
    assert item.details["multiplicity"] == r
    assert item.details["continuity"] == degree - r  # generic points: exactly C^(p-r)
    assert item.passed
    simple = report.item("continuity at u = 2")
    assert simple.details["continuity"] == degree - 1


def test_continuity_of_one_polynomial_split_by_a_knot() -> None:
    # A cubic Bezier with the knot 0.5 inserted (Boehm): still one polynomial, C^3+.
    p = np.array([[0, 0], [1, 2], [3, 2], [4, 0]], dtype=float)
    q = np.array([p[0], (p[0] + p[1]) / 2, (p[1] + p[2]) / 2, (p[2] + p[3]) / 2, p[3]])
    curve = kw.BSpline([0, 0, 0, 0, 0.5, 1, 1, 1, 1], q, 3)
    item = check(curve).item("continuity at u = 0.5")
    assert item.details["continuity"] == 3
    assert item.measured == "C^3+"
    assert item.passed


class KinkedSpline(kw.BSpline):
    """A B-spline whose derivatives jump at u = 2 although the knot is simple."""

    def derivatives(self, u: ArrayLike, order: int, *, extrapolate: bool = False) -> Any:
        out = np.array(super().derivatives(u, order, extrapolate=extrapolate))
        if order >= 2 and np.all(np.asarray(u) >= 2):
            out[2] += 5.0
        return out


def test_continuity_fails_on_a_hidden_kink() -> None:
    curve = KinkedSpline(kw.KnotVector.clamped(8, 3), EIGHT, 3)
    report = check(curve)
    item = report.item("continuity at u = 2")
    assert item.status == "FAIL"
    assert item.details["continuity"] == 1 and item.details["expected"] == 2
    assert report.item("continuity at u = 1").passed
    assert not report.passed


def test_continuity_at_the_seam_of_a_closed_curve() -> None:
    report = check(kw.BSpline.closed(EIGHT[:6], 3))
    seam = report.select("continuity at the seam")
    assert len(seam) == 1 and seam[0].details["continuity"] == 2


def test_bezier_has_no_interior_knot() -> None:
    item = check(kw.Bezier(EIGHT)).item("continuity")
    assert item.status == "n/a"


# ----------------------------------------------------------------- local support


@pytest.mark.parametrize(
    ("knots", "degree"),
    [
        (kw.KnotVector.clamped(8, 3).values.tolist(), 3),
        (kw.KnotVector.unclamped(8, 3).values.tolist(), 3),
        ([0, 0, 0, 0.5, 0.5, 2, 2.5, 4, 4, 4], 2),
        ([0, 0, 1, 2, 3, 4, 4], 1),
        ([0, 1, 2, 3, 4, 5, 6, 7], 0),
    ],
)
def test_local_support_interval_is_u_i_to_u_i_plus_p_plus_1(
    knots: list[float], degree: int
) -> None:
    n = len(knots) - degree - 1
    pts = np.random.default_rng(n).normal(size=(n, 2))
    report = check(kw.BSpline(knots, pts, degree))
    a, b = knots[degree], knots[n]
    for i in range(n):
        item = report.item(f"local support of P_{i}")
        expected = (max(knots[i], a), min(knots[i + degree + 1], b))
        assert item.passed, item
        assert item.details["interval"] == expected


def test_local_support_of_a_closed_curve_wraps() -> None:
    n, degree = 6, 3
    report = check(kw.BSpline.closed(EIGHT[:n], degree))
    for j in range(n):
        lo, hi = j, j + degree + 1  # [j, j + k) on the domain [0, n], mod n
        expected = [(lo, hi)] if hi <= n else [(0, hi - n), (lo, n)]
        item = report.item(f"local support of P_{j}")
        assert item.passed
        assert [tuple(iv) for iv in item.details["intervals"]] == [
            (float(x), float(y)) for x, y in expected
        ]


def test_bezier_modification_is_global() -> None:
    report = check(kw.Bezier(EIGHT))
    for i in range(8):
        assert report.item(f"local support of P_{i}").details["interval"] == (0.0, 1.0)


class BumpedSpline(kw.BSpline):
    """A B-spline whose evaluation dips by up to 1 on (2.4, 2.6): not a B-spline any more."""

    def __call__(self, u: ArrayLike, *, extrapolate: bool = False) -> Any:
        uu = np.asarray(u, dtype=float)
        out = np.array(super().__call__(u, extrapolate=extrapolate))
        bump = np.where(np.abs(uu - 2.5) < 0.1, 100.0 * (0.01 - (uu - 2.5) ** 2), 0.0)
        out[..., 1] -= bump  # down, out of the hull of P_2..P_5
        return out


def test_a_bump_fails_hull_support_and_affine_items() -> None:
    curve = BumpedSpline(kw.KnotVector.clamped(8, 3), EIGHT, 3)
    report = check(curve)
    failed = {item.name for item in report.failures}
    assert "convex hull of span [2, 3]" in failed
    assert "convex hull of span [1, 2]" not in failed
    # P_0 (support [0, 1)) now seems to move the curve on [2, 3] as well.
    assert "local support of P_0" in failed
    assert "affine invariance" in failed
    assert report.item("end-point interpolation").passed
    assert not report.passed


class WigglySpline(kw.BSpline):
    """A B-spline plus a fast wiggle: it crosses lines more often than its polygon."""

    def __call__(self, u: ArrayLike, *, extrapolate: bool = False) -> Any:
        uu = np.asarray(u, dtype=float)
        out = np.array(super().__call__(u, extrapolate=extrapolate))
        out[..., 1] += 0.3 * np.sin(40 * uu)
        return out


def test_variation_diminishing_fails_on_a_wiggle() -> None:
    item = check(WigglySpline(kw.KnotVector.clamped(8, 3), EIGHT, 3)).item("variation diminishing")
    assert item.status == "FAIL"
    n_curve, n_poly = item.details["worst"]
    assert n_curve > n_poly


# ----------------------------------------------------------------- hull, affine, dims


def test_strong_convex_hull_items_per_span() -> None:
    curve = kw.BSpline.clamped(EIGHT, 3)
    items = check(curve).select("convex hull of span")
    assert [it.details["points"] for it in items] == [(j - 3, j) for j in range(3, 8)]
    assert all(it.passed for it in items)


def test_other_dimensions_use_the_barycentric_argument() -> None:
    curve = kw.BSpline.clamped(np.random.default_rng(1).normal(size=(7, 3)), 3)
    items = check(curve).select("convex hull of span")
    assert items and all(it.passed for it in items)
    assert "weights" in items[0].explanation


def test_affine_invariance_is_measured() -> None:
    item = check(kw.BSpline.clamped(EIGHT, 3)).item("affine invariance")
    assert item.passed and item.measured < 1e-13


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    degree=st.integers(0, 5),
    extra=st.integers(0, 5),
    dim=st.integers(1, 3),
    seed=st.integers(0, 2**32 - 1),
    kind=st.sampled_from(["clamped", "unclamped", "closed"]),
)
def test_random_curves_pass(degree: int, extra: int, dim: int, seed: int, kind: str) -> None:
    pts = np.random.default_rng(seed).normal(size=(degree + 1 + extra, dim))
    curve = getattr(kw.BSpline, kind)(pts, degree)
    report = check(curve, samples_per_span=17)
    assert report.passed, report.to_text()


# ----------------------------------------------------------------- the report


def test_report_renders_as_text_markdown_and_html() -> None:
    report = check(kw.BSpline.unclamped(EIGHT, 3))
    assert isinstance(report, Report)
    text = str(report)
    assert text == report.to_text()
    assert text.splitlines()[0].startswith("<BSpline degree=3")
    for item in report:
        assert item.name in text
    md = report.to_markdown().splitlines()
    assert md[2] == "| status | property | measured | explanation |"
    assert len(md) == 4 + len(report)
    html = report._repr_html_()
    assert html.count("<tr>") == len(report) + 1
    assert "n/a" in html and "pass" in html


def test_report_lookup() -> None:
    report = check(kw.Bezier([[0, 0], [1, 1], [2, 0]]))
    assert len(report.select("local support")) == 3
    with pytest.raises(KeyError, match="no check item named"):
        report.item("nothing")


def test_check_rejects_what_is_not_a_curve() -> None:
    with pytest.raises(TypeError, match="Bezier or a BSpline"):
        check([[0, 0], [1, 1]])  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="samples_per_span"):
        check(kw.Bezier([[0, 0], [1, 1]]), samples_per_span=1)


def test_variation_diminishing_ignores_lines_through_knot_points() -> None:
    # The knot points of a closed quadratic are edge midpoints: a line halfway between
    # two vertices' projections passes through one, where rounding must not count.
    pts = np.random.default_rng(1).normal(size=(3, 2))
    assert check(kw.BSpline.closed(pts, 2)).item("variation diminishing").passed


# --- NURBS curves: the rational basis, the weighted end tangents --------------------

W5 = [1.0, 2.0, 0.5, 3.0, 1.0]


@pytest.mark.parametrize(
    "curve",
    [
        kw.NURBS.circle([0, 0], 1),
        kw.NURBS(kw.KnotVector.clamped(5, 3), EIGHT[:5], 3, weights=W5),
        kw.NURBS.closed(EIGHT[:5], 3, weights=W5),
    ],
    ids=["circle", "clamped-cubic", "closed-cubic"],
)
def test_every_item_passes_on_nurbs_curves(curve: kw.NURBS) -> None:
    report = check(curve)
    assert report.passed, report.to_text()
    assert "R_i" in report.item("partition of unity").explanation


def test_nurbs_end_tangent_is_the_weighted_one() -> None:
    # C'(0) = p / (u_(p+1) - u_1) w_1 / w_0 (P_1 - P_0) (The NURBS Book, eq. 4.9): for
    # the clamped cubic on knots 0,0,0,0,1,2,2,2,2, 3 / 1 * 2 / 1 * (1, 2) = (6, 12).
    curve = kw.NURBS(kw.KnotVector.clamped(5, 3), EIGHT[:5], 3, weights=W5)
    np.testing.assert_allclose(curve(0.0, 1), [6.0, 12.0], rtol=1e-14)
    assert check(curve).item("end tangents").passed


class UnweightedTangents(kw.NURBS):
    """A NURBS curve whose first derivative forgets the weights (the B-spline's)."""

    def derivatives(self, u: ArrayLike, order: int, **kwargs: Any) -> Any:
        plain = kw.BSpline(self.knots, self.control_points, self.degree)
        return plain.derivatives(u, order, **kwargs)


def test_a_nurbs_curve_with_the_polynomial_tangent_fails_the_end_tangent_item() -> None:
    good = kw.NURBS(kw.KnotVector.clamped(5, 3), EIGHT[:5], 3, weights=W5)
    bad = UnweightedTangents._wrap(good._core, False)
    assert not check(bad).item("end tangents").passed


def test_continuity_was_called_order() -> None:
    # The notes' order is degree + 1: the continuity C^k is details["continuity"]; the
    # old key reads the same value, with a DeprecationWarning.
    item = check(kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3)).item(
        "continuity at u = 1"
    )
    assert item.details["continuity"] == 2  # a cubic at a simple knot: C^2
    with pytest.warns(DeprecationWarning, match=r'details\["continuity"\]'):
        assert item.details["order"] == 2
    with pytest.warns(DeprecationWarning):
        assert item.details.get("order") == 2
    with pytest.raises(KeyError):
        item.details["degree"]
    assert item.details.get("degree") is None
