"""The tour: the lecture notes "Bezier vs B-Spline", made executable, as one HTML page.

:func:`write_tour` writes ``index.html``: a single self-contained file (figures inline
as SVG, derivations as plain HTML with ``<sub>``/``<sup>`` and stacked fractions, no
JavaScript, no external file, no network) that walks the notes in order. Every
exercise is solved exactly by :mod:`knotwork.notes.symbolic` and checked against the float
core at sample points; every property is measured by :func:`knotwork.notes.check.check`;
every figure is drawn by :mod:`knotwork.plot`; the notes' errata are listed with the
values knotwork computes. ``knotwork tour`` on the command line does the same.

:func:`to_html` renders any derivation or exact result of :mod:`knotwork.notes.explain` and
:mod:`knotwork.notes.symbolic` as an HTML fragment.

Examples
--------
>>> from knotwork.notes import explain, symbolic
>>> from knotwork.notes.tour import to_html
>>> "N<sub>1,2</sub>" in to_html(explain.basis([0, 0, 1, 2, 3, 3], 1), notation="order")
True
>>> print(to_html(symbolic.bezier_pieces(2)))  # doctest: +ELLIPSIS
<p>Bezier curve of degree n = 2 in Bernstein form</p><table class="eqs">...
"""

from __future__ import annotations

import html
import io
import re
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from importlib import resources
from pathlib import Path
from typing import Any, Union

import numpy as np

from .. import __version__
from ..curves import Bezier, BSpline
from ..errors import CurveError
from ..knots import KnotVector, basis, basis_function, basis_triangle
from . import errata, explain, symbolic
from .check import Report, check
from .explain import Derivation
from .presets import CUBIC, EIGHT, EXERCISE_POINTS, NECK, PRESETS, QUADRATIC, SIX, STUDIO_URL, TEN
from .symbolic import (
    BasisFunction,
    BasisFunctions,
    BasisMatrix,
    CurvePieces,
    Notation,
    Polynomial,
    Renderer,
    check_notation,
    render_poly,
)

__all__ = ["DEFAULT_DIR", "EXACT_TOL", "Tour", "TourCheck", "build_tour", "to_html", "write_tour"]

#: Where ``knotwork tour`` writes by default (relative to the working directory).
DEFAULT_DIR = "knotwork-tour"

Floats = np.ndarray[Any, np.dtype[np.float64]]
Exact = Union[int, Fraction, str]

# The figures of the tour, in page order: the caption (a section fills its ``{name}``
# fields), the size in inches and the grid of axes that ``draw`` is given. Each links to
# the studio preset of the same name (knotwork.notes.presets), or of _FIGURE_PRESETS.
_FIGURES: dict[str, tuple[str, tuple[float, float], tuple[int, int]]] = {
    "bezier": (
        "Bezier curves of degree 2 and 3 with their control polygons and convex hulls "
        "(<code>knotwork.plot.bezier</code>).",
        (8.0, 3.4),
        (1, 2),
    ),
    "de-casteljau": (
        "De Casteljau's construction at u = 0.25, 0.5 and 0.75, every level drawn "
        "(<code>knotwork.plot.de_casteljau</code>).",
        (10.0, 3.2),
        (1, 3),
    ),
    "bezier-reversed": (
        "The cubic in the convex hull of its control polygon, and the same curve from "
        "the reversed points.",
        (8.0, 3.2),
        (1, 2),
    ),
    "neck": (
        "Twelve points: the Bezier curve of degree 11 (left) and the cubic B-spline "
        "(right, its polynomial segments coloured and knot points marked).",
        (10.0, 3.8),
        (1, 2),
    ),
    "modification": (
        "Global modification (Bezier, left) and local modification (cubic B-spline, "
        "right): P<sub>5</sub> moved up by 2 (<code>knotwork.plot.local_modification</code>).",
        (10.0, 3.8),
        (1, 2),
    ),
    "joined": (
        "Joining Bezier pieces by hand: three cubics on ten points, each joint a kink "
        "(left); the cubic B-spline on the same points is seven cubic Bezier pieces, their "
        "control polygons drawn, joined with C<sup>2</sup> continuity by construction (right).",
        (10.0, 3.8),
        (1, 2),
    ),
    "eight": (
        "The cubic B-spline on 8 points: five Bezier segments, knot points "
        "P(u<sub>i</sub>) marked (<code>knotwork.plot.bspline</code>).",
        (7.0, 3.6),
        (1, 1),
    ),
    "kinds": (
        "Clamped, unclamped and closed cubic curves on the same six points "
        "(<code>knotwork.plot.compare_kinds</code>).",
        (7.0, 4.6),
        (1, 1),
    ),
    "degree0": (
        "The basis of degree 0 (order 1) on the knots 0, 1, 2, 3: one step per span, "
        "half-open (<code>knotwork.plot.basis</code>).",
        (7.0, 2.4),
        (1, 1),
    ),
    "exercise": (
        "The curve of the exercise on the control points {points}: its segments coloured, "
        "knot points marked.",
        (6.0, 3.2),
        (1, 1),
    ),
    "triangle": (
        "The triangle drawn: the basis functions of every {rows} on the knots {knots} "
        "(<code>knotwork.plot.basis</code>, all degrees).",
        (7.0, 6.4),
        (4, 1),
    ),
    "periodic": (
        "The periodic uniform cubic basis on 0 .. 7 (all four act on [3, 4]), and the "
        "closed cubic on six points.",
        (10.0, 3.6),
        (1, 2),
    ),
    "degrees": (
        "Degrees 3, 5 and 7 on the same ten points: the lower the degree, the closer "
        "the curve follows the control polygon.",
        (7.0, 3.8),
        (1, 1),
    ),
    "local": (
        "Local modification: moving P<sub>2</sub> changes the cubic only on "
        "[u<sub>2</sub>, u<sub>6</sub>).",
        (7.0, 3.8),
        (1, 1),
    ),
    "hull": (
        "Strong convex hull: on the span [u<sub>{j}</sub>, u<sub>{j_next}</sub>) of "
        "u = 2.5 the curve lies in the hull of the k = 4 control points "
        "P<sub>{j_first}</sub>..P<sub>{j}</sub>.",
        (7.0, 3.8),
        (1, 1),
    ),
}


# --------------------------------------------------------------------------------------
# HTML rendering of the exact results and derivations
# --------------------------------------------------------------------------------------

# Markup travels through the symbolic module's renderers as a token between two
# private-use characters; everything else is text, escaped at the end (so a "<"
# of "0 <= u < 1" and a tag never get mixed up).
_L, _R = "\ue000", "\ue001"
_TOKEN = re.compile(f"{_L}(.*?){_R}", re.S)


def _tag(markup: str) -> str:
    return f"{_L}{markup}{_R}"


class _Html(Renderer):
    """HTML, reusing the plain-text code paths of the renderers (``fmt == "text"``)."""

    le = "\u2264"
    times = " \u00b7 "
    dots = "\u2026"
    quad = _tag("&emsp;")
    coef_gap = product_gap = _tag("&thinsp;")

    def pow(self, base: str, e: int) -> str:
        return base if e == 1 else self.sup(base, e)

    def sub(self, name: str, *index: object) -> str:
        idx = ",".join(str(i) for i in index)
        return f"{name}{_tag('<sub>')}{idx}{_tag('</sub>')}"

    def sup(self, base: str, e: object) -> str:
        return f"{base}{_tag('<sup>')}{e}{_tag('</sup>')}"

    def frac(self, a: str, b: str) -> str:
        return (
            _tag('<span class="fr"><span class="nu">')
            + a
            + _tag('</span><span class="de">')
            + b
            + _tag("</span></span>")
        )

    def math(self, s: str) -> str:
        return _tag('<span class="m">') + s + _tag("</span>")

    def heading(self, s: str) -> str:
        return _tag('<h4 class="dh">') + s + _tag("</h4>")

    def subheading(self, s: str) -> str:
        return _tag("<h5>") + s + _tag("</h5>")

    def para(self, s: str) -> str:
        return _tag("<p>") + s + _tag("</p>")

    def items(self, lines: Sequence[str]) -> str:
        body = "".join(_tag("<li>") + s + _tag("</li>") for s in lines)
        return _tag("<ul>") + body + _tag("</ul>")

    def display(self, rows: Sequence[tuple[str, str]]) -> str:
        body = "".join(
            _tag('<tr><td class="l">')
            + lhs
            + _tag("</td><td>=</td><td>")
            + rhs
            + _tag("</td></tr>")
            for lhs, rhs in rows
        )
        return _tag('<table class="eqs">') + body + _tag("</table>")

    def cases(self, lhs: str, rows: Sequence[tuple[str, str]]) -> str:
        body = "".join(
            _tag("<tr><td>") + expr + _tag('</td><td class="c">') + cond + _tag("</td></tr>")
            for expr, cond in rows
        )
        return (
            _tag('<div class="cases"><span class="m">')
            + lhs
            + " ="
            + _tag('</span><table class="brace">')
            + body
            + _tag("</table></div>")
        )

    def matrix(self, rows: Sequence[Sequence[str]]) -> str:
        body = "".join(
            _tag("<tr>") + "".join(_tag("<td>") + x + _tag("</td>") for x in row) + _tag("</tr>")
            for row in rows
        )
        return _tag('<table class="mat">') + body + _tag("</table>")

    def join(self, blocks: Iterable[str]) -> str:
        return "".join(b for b in blocks if b)


_HTML = _Html()

_TEXT_RULES: list[tuple[re.Pattern[str], str]] = [
    (re.compile(r"sum_\{([^{}]*)\}\^\{([^{}]*)\}"), r"&sum;<sub>\1</sub><sup>\2</sup>"),
    (re.compile(r"\bsum_(\w)\b"), r"&sum;<sub>\1</sub>"),
    (re.compile(r"(?<=[A-Za-z'])_\{([^{}]*)\}"), r"<sub>\1</sub>"),
    (re.compile(r"(?<=[A-Za-z])_\(([^()]*)\)"), r"<sub>\1</sub>"),
    (
        re.compile(r"(?<=[A-Za-z])_([A-Za-z]|\d+)(,[A-Za-z0-9]+)?(?![A-Za-z0-9_])"),
        r"<sub>\1\2</sub>",
    ),
    (re.compile(r"(?<=[\w)\]])\^\{([^{}]*)\}"), r"<sup>\1</sup>"),
    (re.compile(r"(?<=[\w)\]])\^\(([^()]*)\)"), r"<sup>\1</sup>"),
    (re.compile(r"(?<=[\w)\]])\^(-?\w+)"), r"<sup>\1</sup>"),
    (re.compile(r"(?<![\w)\]])-(?=[\w(.])"), "&minus;"),
    (re.compile(r" \.\. "), " &hellip; "),
    (re.compile(r" - "), " &minus; "),
    (re.compile(r" {3,}"), "&emsp;"),
    (re.compile(r"\n"), "<br>"),
]


def _text(s: str) -> str:
    """Plain text of a renderer as HTML: escaped, ``p_0``, ``^T``, ``<=`` made readable."""
    s = s.replace("<=", "\u2264").replace(">=", "\u2265")
    s = html.escape(s, quote=False)
    for pattern, repl in _TEXT_RULES:
        s = pattern.sub(repl, s)
    return s


