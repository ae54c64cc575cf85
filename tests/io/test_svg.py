"""SVG through svgelements: what knotwork writes is evaluated by svgelements, what
svgelements reads is compared with its own segments (and the W3C's arc conversion)."""

from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import knotwork as kw
from knotwork.io import SkippedContentWarning
from knotwork.io.svg import cubic_pieces, path_data

se = pytest.importorskip("svgelements")

HEAD = '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100" viewBox="0 0 100 100">'


def svg_file(tmp_path: Path, body: str, head: str = HEAD) -> Path:
    path = tmp_path / "in.svg"
    path.write_text(f"{head}{body}</svg>")
    return path


def drawn_segments(path: Path) -> list[Any]:
    """svgelements' own segments of every path and shape, transforms applied, in the
    root's user coordinates (svgelements' viewBox-to-viewport map undone, by itself)."""
    doc = se.SVG.parse(str(path))
    user = ~se.Matrix(doc.viewbox_transform)
    out = []
    for e in doc.elements():
        if isinstance(e, se.Shape):
            p = e if isinstance(e, se.Path) else se.Path(e)
            p = (p * user).reify()
            out.append([s for s in p if not isinstance(s, se.Move)])
    return out


def seg_points(seg: Any, t: np.ndarray) -> np.ndarray:
    return np.array([[seg.point(float(x)).x, seg.point(float(x)).y] for x in t])


# --- knotwork writes, svgelements evaluates ------------------------------------------------


def polynomial_curves(random_curves: Any) -> list[Any]:
    return [c for c in random_curves(5, 2) if c.degree <= 3 and isinstance(c, kw.BSpline)]


def test_written_paths_evaluate_the_same_in_svgelements(
    tmp_path: Path, random_curves: Any, close: Any
) -> None:
    curves = [*polynomial_curves(random_curves), kw.Bezier([[0, 0], [1, 5], [3, -2], [4, 1]])]
    path = tmp_path / "out.svg"
    assert kw.io.save(curves, path) == 0.0
    t = np.linspace(0, 1, 21)
    for curve, segs in zip(curves, drawn_segments(path)):
        pieces = [curve] if isinstance(curve, kw.Bezier) else curve.to_beziers()
        drawn = [s for s in segs if not (isinstance(s, se.Close) and s.start == s.end)]
        assert len(drawn) == len(pieces)
        for piece, seg in zip(pieces, drawn):
            assert close(seg_points(seg, t), piece(t)), (curve, piece)


def test_round_trip_is_the_same_curve(tmp_path: Path, random_curves: Any, close: Any) -> None:
    for curve in polynomial_curves(random_curves):
        kw.io.save(curve, tmp_path / "c.svg")
        back = kw.io.load(tmp_path / "c.svg")
        assert back.degree == curve.degree
        u = np.linspace(0, 1, 11)
        for i, piece in enumerate(curve.to_beziers()):
            assert close(back(i + u), piece(u))


def test_rational_and_high_degree_need_tol(tmp_path: Path) -> None:
    for curve in (kw.NURBS.circle([0, 0], 1), kw.Bezier(np.random.default_rng(1).random((6, 2)))):
        with pytest.raises(kw.FormatError, match="pass tol") as info:
            kw.io.save(curve, tmp_path / "x.svg")
        assert info.value.rule == "svg_exact" and info.value.argument == "curve_or_curves"
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("tol", [1e-3, 1e-7])
def test_approximation_stays_within_the_reported_bound(
    tmp_path: Path, tol: float, random_curves: Any
) -> None:
    curves = [c for c in random_curves(11, 2) if c.degree > 3 or isinstance(c, kw.NURBS)][:6]
    curves.append(kw.NURBS.circle([3, 4], 2))
    path = tmp_path / "approx.svg"
    bound = kw.io.save(curves, path, tol=tol)
    assert 0 < bound <= tol
    for curve, segs in zip(curves, drawn_segments(path)):
        # the file holds exactly the cubics of cubic_pieces (whose bound is tested below)
        pieces = curve.to_beziers()
        fits = [
            cubic_pieces(
                p.control_points, getattr(p, "weights", np.ones(len(p.control_points))), tol
            )
            for p in pieces
        ]
        cubics = [c for f in fits for c in f.cubics]
        drawn = [s for s in segs if not isinstance(s, se.Close)]
        assert len(drawn) == len(cubics) and max(f.bound for f in fits) <= bound
        for seg, c in zip(drawn, cubics):
            got = [[q.x, q.y] for q in (seg.start, seg.control1, seg.control2, seg.end)]
            np.testing.assert_allclose(got, c, rtol=0, atol=1e-12 * max(1, abs(c).max()))


