"""knotwork.plot: every figure of the notes, drawn on Agg, checked by its artists' data."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Iterator
from typing import Any, Callable

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import knotwork as kw

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from knotwork import plot  # noqa: E402

EIGHT = [[0, 0], [1, 2], [2, 2], [3, 0], [4, 1], [5, 3], [6, 0], [7, 1]]
CUBIC = [[0, 0], [1, 2], [3, 2], [4, 0]]
ZIGZAG = [[0, 0], [1, 3], [2, 0], [3, 3], [4, 0], [5, 3], [6, 0], [7, 3], [8, 0], [9, 3]]


@pytest.fixture(autouse=True)
def _close_figures() -> Iterator[None]:
    yield
    plt.close("all")


def lines(ax: Any, prefix: str) -> list[Any]:
    return [line for line in ax.lines if (line.get_gid() or "").startswith(prefix)]


def one(ax: Any, gid: str) -> Any:
    found = [line for line in ax.lines if line.get_gid() == gid]
    assert len(found) == 1, [line.get_gid() for line in ax.lines]
    return found[0]


def test_importing_knotwork_does_not_import_matplotlib() -> None:
    code = (
        "import sys, knotwork, knotwork.plot, knotwork.notes.check; "
        "sys.exit('matplotlib' in sys.modules)"
    )
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0


# ----------------------------------------------------------------- de Casteljau


def test_de_casteljau_draws_every_level_at_one_u() -> None:
    curve = kw.Bezier(CUBIC)
    ax = plot.de_casteljau(curve, us=[0.5])
    levels = lines(ax, "de-casteljau-level")
    assert [line.get_gid() for line in levels] == [f"de-casteljau-level-{k}" for k in (1, 2, 3)]
    assert [len(line.get_xdata()) for line in levels] == [3, 2, 1]  # the last is P(u)
    assert levels[-1].get_xydata()[0] == pytest.approx(curve(0.5))
    expected = curve.de_casteljau(0.5)
    for k, line in enumerate(levels, start=1):
        assert line.get_xydata() == pytest.approx(expected[k])
    one(ax, "control-polygon")
    one(ax, "curve")


def test_de_casteljau_at_the_notes_three_parameters() -> None:
    curve = kw.Bezier(CUBIC)
    ax = plot.de_casteljau(curve)
    assert len(lines(ax, "de-casteljau-level")) == 3 * 3
    points = [line.get_xydata()[0] for line in lines(ax, "de-casteljau-level-3")]
    assert np.array(points) == pytest.approx(curve([0.25, 0.5, 0.75]))


def test_de_casteljau_of_a_bspline_is_de_boor() -> None:
    curve = kw.BSpline.clamped(EIGHT, 3)
    ax = plot.de_casteljau(curve, us=[2.5])
    levels = lines(ax, "de-boor-level")
    assert [len(line.get_xdata()) for line in levels] == [4, 3, 2, 1]
    assert levels[0].get_xydata() == pytest.approx(np.array(EIGHT[2:6], dtype=float))
    assert levels[-1].get_xydata()[0] == pytest.approx(curve(2.5))


# ----------------------------------------------------------------- Bezier and hull


def test_bezier_hull_is_the_convex_hull() -> None:
    pts = np.array([[0, 0], [0, 3], [1, 4], [2, 4], [3, 3], [3, 1], [4, 0], [8, 4]], float)
    ax = plot.bezier(kw.Bezier(pts))
    (patch,) = ax.patches
    assert patch.get_gid() == "convex-hull"
    drawn = {tuple(p) for p in patch.get_xy()}
    assert drawn == {tuple(p) for p in pts[ConvexHull(pts).vertices]}
    line = one(ax, "curve").get_xydata()
    assert line[0] == pytest.approx(pts[0]) and line[-1] == pytest.approx(pts[-1])
    assert ax.get_aspect() == 1.0


def test_bezier_without_hull() -> None:
    ax = plot.bezier(kw.Bezier(CUBIC), hull=False)
    assert len(ax.patches) == 0


# ----------------------------------------------------------------- B-spline segments


def test_bspline_segments_and_knot_points() -> None:
    curve = kw.BSpline.clamped(EIGHT, 3)
    ax = plot.bspline(curve)
    segments = lines(ax, "segment")
    assert len(segments) == 5  # the notes: five cubic Bezier segments
    for j, line in zip(range(3, 8), segments):
        xy = line.get_xydata()
        lo, hi = curve.knots[j], curve.knots[j + 1]
        assert xy[0] == pytest.approx(curve(lo)) and xy[-1] == pytest.approx(curve(hi))
    colours = {line.get_color() for line in segments}
    assert len(colours) == 5
    knots = one(ax, "knot-points").get_xydata()
    assert knots == pytest.approx(curve(np.arange(6.0)))


def test_bspline_options() -> None:
    ax = plot.bspline(kw.BSpline.clamped(EIGHT, 3), knot_points=False, segments=False)
    assert lines(ax, "segment") == [] and lines(ax, "knot-points") == []
    one(ax, "curve")


def test_bspline_repeated_knot_has_fewer_segments() -> None:
    curve = kw.BSpline([0, 0, 0, 0, 1, 1, 2, 2, 2, 2], EIGHT[:6], 3)
    ax = plot.bspline(curve)
    assert len(lines(ax, "segment")) == 2
    assert len(one(ax, "knot-points").get_xdata()) == 3


def test_scalar_curve_is_drawn_as_its_graph() -> None:
    curve = kw.BSpline.clamped([0, 1, 4, 2, 3, 1], 3)
    ax = plot.bspline(curve, segments=False)
    xy = one(ax, "curve").get_xydata()
    # The graph's abscissa sum_i g_i N_i(u) (Greville) is u itself, to rounding.
    u = np.linspace(0, 3, len(xy))
    assert xy[:, 0] == pytest.approx(u, abs=1e-12)
    assert xy[:, 1] == pytest.approx(curve(u))
    assert ax.get_xlabel() == "u"


def test_three_d_curve_uses_the_first_two_coordinates() -> None:
    pts = np.random.default_rng(0).normal(size=(6, 3))
    curve = kw.BSpline.clamped(pts, 3)
    ax = plot.bspline(curve, segments=False)
    xy = one(ax, "curve").get_xydata()
    assert xy == pytest.approx(curve(np.linspace(*curve.domain, len(xy)))[:, :2])


# ----------------------------------------------------------------- basis functions


def test_basis_functions_over_the_knot_range() -> None:
    knots = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    ax = plot.basis(knots, 2)
    funcs = lines(ax, "N-")
    assert [line.get_gid() for line in funcs] == [f"N-{i}-2" for i in range(8)]
    u = funcs[0].get_xdata()
    values = np.array([np.nan_to_num(line.get_ydata()) for line in funcs])
    finite = ~np.isnan(u)
    assert u[finite].min() == 0 and u[finite].max() == pytest.approx(5)
    assert values.sum(axis=0)[finite] == pytest.approx(1.0, abs=1e-12)
    assert values.min() >= 0
    # Each function is drawn on its support only, with the core's values.
    for i, line in enumerate(funcs):
        x, y = line.get_xdata(), line.get_ydata()
        shown = ~np.isnan(y)
        assert x[shown].min() >= knots[i] and x[shown].max() <= knots[i + 3]
        assert y[shown] == pytest.approx(kw.basis_function(knots, 2, i, x[shown]))


def test_basis_of_an_unclamped_vector_shades_the_domain() -> None:
    ax = plot.basis(kw.KnotVector.unclamped(4, 3), 3)
    (band,) = [p for p in ax.patches if p.get_gid() == "domain"]
    x0, _, width, _ = band.get_bbox().bounds
    assert (x0, x0 + width) == (3.0, 4.0)
    assert ax.get_xlim() == (0.0, 7.0)


def test_basis_all_degrees_is_the_triangle() -> None:
    knots = [0, 0, 0, 0, 1, 2, 2, 2, 2]
    axes = plot.basis(knots, 3, all_degrees=True)
    assert isinstance(axes, np.ndarray) and axes.shape == (4,)
    assert [len(lines(ax, "N-")) for ax in axes] == [8, 7, 6, 5]
    assert len({id(ax.figure) for ax in axes}) == 1


def test_basis_all_degrees_on_given_axes() -> None:
    _, grid = plt.subplots(3, 1)
    axes = plot.basis([0, 0, 0, 1, 2, 2, 2], 2, ax=grid, all_degrees=True)
    assert list(axes) == list(grid)
    with pytest.raises(ValueError, match="degree \\+ 1 = 3 Axes"):
        plot.basis([0, 0, 0, 1, 2, 2, 2], 2, ax=grid[:2], all_degrees=True)


def test_degree_zero_jumps_are_not_drawn() -> None:
    ax = plot.basis([0, 1, 2, 3], 0)
    for line in lines(ax, "N-"):
        y = line.get_ydata()
        assert set(np.unique(y[~np.isnan(y)])) == {1.0}  # no sample on a vertical jump


# ----------------------------------------------------------------- comparisons


def test_compare_kinds() -> None:
    pts = np.array([[0, 0], [2, 0], [3, 2], [1, 3], [-1, 2]], float)
    ax = plot.compare_kinds(pts, 3)
    clamped = one(ax, "clamped").get_xydata()
    unclamped = one(ax, "unclamped").get_xydata()
    closed = one(ax, "closed").get_xydata()
    assert clamped[0] == pytest.approx(pts[0]) and clamped[-1] == pytest.approx(pts[-1])
    assert np.linalg.norm(unclamped[0] - pts[0]) > 0.1
    assert closed[0] == pytest.approx(closed[-1])
    one(ax, "closing-edge")


def test_compare_degrees_lower_degree_follows_the_polygon() -> None:
    ax = plot.compare_degrees(ZIGZAG)
    pts = np.array(ZIGZAG, float)

    def gap(gid: str) -> float:
        xy = one(ax, gid).get_xydata()
        return float(np.mean([np.min(np.linalg.norm(xy - p, axis=1)) for p in pts[1:-1]]))

    assert gap("degree-3") < gap("degree-5") < gap("degree-7")


# ----------------------------------------------------------------- local modification


@pytest.mark.parametrize("index", range(8))
def test_local_modification_shades_u_i_to_u_i_plus_p_plus_1(index: int) -> None:
    curve = kw.BSpline.clamped(EIGHT, 3)
    knots = [0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5]  # computed here, from the notes' (1.3)
    new = np.array(EIGHT[index], float) + np.array([0.5, 1.5])
    ax = plot.local_modification(curve, index, new)
    lo, hi = knots[index], knots[index + 4]
    affected = one(ax, "affected")
    assert affected.get_label() == f"affected: u in [{lo:g}, {hi:g})"
    moved = np.array(EIGHT, float)
    moved[index] = new
    after_curve = kw.BSpline.clamped(moved, 3)
    xy = affected.get_xydata()
    assert xy[0] == pytest.approx(after_curve(lo)) and xy[-1] == pytest.approx(after_curve(hi))
    # Where the before and after lines differ is exactly the shaded interval.
    before, after = one(ax, "before").get_xydata(), one(ax, "after").get_xydata()
    u = np.linspace(0, 5, len(before))
    differs = np.linalg.norm(before - after, axis=1) > 0
    # [u_i, u_{i+p+1}) half-open, except that the domain's end u = 5 closes the last span.
    outside = (u < lo) | (u > hi) | ((u == hi) & (hi < 5))
    assert not differs[outside].any()
    assert differs[(u > lo) & (u < hi)].all()


def test_local_modification_of_a_closed_curve_wraps() -> None:
    curve = kw.BSpline.closed(EIGHT[:6], 3)
    ax = plot.local_modification(curve, 4, [4.5, -1])
    assert one(ax, "affected").get_label() == "affected: u in [4, 8) (mod 6)"
    after = one(ax, "after").get_xydata()
    assert after[0] == pytest.approx(after[-1])  # still closed


def test_local_modification_of_a_bezier_is_global() -> None:
    ax = plot.local_modification(kw.Bezier(CUBIC), 1, [1, 3])
    assert one(ax, "affected").get_label() == "affected: u in [0, 1)"
    with pytest.raises(IndexError):
        plot.local_modification(kw.Bezier(CUBIC), 4, [1, 3])


# ----------------------------------------------------------------- span hull


@pytest.mark.parametrize("u", [0.0, 0.5, 2.5, 4.99, 5.0])
def test_span_hull(u: float) -> None:
    curve = kw.BSpline.clamped(EIGHT, 3)
    knots = curve.knots
    j = min(int(np.searchsorted(knots, u, side="right")) - 1, 7)  # the last span is closed
    ax = plot.span_hull(curve, u)
    (hull,) = [p for p in ax.patches if p.get_gid() == "span-hull"]
    local = np.array(EIGHT[j - 3 : j + 1], float)
    assert {tuple(p) for p in hull.get_xy()} == {
        tuple(p) for p in local[ConvexHull(local).vertices]
    }
    piece = one(ax, "span-piece").get_xydata()
    assert piece[0] == pytest.approx(curve(knots[j])) and piece[-1] == pytest.approx(
        curve(knots[j + 1])
    )
    assert one(ax, "point").get_xydata()[0] == pytest.approx(curve(u))
    assert one(ax, "span-points").get_xydata() == pytest.approx(local)


# ----------------------------------------------------------------- ax= in, ax out


CALLS: dict[str, Callable[[Any], Any]] = {
    "de_casteljau": lambda ax: plot.de_casteljau(kw.Bezier(CUBIC), ax=ax),
    "bezier": lambda ax: plot.bezier(kw.Bezier(CUBIC), ax=ax),
    "bspline": lambda ax: plot.bspline(kw.BSpline.clamped(EIGHT, 3), ax=ax),
    "basis": lambda ax: plot.basis([0, 0, 1, 2, 3, 3], 1, ax=ax),
    "compare_kinds": lambda ax: plot.compare_kinds(EIGHT[:5], 3, ax=ax),
    "compare_degrees": lambda ax: plot.compare_degrees(EIGHT, (2, 3), ax=ax),
    "local_modification": lambda ax: plot.local_modification(
        kw.BSpline.clamped(EIGHT, 3), 2, [2, 3], ax=ax
    ),
    "span_hull": lambda ax: plot.span_hull(kw.BSpline.clamped(EIGHT, 3), 1.5, ax=ax),
}


@pytest.mark.parametrize("name", list(CALLS))
def test_every_function_draws_on_the_given_axes(name: str) -> None:
    from matplotlib.axes import Axes

    fig, given = plt.subplots()
    assert CALLS[name](given) is given
    assert given.lines
    fig.canvas.draw()  # renders without error
    made = CALLS[name](None)
    assert isinstance(made, Axes) and made is not given


def test_errors_name_the_argument() -> None:
    with pytest.raises(TypeError, match="Bezier or a BSpline"):
        plot.bezier(CUBIC)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="new_point must have 2"):
        plot.local_modification(kw.Bezier(CUBIC), 1, [1, 2, 3])
    with pytest.raises(ValueError, match="planar"):
        plot.compare_degrees([0, 1, 2, 3, 4], (2,))


# --- NURBS curves: the same figures, the rational construction in homogeneous form ---

CIRCLE = kw.NURBS.circle([0, 0], 1)


def test_nurbs_circle_is_drawn_as_four_segments_of_the_unit_circle() -> None:
    ax = plot.bspline(CIRCLE)
    segments = lines(ax, "segment")
    assert len(segments) == 4  # the 9-point circle: four rational quadratic spans
    for line in segments:
        r = np.hypot(*np.asarray(line.get_xydata()).T)
        np.testing.assert_allclose(r, 1.0, rtol=0, atol=1e-15)
    assert "NURBS curve of degree 2" in ax.get_title()


def test_nurbs_de_boor_levels_end_at_the_point_and_stay_on_the_segments() -> None:
    quarter = kw.NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, 0.5**0.5, 1])
    ax = plot.de_casteljau(quarter, us=[0.5])
    levels = {line.get_gid(): np.asarray(line.get_xydata()) for line in lines(ax, "de-boor")}
    # u = 1/2 of the quarter circle is the point at 45 degrees.
    np.testing.assert_allclose(levels["de-boor-level-2"], [[0.5**0.5, 0.5**0.5]], atol=1e-15)
    # Level 1 of the rational construction: the projected homogeneous midpoints
    # (1, 0)-(1, 1) and (1, 1)-(0, 1) with weights (1 + w) / 2 each: (1, t) and (t, 1).
    t = (0.5**0.5) / (1 + 0.5**0.5)
    np.testing.assert_allclose(levels["de-boor-level-1"], [[1, t], [t, 1]], atol=1e-15)


def test_nurbs_span_hull_and_local_modification() -> None:
    ax = plot.span_hull(CIRCLE, 0.3)
    hull = np.asarray(ax.patches[0].get_xy())[:-1]
    assert {tuple(p) for p in hull.round(12)} == {(0.0, 1.0), (-1.0, 1.0), (-1.0, 0.0)}
    # Moving P_4 changes the curve on [u_4, u_{4+p+1}) = [u_4, u_7) = [1/4, 3/4).
    moved = plot.local_modification(CIRCLE, 4, [-2.0, 0.0])
    assert one(moved, "affected").get_label() == "affected: u in [0.25, 0.75)"


def test_a_scalar_nurbs_curve_has_no_graph() -> None:
    with pytest.raises(kw.ShapeError, match="no graph in its control points"):
        plot.bspline(kw.NURBS([0, 0, 1, 1], [0.0, 1.0], 1, weights=[1, 2]))