def _finish(s: str) -> str:
    """Resolve the markup tokens and escape the text between them."""
    parts = _TOKEN.split(s)
    return "".join(part if k % 2 else _text(part) for k, part in enumerate(parts))


def _curve_blocks(c: CurvePieces, notation: Notation) -> str:
    r = _HTML
    body = [
        _tag('<tr><td class="l">P(u)</td><td>=</td><td>')
        + expr
        + _tag('</td><td class="c">')
        + cond
        + _tag("</td></tr>")
        for expr, cond in c.equations(r, all_roots=True)
    ]
    head = c.heading(notation, r.num)
    return r.para(head) + _tag('<table class="eqs">') + "".join(body) + _tag("</table>")


def _matrix_blocks(m: BasisMatrix, notation: Notation) -> str:
    r = _HTML
    head = m.heading(notation)
    mono, pts = m.factors(r)
    d = m.denominator
    scale = "" if d == 1 else r.num(Fraction(1, d)) + _tag("&thinsp;")
    rows = [[str(x) for x in row] for row in m.integer_entries]
    column = r.matrix([[x] for x in pts])
    eq = (
        _tag('<div class="matrixeq"><span class="m">')
        + "P(u) = "
        + r.matrix([mono])
        + " M "
        + column
        + ", M = "
        + scale
        + r.matrix(rows)
        + _tag("</span></div>")
    )
    return r.para(head) + eq


Renderable = Union[Derivation, BasisFunctions, BasisFunction, CurvePieces, BasisMatrix, Polynomial]


def to_html(obj: Renderable, notation: Notation | None = None) -> str:
    """An HTML fragment for a derivation or an exact result.

    Parameters
    ----------
    obj : Derivation, BasisFunctions, BasisFunction, CurvePieces, BasisMatrix or Polynomial
        What :mod:`knotwork.notes.explain` or :mod:`knotwork.notes.symbolic` returned.
    notation : {"degree", "order"}, optional
        As in their ``to_text``; by default the derivation's own (``"degree"`` for
        the others).

    Returns
    -------
    str
        HTML (paragraphs, lists, tables, ``<sub>``/``<sup>``); the page's style sheet
        (see :func:`build_tour`) gives fractions and brackets their shape.
    """
    if isinstance(obj, Derivation):
        nt = obj.notation if notation is None else check_notation(notation)
        blocks = obj._build(_HTML, nt)
        curve = obj.data.get("curve")
        if isinstance(curve, CurvePieces):
            text_form = curve._render(_HTML, nt)
            blocks = [_curve_blocks(curve, nt) if b == text_form else b for b in blocks]
        return _finish(_HTML.join([_HTML.heading(obj.title), *blocks]))
    nt = "degree" if notation is None else check_notation(notation)
    if isinstance(obj, CurvePieces):
        return _finish(_curve_blocks(obj, nt))
    if isinstance(obj, BasisMatrix):
        return _finish(_matrix_blocks(obj, nt))
    if isinstance(obj, Polynomial):
        return _finish(_HTML.math(render_poly(obj, _HTML)))
    if isinstance(obj, (BasisFunctions, BasisFunction)):
        return _finish(obj._render(_HTML, nt))
    raise TypeError(f"to_html cannot render a {type(obj).__name__}")


# --------------------------------------------------------------------------------------
# The page
# --------------------------------------------------------------------------------------

#: Largest difference between an exact (Fraction) value and the float core's that
#: counts as agreement: both are rounded results of values in [0, 1] (basis) or of
#: size ~10 (points), computed in a few dozen operations.
EXACT_TOL = 1e-14


@dataclass(frozen=True)
class TourCheck:
    """One measured claim of the page: what, whether it held, and the figure measured."""

    section: str
    name: str
    passed: bool
    measured: str


@dataclass(frozen=True)
class Tour:
    """The page and the checks it made (see :func:`build_tour`)."""

    html: str
    checks: tuple[TourCheck, ...]
    seconds: float

    @property
    def passed(self) -> bool:
        """Whether every check on the page passed."""
        return all(c.passed for c in self.checks)

    @property
    def failures(self) -> tuple[TourCheck, ...]:
        """The checks that failed."""
        return tuple(c for c in self.checks if not c.passed)


def _esc(s: object) -> str:
    return html.escape(str(s), quote=False)


def _fmt(x: float) -> str:
    return f"{x:.3g}"


def _vec(values: Iterable[object]) -> str:
    out = []
    for v in values:
        f = float(v)  # type: ignore[arg-type]
        out.append(str(int(f)) if f == int(f) else f"{f:g}")
    return "(" + ", ".join(out) + ")"


def _m(s: str) -> str:
    """Inline math written directly in HTML."""
    return f'<span class="m">{s}</span>'


def _sub(name: str, idx: object) -> str:
    return f"{name}<sub>{idx}</sub>"


def _code(s: str) -> str:
    return f"<code>{_esc(s)}</code>"


class _Page:
    """Collects sections, figures and checks."""

    def __init__(self, notation: Notation = "order", studio: str = STUDIO_URL) -> None:
        self.notation: Notation = notation
        self.studio = studio
        self.sections: list[tuple[str, str, str]] = []  # (anchor, title, body)
        self.checks: list[TourCheck] = []
        self.n_figures = 0
        self.current = ""

    # notation -------------------------------------------------------------------------
    def N(self, i: object, degree: int | str) -> str:
        """``N_{i,.}`` of the page's notation, for a function of degree ``degree`` (an
        integer, or a symbol: ``"p"`` for the general degree, ``"p-1"`` one below)."""
        if isinstance(degree, int):
            second = str(degree + 1 if self.notation == "order" else degree)
        else:
            second = degree.replace("p", "k") if self.notation == "order" else degree
            second = second.replace("k-1", "k&minus;1").replace("p-1", "p&minus;1")
        return f"N<sub>{i},{second}</sub>"

    # checks ---------------------------------------------------------------------------
    def verdict(self, name: str, passed: bool, measured: str, explanation: str = "") -> str:
        self.checks.append(TourCheck(self.current, name, bool(passed), measured))
        cls = "pass" if passed else "fail"
        word = "passed" if passed else "FAILED"
        extra = f" <span class='why'>{explanation}</span>" if explanation else ""
        return (
            f'<p class="check {cls}"><b class="badge">{word}</b> {name}: '
            f"<b>{measured}</b>.{extra}</p>"
        )

    def close(self, name: str, diff: float, n: int, what: str, tol: float = EXACT_TOL) -> str:
        return self.verdict(
            name,
            diff <= tol,
            f"max difference {diff:.2e}",
            f"{what} at {n} sample point{'s' if n != 1 else ''}, tolerance {tol:g}",
        )

    def exact(self, name: str, equal: bool, what: str) -> str:
        return self.verdict(name, equal, "identical" if equal else "different", what)

    def report(self, report: Report, prefixes: Sequence[str] = ()) -> str:
        """The items of a :func:`~knotwork.notes.check.check` report as a table, recorded."""
        rows = []
        for item in report.items:
            if prefixes and not any(item.name.startswith(p) for p in prefixes):
                continue
            if item.applicable:
                self.checks.append(
                    TourCheck(self.current, item.name, item.passed, item.measured_text())
                )
            status = item.status
            cls = {"pass": "pass", "FAIL": "fail"}.get(status, "na")
            rows.append(
                f'<tr class="{cls}"><td class="st">{_esc(status)}</td>'
                f'<td class="prop">{_text(item.name)}</td><td>{_text(item.measured_text())}</td>'
                f"<td>{_text(item.explanation)}</td></tr>"
            )
        return (
            f'<p class="reporthead">{_code("knotwork.notes.check.check")} on '
            f"{_code(report.curve)}:</p>"
            '<table class="report"><thead><tr><th>status</th><th>property</th>'
            "<th>measured</th><th>how</th></tr></thead><tbody>" + "".join(rows) + "</tbody></table>"
        )

    # figures --------------------------------------------------------------------------
    def figure(
        self, name: str, draw: Callable[[Any], object], preset: str | None = None, **fields: object
    ) -> str:
        """Figure ``name`` of :data:`_FIGURES`, drawn by ``draw(axes)`` (one Axes, or an
        array for a grid), inline as SVG; ``fields`` fill its caption; it links to the
        studio's ``preset`` (by default the preset named ``name``)."""
        template, size, grid = _FIGURES[name]
        live = PRESETS[preset or name]
        caption = (
            template.format(**fields)
            + f' <a class="live" href="{_esc(live.url(self.studio))}" data-preset="{live.name}">'
            "live in the studio</a>"
        )
        import matplotlib
        from matplotlib.figure import Figure

        self.n_figures += 1
        k = self.n_figures
        params: dict[str, Any] = {
            # Text as <text>, so that a browser (and the tests) can measure every label.
            "svg.fonttype": "none",
            "svg.hashsalt": f"knotwork-{k}",
            "font.size": 9,
            "axes.titlesize": "medium",
        }
        try:
            with matplotlib.rc_context(params):  # type: ignore[arg-type]
                fig = Figure(figsize=size, layout="constrained")
                grid_axes = fig.subplots(*grid, squeeze=False)
                draw(grid_axes[0, 0] if grid == (1, 1) else grid_axes.ravel())
                _tidy(fig)
                buf = io.StringIO()
                fig.savefig(buf, format="svg", metadata={"Date": None})
        except Exception as exc:  # one broken figure must not hide its section
            return self.verdict(
                f"Figure {k} could not be drawn", False, _esc(f"{type(exc).__name__}: {exc}")
            )
        return (
            f'<figure id="fig{k}">{_inline_svg(buf.getvalue(), f"f{k}-", size[0])}'
            f"<figcaption>Figure {k}. {caption}</figcaption></figure>"
        )


def _legends_aside(fig: Any) -> None:
    """Legends out of the drawing, so that none covers a label: one legend below the
    figure where every Axes has the same entries, else each beside its Axes."""
    axes = [ax for ax in fig.axes if ax.get_legend() is not None]
    entries = [tuple(t.get_text() for t in ax.get_legend().get_texts()) for ax in axes]
    if len(axes) > 1 and len(set(entries)) == 1:
        handles, labels = axes[0].get_legend_handles_labels()
        for ax in axes:
            ax.get_legend().remove()
        fig.legend(handles, labels, loc="outside lower center", ncols=min(len(labels), 5),
                   fontsize=7, frameon=False)  # fmt: skip
        return
    for ax, texts in zip(axes, entries):
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                  fontsize=7, ncols=2 if len(texts) > 9 else 1)  # fmt: skip


#: Where a label may go around its point, in points: rings of growing radius.
_PLACES = [
    (r * np.cos(a), r * np.sin(a))
    for r in (9.0, 13.0, 18.0, 24.0, 31.0)
    for a in np.linspace(0.0, 2.0 * np.pi, 16, endpoint=False) + np.pi / 4
]