@pytest.mark.parametrize("tol", [1e-2, 1e-4, 1e-8])
def test_cubic_pieces_bound_is_a_bound(tol: float) -> None:
    """Each cubic against the piece on its interval, densely sampled at equal parameters;
    the intervals cover [0, 1] in order; a tighter tol takes more cubics."""
    rng = np.random.default_rng(4)
    for _ in range(20):
        p = int(rng.integers(2, 8))
        pts, w = rng.uniform(-1, 1, (p + 1, 2)), rng.uniform(0.2, 3, p + 1)
        fit = cubic_pieces(pts, w, tol)
        assert fit.bound <= tol
        n = kw.NURBS([0] * (p + 1) + [1] * (p + 1), pts, p, weights=w)
        ends = [t for iv in fit.intervals for t in iv]
        assert ends[0] == 0 and ends[-1] == 1 and ends[1:-1:2] == ends[2:-1:2]
        s = np.linspace(0, 1, 200)
        worst = max(
            np.linalg.norm(kw.Bezier(c)(s) - n(t0 + s * (t1 - t0)), axis=1).max()
            for c, (t0, t1) in zip(fit.cubics, fit.intervals)
        )
        assert worst <= fit.bound * (1 + 1e-9) + 1e-15
        assert worst >= fit.bound / 1e3  # a bound, not a wild overestimate


def test_tol_must_be_positive(tmp_path: Path) -> None:
    for tol in (0, -1, float("nan"), float("inf")):
        with pytest.raises(kw.ParameterError, match="tol must be a positive number"):
            kw.io.save(kw.NURBS.circle([0, 0], 1), tmp_path / "x.svg", tol=tol)


def test_only_2d_curves(tmp_path: Path) -> None:
    with pytest.raises(kw.FormatError, match="dimension 2") as info:
        kw.io.save(kw.Bezier([[0, 0, 0], [1, 1, 1]]), tmp_path / "x.svg")
    assert info.value.rule == "dimension"
    with pytest.raises(kw.FormatError, match="degree 0"):
        kw.io.save(kw.Bezier([[0, 0]]), tmp_path / "x.svg")


def test_path_data_numbers_round_trip() -> None:
    x = 0.1 + 0.2
    d, bound = path_data(kw.Bezier([[x, 1e-300], [1e300, -2.5]]))
    assert d == f"M {x!r} 1e-300 L 1e300 -2.5" and bound == 0.0


# --- svgelements reads, knotwork compares ----------------------------------------------------

EVERY_COMMAND = (
    "M 10 10 L 20 15 H 30 V 25 h -5 v 5 l 2 3 C 40 40 50 20 60 35 S 80 50 70 60 "
    "c 1 2 3 4 5 6 s 7 -8 9 10 Q 90 70 80 80 T 60 85 q -5 5 -10 0 t -10 0 "
    "A 15 10 30 0 1 20 70 a 8 8 0 1 0 -5 -15 Z m 50 -20 l 5 5 z"
)


def test_every_command_matches_svgelements(tmp_path: Path, close: Any) -> None:
    path = svg_file(tmp_path, f'<path d="{EVERY_COMMAND}"/>')
    first, second = kw.io.load_all(path)
    (segs,) = drawn_segments(path)
    closing = [i for i, s in enumerate(segs) if isinstance(s, se.Close)]
    t = np.linspace(0, 1, 17)
    for i, seg in enumerate(segs[: closing[0] + 1]):
        if isinstance(seg, se.Arc):  # same ellipse, its own parametrisation
            pts = seg_points(seg, t)
            assert close(first.closest_point(pts).point, pts)
            assert close(first(i), [seg.start.x, seg.start.y])
        else:
            assert close(first(i + t), seg_points(seg, t)), (i, seg)
    assert close(
        second(np.arange(3.0)), np.array([[60, -10], [65, -5], [60, -10]])
    )  # m after Z: from the subpath's start


def test_arc_radii_scaled_up_exactly(tmp_path: Path, close: Any) -> None:
    """F.6.6: radii too small for the chord grow until the arc is a half ellipse whose
    centre is the chord's midpoint (svgelements loses half the digits here)."""
    path = svg_file(tmp_path, '<path d="M 0 0 A 1 2 0 0 1 10 0"/>')
    (c,) = kw.io.load_all(path)
    u = np.linspace(0, 1, 101)
    x, y = (c(u) - [5, 0]).T
    assert close((x / 5) ** 2 + (y / 10) ** 2, np.ones_like(x))  # rx 5, ry 10
    assert close(c(0.5), np.array([5.0, -10.0]))  # sweep 1 from (0, 0): through y < 0
    assert close(c(1.0), np.array([10.0, 0.0]))