def _overlap(a: Any, b: Any, pad: float = 1.0) -> float:
    """The area two display boxes share, each grown by ``pad`` pixels."""
    w = min(a.x1, b.x1) - max(a.x0, b.x0) + 2 * pad
    h = min(a.y1, b.y1) - max(a.y0, b.y0) + 2 * pad
    return max(w, 0.0) * max(h, 0.0)


def _marker_boxes(fig: Any) -> list[Any]:
    """The display boxes of every marker drawn (points a label should not hide)."""
    from matplotlib.transforms import Bbox

    boxes = []
    for ax in fig.axes:
        for line in ax.get_lines():
            if line.get_marker() in (None, "None", "", " ") or not line.get_visible():
                continue
            half = line.get_markersize() * fig.dpi / 72.0 / 2.0 + 1.0
            xy = ax.transData.transform(np.column_stack(line.get_data()).astype(float))
            boxes += [Bbox([[x - half, y - half], [x + half, y + half]]) for x, y in xy]
    return boxes


def _place_labels(fig: Any) -> None:
    """Move each point label (an annotation with text) to the first place around its
    point where it overprints no other text and stays inside its Axes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    renderer = FigureCanvasAgg(fig).get_renderer()  # type: ignore[no-untyped-call]
    fig.draw_without_rendering()
    movable = [t for ax in fig.axes for t in ax.texts if t.get_text() and hasattr(t, "xyann")]
    ids = {id(t) for t in movable}
    fixed = [
        t.get_window_extent(renderer)
        for t in fig.findobj(lambda a: hasattr(a, "get_text") and bool(a.get_text()))
        if id(t) not in ids and t.get_visible()
    ]
    fixed += [leg.get_window_extent(renderer) for leg in fig.legends]
    fixed += [ax.get_legend().get_window_extent(renderer) for ax in fig.axes if ax.get_legend()]
    marks = _marker_boxes(fig)
    placed: list[Any] = []
    for text in movable:
        frame = text.axes.get_window_extent(renderer)
        first = (text.xyann, text.get_ha(), text.get_va())
        choices = [first] + [(offset, "center", "center") for offset in _PLACES]
        best, best_cost = first, float("inf")
        for choice in choices:
            text.xyann, ha, va = choice
            text.set_ha(ha)
            text.set_va(va)
            box = text.get_window_extent(renderer)
            inside = frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0
            cost = sum(_overlap(box, other) for other in fixed + placed)
            cost += 0.25 * sum(_overlap(box, mark, 0.0) for mark in marks)
            cost += 0.0 if inside and box.y1 <= frame.y1 else 1e6
            if cost < best_cost:
                best, best_cost = choice, cost
            if cost == 0:
                break
        text.xyann, ha, va = best
        text.set_ha(ha)
        text.set_va(va)
        text.set_zorder(7)  # above the curves it sits beside
        placed.append(text.get_window_extent(renderer))


def _tidy(fig: Any) -> None:
    """Legends aside, then the point labels where nothing overprints them."""
    _legends_aside(fig)
    _place_labels(fig)


def _inline_svg(svg: str, prefix: str, width_in: float) -> str:
    """A matplotlib SVG document as an element for an HTML page.

    The XML prolog, the DOCTYPE (an external DTD) and the metadata go; every id gets
    ``prefix`` so that the figures of one page cannot capture each other's clip paths
    and glyphs; width and height give way to the viewBox, so the figure scales.
    """
    start = svg.index("<svg")
    svg = svg[start:]
    svg = re.sub(r"<metadata>.*?</metadata>\s*", "", svg, flags=re.S)
    # Mathematics is a <text> of <tspan>s: the white space between them would be text
    # of the page's font size, and swell the label's box beyond its glyphs.
    svg = re.sub(r"(<text>|</tspan>)\s+(?=<tspan|</text>)", r"\1", svg)
    seen: dict[str, int] = {}

    def unique(m: re.Match[str]) -> str:
        # matplotlib writes an artist's gid as its id: a role ("knot-label") may repeat;
        # references point at the first, the definition, which keeps its name.
        name = m.group(1)
        seen[name] = seen.get(name, 0) + 1
        suffix = "" if seen[name] == 1 else f"-{seen[name]}"
        return f'id="{prefix}{name}{suffix}"'

    svg = re.sub(r'\bid="([^"]+)"', unique, svg)
    svg = re.sub(r'href="#([^"]+)"', lambda m: f'href="#{prefix}{m.group(1)}"', svg)
    svg = re.sub(r"url\(#([^)]+)\)", lambda m: f"url(#{prefix}{m.group(1)})", svg)
    svg = re.sub(
        r'<svg([^>]*?) width="[^"]*" height="[^"]*"',
        rf'<svg\1 width="100%" role="img" style="max-width: {round(width_in * 100)}px"',
        svg,
        count=1,
    )
    return svg.strip()


# exact versus float ----------------------------------------------------------------------


def _exact_samples(knots: Sequence[Fraction], per_span: int = 16) -> list[Fraction]:
    """Rational parameters on every non-empty span of the knot range, knots included."""
    out: set[Fraction] = set()
    for a, b in zip(knots[:-1], knots[1:]):
        if a < b:
            out.update(a + (b - a) * Fraction(t, per_span) for t in range(per_span + 1))
    return sorted(out)


def _basis_difference(knots: Sequence[Exact], degree: int) -> tuple[float, int]:
    """Max |exact N_{i,p}(u) - float core N_{i,p}(u)| over rational samples."""
    functions = symbolic.basis_pieces(knots, degree)
    us = _exact_samples(functions.knots)
    exact = np.array([[float(f(u)) for f in functions] for u in us])
    floats = [float(x) for x in functions.knots]
    core = basis(floats, degree, np.array([float(u) for u in us]))
    return float(np.abs(exact - core).max()), len(us)


def _curve_difference(
    pieces: CurvePieces, degree: int, points: Sequence[Sequence[int]], **kind: bool
) -> tuple[float, int]:
    """Max |exact P(u) - float core P(u)| with integer control points."""
    a, b = pieces.domain
    us = [u for u in _exact_samples(pieces.knots) if a <= u <= b]
    exact = np.array(
        [
            [float(sum(w * p[d] for w, p in zip(pieces.weights_at(u), points))) for d in range(2)]
            for u in us
        ]
    )
    floats = [float(x) for x in pieces.knots]
    if kind.get("closed"):
        curve = BSpline.closed(np.array(points, dtype=float), degree)
    else:
        curve = BSpline(floats, np.array(points, dtype=float), degree)
    core = np.asarray(curve(np.array([float(u) for u in us])))
    return float(np.abs(exact - core).max()), len(us)


def _poly(*coefficients: Exact) -> Polynomial:
    return Polynomial(tuple(Fraction(c) for c in coefficients))


def _pieces_equal(
    pieces: CurvePieces, expected: Sequence[tuple[tuple[int, int], dict[int, Polynomial]]]
) -> bool:
    """Whether each span carries exactly the expected weights (zero elsewhere)."""
    if len(pieces) != len(expected):
        return False
    for pc, ((a, b), weights) in zip(pieces, expected):
        if pc.interval != (Fraction(a), Fraction(b)):
            return False
        for i, w in enumerate(pc.weights):
            if w != weights.get(i, Polynomial(())):
                return False
    return True


def _error_of(call: Callable[[], object]) -> str:
    """The message of the CurveError that ``call`` raises ("no error" if none)."""
    try:
        call()
    except CurveError as exc:
        return f"{type(exc).__name__}: {exc}"
    return "no error"


def _details(summary: str, body: str, open_: bool = False) -> str:
    flag = " open" if open_ else ""
    return f"<details{flag}><summary>{summary}</summary>{body}</details>"


# --------------------------------------------------------------------------------------
# The notes, section by section
# --------------------------------------------------------------------------------------


def _section_bernstein(page: _Page) -> str:
    out = [
        "<p>A Bezier curve of degree <i>n</i> on the control points "
        f"{_sub('p', 0)} &hellip; {_sub('p', 'n')} is "
        + _m(f"P(u) = &sum;<sub>i=0</sub><sup>n</sup> {_sub('B', 'n,i')}(u) {_sub('p', 'i')}")
        + ", with "
        + _m(
            f"{_sub('B', 'n,i')}(u) = "
            '<span class="fr"><span class="nu">n!</span><span class="de">i!(n &minus; i)!</span>'
            "</span> u<sup>i</sup> (1 &minus; u)<sup>n&minus;i</sup>"
        )
        + ", "
        + _m("0 &le; u &le; 1")
        + ". knotwork writes it out exactly "
        "(<code>knotwork.notes.symbolic.bezier_pieces</code>):</p>"
    ]
    expected = {
        2: [_poly(1, -2, 1), _poly(0, 2, -2), _poly(0, 0, 1)],
        3: [_poly(1, -3, 3, -1), _poly(0, 3, -6, 3), _poly(0, 0, 3, -3), _poly(0, 0, 0, 1)],
    }
    for n, points in ((2, QUADRATIC), (3, CUBIC)):
        pieces = symbolic.bezier_pieces(n)
        out.append(f'<div class="result">{to_html(pieces)}</div>')
        words = "three" if n == 2 else "four"
        out.append(
            page.exact(
                f"{words} control points, n = {n}: the notes' explicit form",
                list(pieces[0].weights) == expected[n],
                "each weight compared, as exact rational polynomials, with the notes' "
                + (
                    "(1 &minus; u)<sup>2</sup>, 2u(1 &minus; u), u<sup>2</sup>"
                    if n == 2
                    else "(1 &minus; u)<sup>3</sup>, 3u(1 &minus; u)<sup>2</sup>, "
                    "3u<sup>2</sup>(1 &minus; u), u<sup>3</sup>"
                ),
            )
        )
        us = [Fraction(t, 16) for t in range(17)]
        exact = np.array(
            [
                [float(sum(w(u) * p[d] for w, p in zip(pieces[0].weights, points))) for d in (0, 1)]
                for u in us
            ]
        )
        core = np.asarray(Bezier(points)(np.array([float(u) for u in us])))
        out.append(
            page.close(
                f"degree {n}: the exact Bernstein form against the float core",
                float(np.abs(exact - core).max()),
                len(us),
                f"exact P(u) with p = {_esc(points)} against <code>Bezier(p)(u)</code>",
            )
        )
    out.append(
        "<p>The same in matrix form (<code>knotwork.notes.symbolic.bezier_matrix(3)</code>):</p>"
        f'<div class="result">{to_html(symbolic.bezier_matrix(3))}</div>'
    )
    from .. import plot

    def draw(axes: Any) -> None:
        plot.bezier(Bezier(QUADRATIC), ax=axes[0])
        plot.bezier(Bezier(CUBIC), ax=axes[1])

    out.append(page.figure("bezier", draw, preset="bezier-cubic"))
    return "".join(out)


def _section_de_casteljau(page: _Page) -> str:
    out = [
        "<p>De Casteljau's algorithm: divide each segment of the control polygon in the "
        "ratio <i>u</i> : 1 &minus; <i>u</i>, then each segment of the new polygon, until "
        f"one point is left: {_m('P(u)')}. The notes draw it at "
        f"{_m('u = 0.25, 0.5, 0.75')}; here is every level, exactly, for the cubic "
        f"{_m(_esc(CUBIC))} (<code>knotwork.notes.explain.de_casteljau</code>).</p>"
    ]
    curve = Bezier(CUBIC)
    worst, count = 0.0, 0
    for k, u in enumerate(("0.25", "0.5", "0.75")):
        d = explain.de_casteljau(CUBIC, u)
        out.append(
            _details(
                f"De Casteljau at u = {u}: P({u}) = {_point(d.result)}", to_html(d), open_=k == 0
            )
        )
        core_levels = curve.de_casteljau(float(u))
        for exact_level, core_level in zip(d.data["levels"], core_levels):
            ex = np.array([[float(x) for x in pt] for pt in exact_level])
            worst = max(worst, float(np.abs(ex - np.asarray(core_level).reshape(ex.shape)).max()))
            count += len(ex)
    out.append(
        page.close(
            "every level of the exact construction against <code>Bezier.de_casteljau</code>",
            worst,
            count,
            "all intermediate points of the three constructions",
        )
    )
    from .. import plot

    def draw(axes: Any) -> None:
        for ax, u in zip(axes, (0.25, 0.5, 0.75)):
            plot.de_casteljau(curve, us=[u], ax=ax)
            ax.set_title(f"u = {u}")

    out.append(page.figure("de-casteljau", draw))
    return "".join(out)


def _point(p: object) -> str:
    if isinstance(p, tuple):
        return "(" + ", ".join(_frac_text(x) for x in p) + ")"
    return _frac_text(p)


def _frac_text(x: object) -> str:
    if isinstance(x, Fraction):
        return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"
    return f"{x:g}" if isinstance(x, float) else str(x)


def _section_bezier_properties(page: _Page) -> str:
    curve = Bezier(CUBIC)
    report = check(curve)
    out = [
        "<p>The notes' properties of a Bezier curve, each measured on the cubic "
        f"{_m(_esc(CUBIC))} by <code>knotwork.notes.check.check</code>:</p>",
        page.report(report, ("end-point", "end tangents", "convex hull")),
    ]
    d0 = np.asarray(curve.derivative()(0.0))
    p = np.array(CUBIC, dtype=float)
    out.append(
        "<p>The end tangent is "
        + _m(f"P&prime;(0) = {_vec(d0)} = 3 ({_sub('P', 1)} &minus; {_sub('P', 0)})")
        + ", with "
        + _m(f"{_sub('P', 1)} &minus; {_sub('P', 0)} = {_vec(p[1] - p[0])}")
        + ": "
        "the direction of the notes' "
        + _m(f"{_sub('P', 1)} &minus; {_sub('P', 0)}")
        + ", <i>n</i> times its length (see the <a href='#errata'>errata</a>).</p>"
    )
    # Higher end derivatives depend only on the first (last) few points.
    base = [np.asarray(curve.derivative(k)(0.0)) for k in (1, 2)]
    moved = np.array(CUBIC, dtype=float)
    moved[3] += (5.0, -7.0)
    change2 = float(np.abs(np.asarray(Bezier(moved).derivative(2)(0.0)) - base[1]).max())
    moved[2] += (-3.0, 4.0)
    change1 = float(np.abs(np.asarray(Bezier(moved).derivative(1)(0.0)) - base[0]).max())
    out.append(
        page.verdict(
            "higher end derivatives depend only on the first points",
            change1 == 0 and change2 == 0,
            f"change of P&Prime;(0) when P<sub>3</sub> moves: {change2:g}; change of "
            f"P&prime;(0) when P<sub>2</sub> and P<sub>3</sub> move: {change1:g}",
            "P&prime;(0) depends on P<sub>0</sub>, P<sub>1</sub> only, P&Prime;(0) on "
            "P<sub>0</sub>..P<sub>2</sub>: exactly zero change expected",
        )
    )
    u = np.linspace(0.0, 1.0, 201)
    rev = curve.reversed()
    diff = float(np.abs(np.asarray(rev(1.0 - u)) - np.asarray(curve(u))).max())
    out.append(
        page.close(
            "reversing the control points gives the same curve",
            diff,
            len(u),
            "|reversed(1 &minus; u) &minus; P(u)|",
            tol=1e-13,
        )
    )
    from .. import plot

    def draw(axes: Any) -> None:
        plot.bezier(curve, ax=axes[0])
        plot.bezier(rev, ax=axes[1])
        axes[1].set_title("the same curve, control points reversed")

    out.append(page.figure("bezier-reversed", draw, preset="bezier-cubic"))
    return "".join(out)


def _segment_gap(xy: Floats, a: Floats, b: Floats) -> float:
    """How far the segment ``ab`` gets from the sampled curve ``xy`` (its farthest point)."""
    seg = a + np.linspace(0.0, 1.0, 201)[:, None] * (b - a)
    gaps = np.sqrt(((seg[:, None, :] - xy[None, :, :]) ** 2).sum(axis=-1)).min(axis=1)
    return float(gaps.max())


def _joint_kinks(pieces: Sequence[Bezier]) -> list[float]:
    """The angle, in degrees, between the end tangent of each piece and the start
    tangent of the next (0 where they join smoothly)."""
    out = []
    for a, b in zip(pieces[:-1], pieces[1:]):
        pa, pb = a.control_points, b.control_points
        t0, t1 = pa[-1] - pa[-2], pb[1] - pb[0]
        cos = float(t0 @ t1 / (np.linalg.norm(t0) * np.linalg.norm(t1)))
        out.append(float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))))
    return out


def _c2_defect(pieces: Sequence[Bezier]) -> float:
    """The largest failure of the C0, C1 and C2 joint conditions of consecutive cubic
    Bezier pieces on equal spans: p3 = q0, p3 - p2 = q1 - q0, p1 - 2 p2 + p3 = q0 - 2 q1 + q2."""
    worst = 0.0
    for a, b in zip(pieces[:-1], pieces[1:]):
        p, q = a.control_points, b.control_points
        for lhs, rhs in (
            (p[3], q[0]),
            (p[3] - p[2], q[1] - q[0]),
            (p[1] - 2 * p[2] + p[3], q[0] - 2 * q[1] + q[2]),
        ):
            worst = max(worst, float(np.abs(lhs - rhs).max()))
    return worst


def _joined_by_hand(page: _Page) -> str:
    from .. import plot

    ten = np.array(NECK[:10], dtype=float)
    by_hand = [Bezier(ten[j : j + 4]) for j in (0, 3, 6)]
    kinks = _joint_kinks(by_hand)
    spline = BSpline.clamped(ten, 3)
    pieces = spline.to_beziers()
    defect = _c2_defect(pieces)
    out = [
        "<p>Low-degree Bezier pieces can be joined instead, but continuity at each joint "
        "must then be arranged by hand: for cubic pieces on equal spans, C<sup>1</sup> "
        "needs p<sub>3</sub> &minus; p<sub>2</sub> = q<sub>1</sub> &minus; q<sub>0</sub> and "
        "C<sup>2</sup> p<sub>1</sub> &minus; 2p<sub>2</sub> + p<sub>3</sub> = q<sub>0</sub> "
        "&minus; 2q<sub>1</sub> + q<sub>2</sub>, at every joint: tedious, as the notes say. "
        "Three cubics on ten points, joined end to end, meet at kinks; the B-spline's own "
        "Bezier pieces (<code>BSpline.to_beziers</code>) satisfy every condition:</p>",
        page.verdict(
            "the pieces joined by hand have kinks; the B-spline's Bezier pieces are C<sup>2</sup>",
            min(kinks) > 1.0 and defect <= 1e-12,
            f"kinks of {', '.join(f'{k:.1f}&deg;' for k in kinks)}; largest C<sup>0</sup>/"
            f"C<sup>1</sup>/C<sup>2</sup> defect of the {len(pieces)} pieces {defect:.1e}",
            "the angle between the tangents at each joint; the joint conditions above",
        ),
    ]

    def draw(axes: Any) -> None:
        for k, piece in enumerate(by_hand):
            xy = np.asarray(piece(np.linspace(0.0, 1.0, 100)))
            cp = piece.control_points
            colour = plot.PALETTE[k]
            axes[0].plot(xy[:, 0], xy[:, 1], color=colour, linewidth=2.2, label=f"piece {k + 1}")
            axes[0].plot(cp[:, 0], cp[:, 1], "--o", color=colour, markersize=3, linewidth=0.8)
        axes[0].set_title("three cubic Bezier pieces, joined by hand")
        axes[0].set_aspect("equal", adjustable="datalim")
        axes[0].legend(fontsize=7)
        plot.bspline(spline, ax=axes[1])
        for k, piece in enumerate(pieces):
            cp = piece.control_points
            axes[1].plot(cp[:, 0], cp[:, 1], ":s", color=plot.PALETTE[k], markersize=3,
                         linewidth=1.0, label="Bezier polygons" if k == 0 else None)  # fmt: skip
        axes[1].legend(fontsize=7)

    out.append(page.figure("joined", draw))
    return "".join(out)


def _section_why(page: _Page) -> str:
    from .. import plot

    pts = np.array(NECK, dtype=float)
    bez = Bezier(pts)
    spl = BSpline.clamped(pts, 3)
    u01 = np.linspace(0.0, 1.0, 2001)
    a, b = spl.domain
    u_spl = np.linspace(a, b, 2001)
    d_bez = _segment_gap(np.asarray(bez(u01)), pts[4], pts[5])
    d_spl = _segment_gap(np.asarray(spl(u_spl)), pts[4], pts[5])
    out = [
        "<p>The degree of a Bezier curve is fixed by its number of points: twelve points "
        "give degree 11, and such a curve cannot bend its &ldquo;neck&rdquo; towards the "
        "segment P<sub>4</sub>P<sub>5</sub>. A cubic B-spline on the same points can:</p>",
        page.verdict(
            "the cubic B-spline bends closer to P<sub>4</sub>P<sub>5</sub> than the degree 11 "
            "Bezier curve",
            d_spl < d_bez,
            f"gap {d_bez:.3f} (Bezier) vs {d_spl:.3f} (B-spline)",
            "the largest distance from a point of the segment to the curve (2001 samples "
            "of each curve)",
        ),
    ]

    def draw_neck(axes: Any) -> None:
        plot.bezier(bez, hull=False, ax=axes[0])
        plot.bspline(spl, ax=axes[1])

    out.append(page.figure("neck", draw_neck, preset="neck-bezier"))
    out.append(_joined_by_hand(page))
    # Global versus local modification.
    new = pts[5] + (0.0, 2.0)
    moved = pts.copy()
    moved[5] = new
    bez_changed = np.asarray(Bezier(moved)(u01)) != np.asarray(bez(u01))
    frac = float(bez_changed.any(axis=1).mean())
    spl_moved = BSpline(spl.knots, moved, 3)
    changed = (np.asarray(spl_moved(u_spl)) != np.asarray(spl(u_spl))).any(axis=1)
    lo, hi = float(spl.knots[5]), float(spl.knots[9])
    inside = (u_spl > lo) & (u_spl < hi)
    out.append(
        "<p>Moving one point moves the whole Bezier curve (<i>global modification</i>); it "
        "moves a B-spline only on "
        + _m("[u<sub>i</sub>, u<sub>i+k</sub>)")
        + f", here [u<sub>5</sub>, u<sub>9</sub>) = [{lo:g}, {hi:g}):</p>"
    )
    out.append(
        page.verdict(
            "moving P<sub>5</sub> moves the whole Bezier curve",
            frac > 0.99,
            f"{100 * frac:.1f} % of the samples moved",
            "2001 samples of [0, 1]; only u = 0 and u = 1 stay",
        )
    )
    out.append(
        page.verdict(
            "moving P<sub>5</sub> moves the B-spline only on [u<sub>5</sub>, u<sub>9</sub>)",
            bool(changed[inside].all()) and not bool(changed[~inside].any()),
            f"{int(changed.sum())} of {len(u_spl)} samples moved, "
            f"{int(changed[~inside].sum())} of them outside ({lo:g}, {hi:g})",
            "bit-for-bit comparison of the curves before and after",
        )
    )

    def draw_move(axes: Any) -> None:
        plot.local_modification(bez, 5, new, ax=axes[0])
        plot.local_modification(spl, 5, new, ax=axes[1])

    out.append(page.figure("modification", draw_move))
    eight = BSpline.clamped(EIGHT, 3)
    kv = eight.knot_vector
    lo8, hi8 = eight.domain
    spans = [j for j in range(3, eight.n_control) if kv[j] < kv[j + 1]]
    exact = symbolic.curve_pieces(symbolic.knot_vector("clamped", 8, 3), 3)
    out.append(
        "<p>A B-spline of degree 3 on 8 control points is made of cubic Bezier segments "
        "joined at the knot points. How many? One per non-empty knot span of the domain "
        f"[{lo8:g}, {hi8:g}] of the knots {_vec(kv.values)}:</p>"
    )
    out.append(
        page.verdict(
            "a cubic on 8 points is 5 Bezier segments",
            len(spans) == 5 and len(exact) == 5,
            f"{len(spans)} non-empty spans (float knots), {len(exact)} exact pieces",
            "counted from <code>KnotVector.clamped(8, 3)</code> and "
            "<code>symbolic.curve_pieces</code>",
        )
    )

    def draw_eight(ax: Any) -> None:
        plot.bspline(eight, ax=ax)

    out.append(page.figure("eight", draw_eight))
    return "".join(out)


def _section_definitions(page: _Page) -> str:
    curve = BSpline.clamped(EIGHT, 3)
    kv = curve.knot_vector
    exact = symbolic.curve_pieces(symbolic.knot_vector("clamped", len(EIGHT), 3), 3)
    distinct = sorted(set(exact.knots))
    points = [_exact_point(exact, t, EIGHT) for t in distinct]
    core = np.asarray(curve(np.array([float(t) for t in distinct])))
    rows = "".join(
        f"<tr><td>{_m(f'P({_num_html(t)})')}</td><td>{_m(_point_html(pt))}</td></tr>"
        for t, pt in zip(distinct, points)
    )
    worst = float(np.abs(np.array(points, dtype=float) - core).max())
    spans = [f"[{kv[j]:g}, {kv[j + 1]:g})" for j in range(len(kv) - 1) if kv[j] < kv[j + 1]]
    out = [
        "<ul>"
        f"<li><b>knot</b>: a value {_m('u<sub>i</sub>')}; <b>knot vector</b>: the "
        f"non-decreasing sequence {_m('(u<sub>0</sub>, u<sub>1</sub>, &hellip;, u<sub>m</sub>)')}, "
        f"for the cubic on 8 points {_vec(kv.values)};</li>"
        f"<li><b>knot span</b>: the half-open interval "
        f"{_m('[u<sub>i</sub>, u<sub>i+1</sub>)')}; the non-empty ones here are "
        f"{', '.join(spans)} (the last closed on the right, so that u = {kv[-1]:g} "
        "evaluates);</li>"
        f"<li><b>knot point</b>: the point {_m('P(u<sub>i</sub>)')} of the curve at a knot "
        "(exactly, by <code>knotwork.notes.symbolic.curve_pieces</code>):"
        f'<table class="small">{rows}</table></li></ul>',
        page.close(
            "the exact knot points against the float core",
            worst,
            len(points),
            "P(u<sub>i</sub>) at every distinct knot, against <code>BSpline.clamped</code>",
        ),
    ]
    uniform = ["0", "0.2", "0.4", "0.6"]
    nonuniform = ["0", "0.1", "0.3", "0.4", "0.8"]

    def steps(values: Sequence[str]) -> list[Fraction]:
        q = [Fraction(v) for v in values]
        return [b - a for a, b in zip(q[:-1], q[1:])]

    s1, s2 = steps(uniform), steps(nonuniform)
    out.append(
        page.verdict(
            "uniform means evenly spaced",
            len(set(s1)) == 1 and len(set(s2)) > 1,
            f"steps of ({', '.join(uniform)}): {', '.join(_frac_text(x) for x in s1)}; "
            f"of ({', '.join(nonuniform)}): {', '.join(_frac_text(x) for x in s2)}",
            "the notes' examples, exact steps",
        )
    )
    raw = [Fraction(i) for i in range(5)]
    normalised = [(x - raw[0]) / (raw[-1] - raw[0]) for x in raw]
    unit = KnotVector.clamped(8, 3, domain=(0.0, 1.0))
    unit_curve = BSpline(unit, np.array(EIGHT, dtype=float), 3)
    u = np.linspace(0.0, 1.0, 101)
    diff = float(np.abs(np.asarray(unit_curve(u)) - np.asarray(curve(u * 5.0))).max())
    out.append(
        "<p>Normalising to [0, 1]: (0, 1, 2, 3, 4) becomes "
        f"({', '.join(_frac_text(float(x)) for x in normalised)}); knotwork maps any "
        f"uniform vector with <code>domain=(0, 1)</code>: "
        f"<code>KnotVector.clamped(8, 3, domain=(0, 1))</code> = {_vec(np.round(unit.values, 6))}. "
        "The curve is the same, reparametrised:</p>"
    )
    out.append(
        page.close(
            "the normalised curve at u equals the original at 5u",
            diff,
            len(u),
            "|P<sub>[0,1]</sub>(u) &minus; P(5u)|",
            tol=1e-13,
        )
    )
    return "".join(out)


def _section_knot_types(page: _Page) -> str:
    out = [
        "<p>The notes' uniform knot vectors and knotwork's names for them: non-periodic "
        "(open) = <code>clamped</code>, periodic (non-open) = <code>unclamped</code>, "
        "closed periodic = <code>closed</code>; non-uniform = any non-decreasing vector. "
        "Each rule, step by step (<code>knotwork.notes.explain.knots</code>):</p>"
    ]
    cases = (
        ("clamped", 4, 1, "Non-periodic (open, clamped) uniform, degree 1, 4 points"),
        ("unclamped", 4, 3, "Periodic (non-open) uniform, degree 3, 4 points"),
        ("closed", 6, 3, "Closed periodic, degree 3, 6 points (the notes' k = 4, n = 5)"),
    )
    for k, (kind, n, p, title) in enumerate(cases):
        d = explain.knots(kind, n, p, notation=page.notation)  # type: ignore[arg-type]
        summary = f"{title}: {_vec(d.result)}"
        out.append(_details(summary, to_html(d), open_=k == 0))
    pts = np.array(SIX, dtype=float)
    clamped = BSpline.clamped(pts, 3)
    unclamped = BSpline.unclamped(pts, 3)
    closed = BSpline.closed(pts, 3)
    ca, cb = clamped.domain
    ends_c = max(
        float(np.linalg.norm(np.asarray(clamped(ca)) - pts[0])),
        float(np.linalg.norm(np.asarray(clamped(cb)) - pts[-1])),
    )
    ua, ub = unclamped.domain
    ends_u = min(
        float(np.linalg.norm(np.asarray(unclamped(ua)) - pts[0])),
        float(np.linalg.norm(np.asarray(unclamped(ub)) - pts[-1])),
    )
    la, lb = closed.domain
    seam = float(np.linalg.norm(np.asarray(closed(la)) - np.asarray(closed(lb))))
    out.append(
        page.verdict(
            "the clamped curve passes through the first and last control points",
            ends_c <= 1e-12,
            f"distance {ends_c:.2e}",
        )
    )
    out.append(
        page.verdict(
            "the unclamped (periodic) curve does not pass through them",
            ends_u > 0.1,
            f"smallest distance {ends_u:.3f}",
        )
    )
    out.append(
        page.verdict(
            f"the closed curve closes: P({la:g}) = P({lb:g})",
            seam <= 1e-12,
            f"distance {seam:.2e}",
        )
    )
    shifted = BSpline(np.arange(-4.0, 4.0), pts[:4], 3)
    plain = BSpline.unclamped(pts[:4], 3)
    u = np.linspace(3.0, 4.0, 101)
    diff = float(np.abs(np.asarray(shifted(u - 4.0)) - np.asarray(plain(u))).max())
    out.append(
        page.close(
            "any shift of the periodic knots gives the same curve: u<sub>i</sub> = i &minus; k "
            "(&minus;4 .. 3) against knotwork's 0 .. 7",
            diff,
            len(u),
            "degree 3, 4 points, P<sub>shifted</sub>(u &minus; 4) against P(u)",
        )
    )
    message = _error_of(lambda: KnotVector([0.0, 1.0, 0.5, 2.0]))
    out.append(
        "<p>Non-uniform: any non-decreasing vector. knotwork rejects the rest, and says "
        f"why: <code>KnotVector([0, 1, 0.5, 2])</code> &rarr; {_code(message)}</p>"
    )
    from .. import plot

    def draw(ax: Any) -> None:
        plot.compare_kinds(pts, 3, ax=ax)

    out.append(page.figure("kinds", draw, preset="kinds-clamped"))
    return "".join(out)


def _recursion_html(page: _Page) -> str:
    """(1.1) and (1.2) in the page's notation (order k: the notes' own form)."""
    order = page.notation == "order"
    near, far = ("i+k&minus;1", "i+k") if order else ("i+p", "i+p+1")
    return (
        '<div class="result"><table class="eqs"><tr><td class="l">'
        f"{page.N('i', 'p')}(u)</td><td>=</td><td>"
        '<span class="fr"><span class="nu">u &minus; u<sub>i</sub></span><span class="de">'
        f"u<sub>{near}</sub> &minus; u<sub>i</sub></span></span> {page.N('i', 'p-1')}(u)"
        f' + <span class="fr"><span class="nu">u<sub>{far}</sub> &minus; u</span>'
        f'<span class="de">u<sub>{far}</sub> &minus; u<sub>i+1</sub></span></span> '
        f"{page.N('i+1', 'p-1')}(u)</td><td class='c'>(1.1)</td></tr>"
        f'<tr><td class="l">{page.N("i", 0)}(u)</td><td>=</td><td>1 for u<sub>i</sub> &le; u '
        "&lt; u<sub>i+1</sub>, 0 otherwise</td><td class='c'>(1.2), half-open: see the "
        "<a href='#errata'>errata</a></td></tr></table></div>"
    )


def _section_cox_de_boor(page: _Page) -> str:
    from .. import plot

    out = [
        "<p>The basis functions by the Cox-de Boor recursion:</p>",
        _recursion_html(page),
        "<p>with 0/0 = 0. The notes' first example, four knots 0, 1, 2, 3 and degree 0: "
        "spans [0, 1), [1, 2), [2, 3):</p>",
        '<div class="result">'
        + to_html(symbolic.basis_pieces([0, 1, 2, 3], 0), page.notation)
        + "</div>",
    ]

    def draw_degree0(ax: Any) -> None:
        plot.basis([0.0, 1.0, 2.0, 3.0], 0, ax=ax, notation=page.notation)

    out.append(page.figure("degree0", draw_degree0))
    knots = symbolic.knot_vector("clamped", 5, 3)
    u = Fraction(1, 2)
    tri = symbolic.exact_triangle(knots, 3)
    core = basis_triangle([float(x) for x in knots], 3, float(u))
    n_knots = len(knots)
    header = "".join(f"<th>i = {i}</th>" for i in range(n_knots - 1))
    body = []
    worst = 0.0
    count = 0
    for q in range(4):
        first, values = core.rows[q]
        cells = []
        for i in range(n_knots - 1 - q):
            poly = next((pl for j, pl in tri[q][i].items() if knots[j] <= u < knots[j + 1]), None)
            value = poly(u) if poly is not None else Fraction(0)
            if first <= i < first + len(values):
                worst = max(worst, abs(float(value) - float(values[i - first])))
                count += 1
            cls = ' class="nz"' if value else ""
            cells.append(f"<td{cls}>{_num_html(value)}</td>")
        cells += ["<td></td>"] * q
        row = f"k = {q + 1}" if page.notation == "order" else f"p = {q}"
        body.append(f"<tr><th>{row}</th>{''.join(cells)}</tr>")
    out.append(
        "<p>The triangular scheme: order 1 first, then 2, &hellip; up to <i>k</i>; each "
        f"row from the one above. Here the exact values {page.N('i', 'p')}(1/2) on the knots "
        f"{_vec(knots)} (degree 3, five points), next to which the float core's "
        "<code>basis_triangle</code> was compared:</p>"
        f'<table class="triangle"><thead><tr><th></th>{header}</tr></thead>'
        f"<tbody>{''.join(body)}</tbody></table>"
    )
    out.append(
        page.close(
            "the exact triangle against <code>knotwork.basis_triangle</code>",
            worst,
            count,
            "every non-zero entry of the triangle at u = 1/2",
        )
    )
    kv = [float(x) for x in knots]

    def draw(axes: Any) -> None:
        plot.basis(kv, 3, ax=list(axes), all_degrees=True, notation=page.notation)

    rows = "order k = 1 .. 4" if page.notation == "order" else "degree p = 0 .. 3"
    out.append(page.figure("triangle", draw, knots=_vec(kv), rows=rows))
    return "".join(out)


def _num_html(q: Fraction) -> str:
    return _finish(_HTML.num(q))


def _exact_point(
    pieces: CurvePieces, u: Fraction, points: Sequence[Sequence[int]]
) -> tuple[Fraction, ...]:
    """P(u), exactly, for integer control points."""
    weights = pieces.weights_at(u)
    return tuple(sum((w * p[d] for w, p in zip(weights, points)), Fraction(0)) for d in range(2))


def _point_html(pt: Sequence[Fraction]) -> str:
    return "(" + ", ".join(_num_html(x) for x in pt) + ")"


def _exercise(
    page: _Page,
    kind: str,
    knots: Sequence[int],
    degree: int,
    expected: Sequence[tuple[tuple[int, int], dict[int, Polynomial]]] | None,
    *,
    notes_knots: Sequence[int] | None = None,
    open_: bool = False,
    extra: Callable[[], str] | None = None,
) -> str:
    """One worked exercise of the notes (``kind``: "Example" or "Exercise"), solved and
    checked; ``notes_knots`` is the vector the notes print where it is not ``knots``."""
    start = len(page.checks)
    n_points = len(knots) - degree - 1
    anchor = f"ex-degree{degree}-{n_points}points"
    title = f"{kind}: degree {degree}, {n_points} control points"
    notes_knots = knots if notes_knots is None else notes_knots
    out = []
    rule = symbolic.knot_vector("clamped", n_points, degree)
    k, n = degree + 1, n_points - 1
    out.append(
        f"<p>Degree {k - 1} = k &minus; 1, so k = {k}; {n_points} = n + 1 control points, "
        f"so n = {n}; n + k + 1 = {n + k + 1} knots by equation (1.3): {_vec(rule)}.</p>"
    )
    out.append(
        page.verdict(
            "the knot vector",
            tuple(Fraction(x) for x in knots) == rule and len(rule) == n + k + 1,
            _vec(rule),
            (
                "equation (1.3), "
                + str(n + k + 1)
                + " knots"
                + (
                    ", as the notes print it"
                    if list(notes_knots) == [int(x) for x in rule]
                    else "; the notes print " + _vec(notes_knots) + ": an "
                    "<a href='#errata'>erratum</a>"
                )
            ),
        )
    )
    d = explain.basis(knots, degree, notation=page.notation)
    out.append(_details("The whole derivation, the notes' triangular scheme", to_html(d), open_))
    curve = d.data["curve"]
    assert isinstance(curve, CurvePieces)
    if not open_:  # an open derivation ends with the curve already
        out.append(f'<div class="result">{to_html(curve, page.notation)}</div>')
    if expected is not None:
        out.append(
            page.exact(
                "the pieces are the notes' answer",
                _pieces_equal(curve, expected),
                "every weight polynomial on every span compared exactly with the notes'",
            )
        )
    diff, count = _basis_difference(knots, degree)
    out.append(
        page.close(
            "exact basis functions against the float core",
            diff,
            count,
            f"every {page.N('i', 'p')} at rational u on every span, against "
            "<code>knotwork.basis</code>",
        )
    )
    rng = np.random.default_rng(len(knots) * 10 + degree)
    points = rng.integers(-9, 10, size=(n_points, 2)).tolist()
    diff, count = _curve_difference(curve, degree, points)
    out.append(
        page.close(
            "the exact curve against the float core",
            diff,
            count,
            f"P(u) with integer control points {_esc(points)}, against "
            "<code>knotwork.BSpline</code>",
        )
    )
    if extra is not None:
        out.append(extra())
    out.append(_exercise_figure(page, knots, degree, curve))
    passed = all(c.passed for c in page.checks[start:])
    status = "passed" if passed else "failed"
    badge = "all checks passed" if passed else "FAILED"
    return (
        f'<section class="exercise {status}" id="{anchor}" data-status="{status}">'
        f'<h3>{title} <span class="tag {status}">{badge}</span></h3>{"".join(out)}</section>'
    )


def _exercise_figure(page: _Page, knots: Sequence[int], degree: int, pieces: CurvePieces) -> str:
    """The exercise's curve on its preset's points, drawn, and checked exactly first."""
    from .. import plot

    n_points = len(knots) - degree - 1
    points = EXERCISE_POINTS[n_points]
    diff, count = _curve_difference(pieces, degree, points)
    check = page.close(
        "the drawn curve, exactly against the float core",
        diff,
        count,
        f"P(u) with the figure's control points {_esc(points)}",
    )

    def draw(ax: Any) -> None:
        plot.bspline(BSpline(knots, points, degree), ax=ax)

    name = f"ex-degree{degree}-{n_points}points"
    return check + page.figure("exercise", draw, preset=name, points=_esc(points))


def _section_exercises(page: _Page) -> str:
    u = _poly(0, 1)
    one = _poly(1)
    linear4 = [
        ((0, 1), {0: one - u, 1: u}),
        ((1, 2), {1: 2 - u, 2: u - 1}),
        ((2, 3), {2: 3 - u, 3: u - 2}),
    ]
    linear5 = [((j, j + 1), {j: (j + 1) - u, j + 1: u - j}) for j in range(4)]
    quadratic = [((0, 1), {0: _poly(1, -2, 1), 1: _poly(0, 2, -2), 2: _poly(0, 0, 1)})]
    parts = [
        "<p>Every worked exercise of the notes, solved by knotwork exactly (rational "
        "arithmetic, piecewise, each piece with its interval) and checked: the exact "
        "result against the notes' printed answer where they give one, and against the "
        "float core at sample points.</p>",
        _exercise(
            page,
            "Example",
            [0, 0, 0, 1, 1, 1],
            2,
            quadratic,
            extra=lambda: page.exact(
                "the degree 2 B-spline on (0, 0, 0, 1, 1, 1) is the Bezier curve",
                symbolic.curve_pieces([0, 0, 0, 1, 1, 1], 2)[0].weights
                == symbolic.bezier_pieces(2)[0].weights,
                "its weights against <code>symbolic.bezier_pieces(2)</code>",
            ),
        ),
        _exercise(page, "Exercise", [0, 0, 1, 2, 3, 3], 1, linear4, open_=True),
        _exercise(
            page,
            "Example",
            [0, 0, 0, 0, 1, 2, 2, 2, 2],
            3,
            None,
            notes_knots=[0, 0, 0, 0, 1, 2, 2, 2],
            extra=lambda: page.exact(
                "clamped: the curve starts at p<sub>0</sub> and ends at p<sub>4</sub>",
                _ends_exact(symbolic.curve_pieces([0, 0, 0, 0, 1, 2, 2, 2, 2], 3)),
                "the exact weights at u = 0 and u = 2: (1, 0, 0, 0, 0) and (0, 0, 0, 0, 1)",
            ),
        ),
        _exercise(page, "Example", [0, 0, 1, 2, 3, 4, 4], 1, linear5),
    ]
    return "".join(parts)


def _ends_exact(curve: CurvePieces) -> bool:
    a, b = curve.domain
    n = curve.n_control
    first = tuple(Fraction(int(i == 0)) for i in range(n))
    last = tuple(Fraction(int(i == n - 1)) for i in range(n))
    return curve.weights_at(a) == first and curve.weights_at(b) == last


_NOTES_UNIFORM = [
    _poly(Fraction(1, 6), Fraction(-1, 2), Fraction(1, 2), Fraction(-1, 6)),
    _poly(Fraction(2, 3), 0, -1, Fraction(1, 2)),
    _poly(Fraction(1, 6), Fraction(1, 2), Fraction(1, 2), Fraction(-1, 2)),
    _poly(0, 0, 0, Fraction(1, 6)),
]
_NOTES_M = ((-1, 3, -3, 1), (3, -6, 3, 0), (-3, 0, 3, 0), (1, 4, 1, 0))


def _section_periodic(page: _Page) -> str:
    knots = symbolic.knot_vector("unclamped", 4, 3)
    functions = symbolic.basis_pieces(knots, 3)
    local = []
    for f in functions:
        piece = next(pc for pc in f.pieces if pc.interval == (Fraction(3), Fraction(4)))
        local.append(piece.polynomial.shifted(3))
    unit = (Fraction(0), Fraction(1))
    rows = "".join(
        f'<tr><td class="l">{page.N(i, 3)}(u)</td><td>=</td><td>'
        f"{_finish(render_poly(poly, _HTML, unit, (unit[0], unit[1])))}"
        "</td></tr>"
        for i, poly in enumerate(local)
    )
    out = [
        f"<p>Cubic, four control points: k = 4, n = 3, eight knots {_vec(knots)} "
        "(the notes' u<sub>i</sub> = i &minus; k, shifted; the notes print "
        "(0, 1, 2, 3, 4, 5, 6, 8), an <a href='#errata'>erratum</a>). The one span "
        "where all four functions act is [3, 4]; normalised to 0 &le; u &le; 1 "
        "(u &rarr; u &minus; 3):</p>",
        f'<div class="result"><table class="eqs">{rows}</table></div>',
        page.exact(
            f"the four normalised functions are the notes' {page.N(0, 3)} .. {page.N(3, 3)}",
            local == _NOTES_UNIFORM,
            "exact coefficients against 1/6 (1 &minus; u)<sup>3</sup>, 1/6 (3u<sup>3</sup> "
            "&minus; 6u<sup>2</sup> + 4), 1/6 (&minus;3u<sup>3</sup> + 3u<sup>2</sup> + 3u + 1), "
            "1/6 u<sup>3</sup>",
        ),
    ]
    m = symbolic.uniform_matrix(3)
    out.append(f'<div class="result">{to_html(m, page.notation)}</div>')
    out.append(
        page.exact(
            "<code>uniform_matrix(3)</code> is the notes' M",
            m.entries == tuple(tuple(Fraction(x, 6) for x in row) for row in _NOTES_M),
            "M = 1/6 [[&minus;1, 3, &minus;3, 1], [3, &minus;6, 3, 0], [&minus;3, 0, 3, 0], "
            "[1, 4, 1, 0]], entry by entry",
        )
    )
    pts = np.array(CUBIC, dtype=float)
    curve = BSpline.unclamped(pts, 3)
    t = np.linspace(0.0, 1.0, 101)
    mono = np.column_stack([t**3, t**2, t, np.ones_like(t)])
    matrix = np.array(_NOTES_M, dtype=float) / 6.0
    diff = float(np.abs(mono @ matrix @ pts - np.asarray(curve(3.0 + t))).max())
    out.append(
        page.close(
            "the matrix form against the float core",
            diff,
            len(t),
            "[u<sup>3</sup> u<sup>2</sup> u 1] M [p<sub>0</sub>..p<sub>3</sub>]<sup>T</sup> "
            "against <code>BSpline.unclamped(p, 3)(3 + u)</code>",
        )
    )
    # The closed periodic curve, the notes' formula against knotwork's closed curve.
    six = np.array(SIX, dtype=float)
    closed = BSpline.closed(six, 3)
    n1 = len(six)
    u = np.linspace(0.0, float(n1), 241)[:-1]
    total = np.zeros((len(u), 2))
    for i in range(n1):
        s = np.mod(u - i, n1)
        inside = s <= 4.0
        values = np.zeros_like(s)
        values[inside] = basis_function([0.0, 1.0, 2.0, 3.0, 4.0], 3, 0, s[inside])
        total += values[:, None] * six[i]
    diff = float(np.abs(total - np.asarray(closed(u))).max())
    out.append(
        "<p>Closed periodic (the notes' k = 4, n = 5): "
        + _m(
            f"P(u) = &sum;<sub>i=0</sub><sup>n</sup> {page.N(0, 'p')}((u &minus; i) mod (n + 1)) "
            "p<sub>i</sub>, 0 &le; u &le; n + 1"
        )
        + f", with {page.N(0, 3)} the uniform cubic on the knots 0 .. 4:</p>"
    )
    out.append(
        page.close(
            "the notes' closed formula against <code>BSpline.closed</code>",
            diff,
            len(u),
            "six points, u in [0, 6)",
        )
    )
    from .. import plot

    def draw(axes: Any) -> None:
        plot.basis([float(x) for x in knots], 3, ax=axes[0], notation=page.notation)
        plot.bspline(closed, ax=axes[1])

    out.append(page.figure("periodic", draw))
    return "".join(out)


def _section_bspline_properties(page: _Page) -> str:
    from .. import plot

    curve = BSpline.clamped(EIGHT, 3)
    out = [
        "<p>Every property the notes list, measured on the cubic on 8 points by "
        "<code>knotwork.notes.check.check</code>: the continuity at each knot "
        "(C<sup>p&minus;1</sup> = C<sup>2</sup> at simple knots), the local support of "
        "each control point ([u<sub>i</sub>, u<sub>i+k</sub>)), the strong convex hull of "
        "each span, partition of unity and non-negativity, variation diminishing, affine "
        "invariance, end-point interpolation:</p>",
        page.report(check(curve)),
    ]
    knots = [0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3]
    double = BSpline(knots, np.array(EIGHT[:7], dtype=float), 3)
    out.append(
        f"<p>A double knot lowers the continuity to C<sup>p&minus;r</sup>: knots "
        f"{_vec(knots)}, degree 3:</p>"
    )
    out.append(page.report(check(double), ("continuity",)))
    pieces = symbolic.curve_pieces(symbolic.knot_vector("clamped", 8, 3), 3)
    counts = [len(pc.active) for pc in pieces]
    out.append(
        page.verdict(
            "each span depends on k = 4 control points",
            all(c == 4 for c in counts),
            f"active control points per span: {', '.join(map(str, counts))}",
            "the non-zero weights of the exact pieces",
        )
    )
    too_few = _error_of(lambda: BSpline.clamped(np.array(EIGHT[:3], dtype=float), 3))
    wrong_m = _error_of(
        lambda: BSpline(KnotVector.clamped(5, 3), np.array(EIGHT[:4], dtype=float), 3)
    )
    out.append(
        page.verdict(
            "m = n + k must hold and k &le; n + 1: knotwork refuses both",
            too_few != "no error" and wrong_m != "no error",
            "two errors",
            f"degree 3 on 3 points: {_code(too_few)}; 9 knots for 4 points of degree 3: "
            f"{_code(wrong_m)}",
        )
    )
    u = np.linspace(0.0, 1.0, 201)
    diff = float(
        np.abs(np.asarray(BSpline.clamped(CUBIC, 3)(u)) - np.asarray(Bezier(CUBIC)(u))).max()
    )
    out.append(
        page.close(
            "Bezier curves are a special case: the clamped cubic on 4 points is the Bezier cubic",
            diff,
            len(u),
            "<code>BSpline.clamped(p, 3)</code> against <code>Bezier(p)</code>",
        )
    )

    def draw_degrees(ax: Any) -> None:
        plot.compare_degrees(TEN, (3, 5, 7), ax=ax)

    def draw_local(ax: Any) -> None:
        plot.local_modification(curve, 2, [2.0, 5.0], ax=ax)

    def draw_hull(ax: Any) -> None:
        plot.span_hull(curve, 2.5, ax=ax)

    out.append(page.figure("degrees", draw_degrees))
    out.append(page.figure("local", draw_local))
    j = curve.knot_vector.span(2.5, 3)
    out.append(page.figure("hull", draw_hull, j=j, j_next=j + 1, j_first=j - 3))
    return "".join(out)


def _erratum_knot_count(page: _Page) -> str:
    nine = KnotVector.clamped(5, 3).values
    printed = [0, 0, 0, 0, 1, 2, 2, 2]
    core_error = _error_of(lambda: BSpline(printed, np.array(EIGHT[:5], dtype=float), 3))
    hit = errata.recognise(printed, 5, 3)
    named = hit.message() if hit is not None else "not recognised"
    return (
        f"<p>knotwork: <code>KnotVector.clamped(5, 3)</code> = "
        f"<b class='value'>{_vec(nine)}</b>.</p>"
        + page.verdict("the clamped cubic on 5 points", len(nine) == 9, f"{len(nine)} knots")
        + "<p>Typed into the constructor, the notes' eight knots get the library's rule and "
        "the vector that fits (the library knows nothing of the notes):</p>"
        f"<pre>{_esc(core_error)}</pre><p>and the courseware names the erratum "
        f"(<code>knotwork.notes.errata.recognise</code>, also in <code>explain</code> and "
        f"the studio's knot field):</p><pre>{_esc(named)}</pre>"
    )


def _erratum_periodic_knots(page: _Page) -> str:
    eight = KnotVector.unclamped(4, 3).values
    hit = errata.recognise([0, 1, 2, 3, 4, 5, 6, 8], 4, 3)
    named = hit.message() if hit is not None else "not recognised"
    return (
        f"<p>knotwork: <code>KnotVector.unclamped(4, 3)</code> = "
        f"<b class='value'>{_vec(eight)}</b> (or {_vec(range(-4, 4))} by "
        "u<sub>i</sub> = i &minus; k: the same curve, see section 6).</p>"
        + page.verdict(
            "the periodic cubic on 4 points", eight.tolist() == list(range(8)), _vec(eight)
        )
        + f"<p>Typed in, the notes' vector is recognised:</p><pre>{_esc(named)}</pre>"
    )


def _erratum_closed_span(page: _Page) -> str:
    knots = [0.0, 1.0, 2.0, 3.0]
    at = np.array(knots)
    closed_rule = [sum(1 for a, b in zip(knots[:-1], knots[1:]) if a <= t <= b) for t in at]
    sums = basis(knots, 0, at).sum(axis=1)
    return (
        f"<p>On the notes' knots {_vec(knots)} at u = 0, 1, 2, 3 the closed rule makes "
        f"&sum; {page.N('i', 0)}(u) = {', '.join(str(c) for c in closed_rule)}; knotwork's "
        "half-open spans, the last one closed on the right: "
        f"<b class='value'>{', '.join(f'{x:g}' for x in sums)}</b>.</p>"
        + page.verdict(
            "partition of unity at every knot, the domain's end included",
            bool(np.all(sums == 1.0)),
            f"sums {', '.join(f'{x:g}' for x in sums)}",
        )
    )


def _erratum_domain(page: _Page) -> str:
    periodic = symbolic.basis_pieces(list(range(8)), 3)
    clamped = symbolic.basis_pieces(symbolic.knot_vector("clamped", 5, 3), 3)
    half = Fraction(1, 2)
    outside = sum((f(half) for f in periodic), Fraction(0))
    clamped_us = _exact_samples(clamped.knots)
    clamped_ones = all(sum((f(u) for f in clamped), Fraction(0)) == 1 for u in clamped_us)
    core = float(basis([float(i) for i in range(8)], 3, 0.5).sum())
    return (
        "<p>On the periodic knots 0 &hellip; 7 of the cubic, "
        f"&sum; {page.N('i', 3)}(1/2) = <b class='value'>{_num_html(outside)}</b> "
        f"(the float core: {core:.6g}): u = 1/2 lies in [u<sub>0</sub>, u<sub>m</sub>] "
        "but not in the domain [u<sub>3</sub>, u<sub>4</sub>] = [3, 4], where the four "
        "functions sum to 1. On clamped knots the two coincide.</p>"
        + page.verdict(
            "the basis sums to 1 on all of [u<sub>0</sub>, u<sub>m</sub>] only for clamped knots",
            outside != 1 and clamped_ones and abs(core - float(outside)) <= EXACT_TOL,
            f"&sum; N(1/2) = {_num_html(outside)} on 0 &hellip; 7; exactly 1 at "
            f"{len(clamped_us)} points of [0, 2] on (0, 0, 0, 0, 1, 2, 2, 2, 2)",
            "exact sums of the exact basis functions, and knotwork.basis at u = 0.5",
        )
    )


def _erratum_end_tangent(page: _Page) -> str:
    bez = Bezier(CUBIC)
    d0 = np.asarray(bez.derivative()(0.0))
    p = np.array(CUBIC, dtype=float)
    n = bez.degree
    return (
        f"<p>For the cubic {_esc(CUBIC)}: P&prime;(0) = <b class='value'>{_vec(d0)}</b>, "
        f"P<sub>1</sub> &minus; P<sub>0</sub> = {_vec(p[1] - p[0])}.</p>"
        + page.close(
            f"P&prime;(0) = {n} (P<sub>1</sub> &minus; P<sub>0</sub>)",
            float(np.abs(d0 - n * (p[1] - p[0])).max()),
            1,
            "the hodograph at u = 0",
        )
    )


def _erratum_continuity(page: _Page) -> str:
    double = BSpline([0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3], np.array(EIGHT[:7], dtype=float), 3)
    item = check(double).item("continuity at u = 1")
    return (
        "<p>The cubic on (0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3) is "
        f"<b class='value'>{_text(item.measured_text())}</b> at the double knot u = 1 "
        "(C<sup>p&minus;r</sup> = C<sup>3&minus;2</sup>), not the C<sup>m&minus;1</sup> = "
        "C<sup>2</sup> the notes' rule gives.</p>"
        + page.verdict(
            "continuity at the double knot",
            item.passed and item.details.get("continuity") == 1,
            _text(item.measured_text()),
            _text(item.explanation),
        )
    )


def _erratum_closed_curve(page: _Page) -> str:
    six = np.array(SIX, dtype=float)
    repeated = BSpline.unclamped(np.vstack([six, six[:1]]), 3)
    a, b = repeated.domain
    gap = float(np.linalg.norm(np.asarray(repeated(a)) - np.asarray(repeated(b))))
    closed = BSpline.closed(six, 3)
    la, lb = closed.domain
    seam = float(np.linalg.norm(np.asarray(closed(la)) - np.asarray(closed(lb))))
    cp = closed.control_points
    p = closed.degree
    wraps = closed.n_control == len(six) + p and bool(np.array_equal(cp[:p], cp[-p:]))
    hit = errata.recognise(repeated.knots, len(six) + 1, p, control_points=repeated.control_points)
    named = hit.message() if hit is not None else "not recognised"
    return (
        "<p>The periodic cubic on the six points with the first repeated at the end "
        f"(seven points, first = last) starts at {_vec(np.round(repeated(a), 4))} and "
        f"ends at {_vec(np.round(repeated(b), 4))}: <b class='value'>a gap of "
        f"{gap:.4g}</b>, not closed. The notes' closed curve, "
        "<code>BSpline.closed(p, 3)</code>, has "
        f"{closed.n_control} = {len(six)} + {p} control points: the six, with {p} of "
        "them wrapped around.</p>"
        + page.verdict(
            "first = last does not close a periodic curve; wrapping degree points does",
            gap > 0.1 and seam <= 1e-12 and wraps,
            f"gap {gap:.3g} with first = last; seam {seam:.1e} of the closed curve, whose "
            f"first {p} control points repeat as its last {p}",
        )
        + f"<p>Typed in, such a curve is recognised:</p><pre>{_esc(named)}</pre>"
    )


def _erratum_stray_sum(page: _Page) -> str:
    total = sum(
        (f.pieces[0].polynomial for f in symbolic.basis_pieces([0, 0, 0, 1, 1, 1], 2)),
        Polynomial(()),
    )
    return (
        "<p>The exercise needs no such term: its three functions sum to exactly "
        f"<b class='value'>{_finish(render_poly(total, _HTML))}</b>.</p>"
        + page.exact(
            f"{page.N(0, 2)} + {page.N(1, 2)} + {page.N(2, 2)} = 1",
            total == Polynomial((1,)),
            "the exact sum of the degree 2 exercise's functions",
        )
    )


#: What the tour measures for each erratum of :data:`knotwork.notes.errata.ERRATA`.
_ERRATUM_MEASURES: dict[str, Callable[[_Page], str]] = {
    "knot-count": _erratum_knot_count,
    "periodic-knots": _erratum_periodic_knots,
    "closed-span": _erratum_closed_span,
    "domain": _erratum_domain,
    "end-tangent": _erratum_end_tangent,
    "continuity": _erratum_continuity,
    "closed-curve": _erratum_closed_curve,
    "stray-sum": _erratum_stray_sum,
}


def _section_errata(page: _Page) -> str:
    items = [
        f'<li id="{e.anchor}"><p><b>{e.label}.</b> The notes: &ldquo;{_text(e.notes)}&rdquo;. '
        f"<b>What holds:</b> {_text(e.correction)}.</p>{_ERRATUM_MEASURES[e.key](page)}</li>"
        for e in errata.ERRATA
    ]
    return (
        "<p>Where the notes are wrong, and the value knotwork computes instead "
        "(<code>knotwork.notes.errata.ERRATA</code>, numbered as here).</p>"
        f'<ol class="errata">{"".join(items)}</ol>'
    )


_SECTIONS: tuple[tuple[str, str, Callable[[_Page], str]], ...] = (
    ("bernstein", "1. Bezier curves in Bernstein form", _section_bernstein),
    ("de-casteljau", "2. De Casteljau's algorithm", _section_de_casteljau),
    ("bezier-properties", "3. Properties of Bezier curves", _section_bezier_properties),
    ("why-bsplines", "4. Why B-splines", _section_why),
    ("definitions", "5. Definitions", _section_definitions),
    ("knot-vectors", "6. Types of knot vectors", _section_knot_types),
    ("cox-de-boor", "7. The Cox-de Boor recursion", _section_cox_de_boor),
    ("exercises", "8. The worked exercises, solved and checked", _section_exercises),
    ("periodic", "9. The periodic uniform cubic and its matrix", _section_periodic),
    ("bspline-properties", "10. Properties of B-splines", _section_bspline_properties),
    ("errata", "Errata", _section_errata),
)

#: The page's one statement of its notation, at the top.
_NOTATION_WORDS: dict[str, str] = {
    "order": "Notation: as in the notes, a B-spline's <b>order</b> k = degree + 1; "
    "N<sub>i,k</sub> is the basis function of order k (degree k &minus; 1), on every line "
    "and in every figure of this page (<code>knotwork tour --notation degree</code> writes "
    "the page by degree).",
    "degree": "Notation: by <b>degree</b> p, as knotwork's API and The NURBS Book; "
    "N<sub>i,p</sub> is the basis function of degree p (the notes' order k = p + 1), on "
    "every line and in every figure of this page (<code>knotwork tour</code> writes it in "
    "the notes' order notation).",
}

# The page's style sheet, a real file shipped beside this module (package data).
_STYLE = resources.files("knotwork.notes").joinpath("tour.css").read_text(encoding="utf-8")


def build_tour(notation: Notation = "order", studio: str = STUDIO_URL) -> Tour:
    """Compute every section of the tour and return the page with its checks.

    Parameters
    ----------
    notation : {"order", "degree"}, optional
        How the page names a basis function: by the notes' order ``k`` (``N_{i,k}``,
        the default) or by degree ``p`` (``N_{i,p}``), in the text and every figure.
    studio : str, optional
        Where the studio runs: each figure links to ``studio?preset=NAME``
        (``knotwork studio --port 8765`` serves the default).

    Returns
    -------
    Tour
        ``html`` is the whole page (one self-contained document); ``checks`` every
        measured claim on it, in order; ``passed`` whether all of them held.

    Raises
    ------
    ModuleNotFoundError
        Without matplotlib (``pip install 'knotwork[plot]'``), which draws the figures.
    """
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise ModuleNotFoundError(
            "the tour draws its figures with matplotlib, which is not installed: "
            "pip install 'knotwork[plot]' (or pip install matplotlib)",
            name="matplotlib",
        ) from None
    nt = check_notation(notation)
    start = time.perf_counter()
    page = _Page(nt, studio)
    bodies = []
    for anchor, title, build in _SECTIONS:
        page.current = title
        try:
            body = build(page)
        except Exception as exc:  # a broken section must show, not hide the others
            body = page.verdict(
                "the section could not be computed",
                False,
                _esc(f"{type(exc).__name__}: {exc}"),
            )
        bodies.append(f'<section id="{anchor}"><h2>{_esc(title)}</h2>{body}</section>')
    seconds = time.perf_counter() - start
    checks = tuple(page.checks)
    n_fail = sum(1 for c in checks if not c.passed)
    verdict = (
        f"All {len(checks)} checks passed."
        if n_fail == 0
        else f"{n_fail} of {len(checks)} checks FAILED."
    )
    cls = "pass" if n_fail == 0 else "fail"
    toc = "".join(
        f'<li><a href="#{anchor}">{_esc(title)}</a></li>' for anchor, title, _ in _SECTIONS
    )
    document = (
        "<!DOCTYPE html>\n"
        '<html lang="en"><head><meta charset="utf-8">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        "<title>knotwork: the notes, made executable</title>"
        f"<style>{_STYLE}</style></head><body><main>"
        '<header class="top"><h1>Bezier vs B-Spline, made executable</h1>'
        "<p>The lecture notes &ldquo;Bezier vs B-Spline&rdquo;, in order, computed by "
        f"knotwork {_esc(__version__)}: every formula derived exactly, every exercise "
        "solved and checked against the float core, every property measured, every "
        "figure drawn, and the notes' errata with the right values.</p>"
        f'<p class="notation">{_NOTATION_WORDS[nt]}</p>'
        f'<p class="summary {cls}">{verdict} Computed in {seconds:.1f} s.</p>'
        f'<nav class="toc"><ol>{toc}</ol></nav></header>'
        + "".join(bodies)
        + "<footer>Written by <code>knotwork tour</code>. One file: the figures are inline "
        "SVG, the mathematics plain HTML; it needs no network and no JavaScript.</footer>"
        "</main></body></html>\n"
    )
    return Tour(document, checks, seconds)


def write_tour(out: str | Path = DEFAULT_DIR, notation: Notation = "order") -> tuple[Path, Tour]:
    """Write the tour to ``out/index.html`` (the folder is created) and return its path.

    Parameters
    ----------
    out : str or Path, optional
        The folder, ``./knotwork-tour`` by default.
    notation : {"order", "degree"}, optional
        As in :func:`build_tour`.

    Returns
    -------
    (Path, Tour)
        The absolute path of ``index.html``, and the page with its checks.
    """
    tour = build_tour(notation)
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    path = (folder / "index.html").resolve()
    path.write_text(tour.html, encoding="utf-8")
    return path, tour