@pytest.mark.parametrize("flags", ["0 0", "0 1", "1 0", "1 1"])
def test_arc_flags_pick_the_right_ellipse(tmp_path: Path, flags: str, close: Any) -> None:
    path = svg_file(tmp_path, f'<path d="M 10 10 A 20 12 25 {flags} 30 18"/>')
    (c,) = kw.io.load_all(path)
    ((seg,),) = drawn_segments(path)
    pts = seg_points(seg, np.linspace(0, 1, 25))  # svgelements is accurate here
    assert close(c.closest_point(pts).point, pts)
    mid = c(0.5)
    assert close(seg_points(seg, np.array([0.0]))[0], c(0.0))
    span = abs(seg.sweep)
    assert (span > math.pi) == flags.startswith("1") and mid is not None


def test_degenerate_arcs(tmp_path: Path) -> None:
    path = svg_file(tmp_path, '<path d="M 0 0 A 0 5 0 0 1 10 0 A 3 3 0 0 1 10 0 L 10 5"/>')
    (c,) = kw.io.load_all(path)  # zero radius: a line; to its own start: omitted
    assert c.degree == 1 and c(np.arange(3.0)).tolist() == [[0, 0], [10, 0], [10, 5]]


def test_transforms_of_groups_and_elements(tmp_path: Path, close: Any) -> None:
    body = (
        '<g transform="translate(10 20) rotate(30)"><g transform="scale(2 -1.5) skewX(20)">'
        '<path transform="translate(1,1)" d="M 0 0 C 5 10 15 -5 20 0 L 25 5 A 6 4 15 0 1 35 5"/>'
        "</g></g>"
    )
    path = svg_file(tmp_path, body)
    (c,) = kw.io.load_all(path)
    (segs,) = drawn_segments(path)
    t = np.linspace(0, 1, 11)
    assert close(c(t), seg_points(segs[0], t)) and close(c(1 + t), seg_points(segs[1], t))
    # the arc under a skew: mapped back by the inverse transform, on the original ellipse
    m = se.Matrix("translate(10 20) rotate(30) scale(2 -1.5) skewX(20) translate(1,1)")
    a = np.array([[m.a, m.c], [m.b, m.d]])
    local = np.linalg.solve(a, (c(2 + t) - [m.e, m.f]).T).T
    ((ref,),) = drawn_segments(svg_file(tmp_path, '<path d="M 25 5 A 6 4 15 0 1 35 5"/>'))
    phi = math.radians(15)
    rel = local - [ref.center.x, ref.center.y]
    x = rel @ [math.cos(phi), math.sin(phi)]
    y = rel @ [-math.sin(phi), math.cos(phi)]
    assert close((x / ref.rx) ** 2 + (y / ref.ry) ** 2, np.ones_like(x), 1e-10)


def test_viewbox_scaling_is_not_applied(tmp_path: Path) -> None:
    head = (
        '<svg xmlns="http://www.w3.org/2000/svg" width="300pt" height="30mm" viewBox="5 5 50 50">'
    )
    (c,) = kw.io.load_all(svg_file(tmp_path, '<path d="M 10 10 L 20 30"/>', head))
    assert c(np.arange(2.0)).tolist() == [[10, 10], [20, 30]]


def test_basic_shapes(tmp_path: Path, close: Any) -> None:
    body = (
        '<circle cx="5" cy="6" r="2"/><ellipse cx="0" cy="0" rx="4" ry="1"/>'
        '<rect x="1" y="2" width="10" height="5" rx="1"/><polygon points="0,0 3,0 3,3"/>'
        '<line x1="0" y1="0" x2="1" y2="2"/>'
    )
    circle, ellipse, rect, polygon, line = kw.io.load_all(svg_file(tmp_path, body))
    u = np.linspace(*circle.domain, 50)
    assert close(np.hypot(*(circle(u) - [5, 6]).T), np.full(50, 2.0))
    x, y = ellipse(u).T
    assert close((x / 4) ** 2 + y**2, np.ones(50))
    assert rect.length() == pytest.approx(2 * (8 + 3) + 2 * math.pi, rel=1e-12)
    assert polygon(np.arange(4.0)).tolist() == [[0, 0], [3, 0], [3, 3], [0, 0]]
    assert line(1).tolist() == [1, 2]


def test_text_and_images_are_listed(tmp_path: Path) -> None:
    body = (
        '<text>a</text><text>b</text><image href="x.png" width="1" height="1"/>'
        '<path d="M0 0 L1 1"/>'
    )
    with pytest.warns(SkippedContentWarning, match="2 x text") as record:
        assert len(kw.io.load_all(svg_file(tmp_path, body))) == 1
    w = record[0].message
    assert isinstance(w, SkippedContentWarning) and w.skipped == {"text": 2, "image": 1}


def test_clean_file_gives_no_warning(tmp_path: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        kw.io.load_all(svg_file(tmp_path, '<path d="M0 0 L1 1"/>'))


# --- real data from outside: matplotlib's glyphs and SVG backend -------------------------------


def test_matplotlib_glyph_outlines(tmp_path: Path) -> None:
    """TextPath outlines (quadratic and cubic Beziers) as SVG paths: the lengths of the
    curves read agree with a dense polyline of matplotlib's own Bezier segments."""
    mpl_path = pytest.importorskip("matplotlib.path")
    textpath = pytest.importorskip("matplotlib.textpath")
    tp = textpath.TextPath((0, 0), "knotwork&S", size=50)
    words, dense = [], 0.0
    for points, code in tp.iter_segments(curves=True, simplify=False):
        pts = points.reshape(-1, 2)
        letter = {1: "M", 2: "L", 3: "Q", 4: "C", 79: "Z"}[int(code)]
        coords = " ".join(f"{float(x)!r} {float(y)!r}" for x, y in pts)
        words.append(letter if letter == "Z" else f"{letter} {coords}")
    for seg, _ in tp.iter_bezier():
        dense += float(np.linalg.norm(np.diff(seg(np.linspace(0, 1, 2001)), axis=0), axis=1).sum())
    assert mpl_path.Path.CURVE3 == 3  # the glyphs do hold quadratics
    curves = kw.io.load_all(svg_file(tmp_path, f'<path d="{" ".join(words)}"/>'))
    assert len(curves) >= 10 and {c.degree for c in curves} >= {2}
    total = sum(c.length() for c in curves)
    assert total == pytest.approx(dense, rel=1e-6)


def test_matplotlib_svg_backend_read_back(tmp_path: Path) -> None:
    plt = pytest.importorskip("matplotlib.pyplot")
    fig, ax = plt.subplots(figsize=(4, 3), dpi=72)  # the SVG backend's 72 dpi
    xs = np.array([0.0, 1.0, 2.0, 3.0])
    ys = np.array([0.0, 2.0, 1.0, 3.0])
    ax.plot(xs, ys)
    ax.set_xlim(0, 3)
    ax.set_ylim(0, 3)
    ax.axis("off")
    fig.savefig(tmp_path / "plot.svg")
    expected = ax.transData.transform(np.column_stack([xs, ys]))  # points, y up
    height = fig.get_figheight() * 72
    plt.close(fig)
    curves = kw.io.load_all(tmp_path / "plot.svg")
    want = np.column_stack([expected[:, 0], height - expected[:, 1]])  # SVG: y down
    hits = [c for c in curves if c.degree == 1 and c.n_control == 4]
    assert any(np.allclose(c.control_points, want, atol=1e-3) for c in hits)


# --- hostile files ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("content", "rule"),
    [
        ("", "svg_syntax"),
        ("<svg", "svg_syntax"),
        ("not xml at all", "svg_syntax"),
        (HEAD + '<path d="M 0 0 L 1e400 1"/></svg>', "finite"),
        (HEAD + '<path d="M 0 0 L nan 1"/></svg>', "path_data"),
    ],
)
def test_hostile_files(tmp_path: Path, content: str, rule: str) -> None:
    path = tmp_path / "bad.svg"
    path.write_text(content)
    with pytest.raises(kw.FormatError) as info:
        kw.io.load_all(path)
    assert str(path) in str(info.value) and info.value.argument == "path"
    assert info.value.rule == rule


def test_a_million_nested_groups(tmp_path: Path) -> None:
    n = 10**6
    path = tmp_path / "deep.svg"
    path.write_text(HEAD + "<g>" * n + '<path d="M 0 0 L 1 1"/>' + "</g>" * n + "</svg>")
    with pytest.raises(kw.FormatError, match="RecursionError") as info:  # not the raw error
        kw.io.load_all(path)
    assert info.value.rule == "svg_syntax" and str(path) in str(info.value)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"nope\.svg"):
        kw.io.load_all(tmp_path / "nope.svg")
