"""``knotwork tour``: one self-contained, well-formed HTML page that walks the notes.

The page is written once per module, through the command line, and inspected with
:mod:`html.parser`: well-formed, nothing fetched from outside (only in-page anchors),
every figure an inline ``<svg>``, every exercise marked passed, the errata with the
right values (SEED-NOTES: nine knots for degree 3 on five points, 0 .. 7 for the
periodic cubic on four).
"""

from __future__ import annotations

import contextlib
import io
import re
import sys
import time
from html.parser import HTMLParser
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")

from knotwork.cli import build_parser, main
from knotwork.notes import errata, explain, symbolic
from knotwork.notes.presets import PRESETS
from knotwork.notes.tour import DEFAULT_DIR, to_html

VOID = {"meta", "br", "hr", "img", "input", "link", "wbr", "col", "source", "area", "base"}


class _Page(HTMLParser):
    """Checks nesting and collects what the tests look at."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.links: list[tuple[str, str, str]] = []  # (tag, attribute, value)
        self.tags: dict[str, int] = {}
        self.ids: list[str] = []
        self.exercises: list[dict[str, str]] = []
        self.sections: list[str] = []
        self.text_by_section: dict[str, list[str]] = {}
        self._section_stack: list[str] = []

    def _attrs(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags[tag] = self.tags.get(tag, 0) + 1
        for name, value in attrs:
            if name in ("href", "src", "xlink:href", "action", "data", "poster", "srcset"):
                self.links.append((tag, name, value or ""))
            if name == "id" and value:
                self.ids.append(value)
            if name == "style" and value and "url(" in value:
                self.links.extend(("style", "url", u) for u in re.findall(r"url\(([^)]*)\)", value))

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self._attrs(tag, attrs)
        d = {k: v or "" for k, v in attrs}
        if tag == "section":
            classes = d.get("class", "").split()
            if "exercise" in classes:
                self.exercises.append(d)
            self._section_stack.append(d.get("id", ""))
            if d.get("id"):
                self.sections.append(d["id"])
        if tag not in VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self._attrs(tag, attrs)

    def handle_endtag(self, tag: str) -> None:
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes <{self.stack[-1] if self.stack else None}>")
            return
        self.stack.pop()
        if tag == "section":
            self._section_stack.pop()

    def handle_data(self, data: str) -> None:
        for sid in self._section_stack:
            self.text_by_section.setdefault(sid, []).append(data)

    def section_text(self, sid: str) -> str:
        return re.sub(r"\s+", " ", "".join(self.text_by_section.get(sid, [])))


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str, int, float]:
    out = tmp_path_factory.mktemp("tour")
    buf = io.StringIO()
    start = time.process_time()  # CPU time: a busy machine must not fail the test
    with contextlib.redirect_stdout(buf):
        status = main(["tour", "--out", str(out)])
    seconds = time.process_time() - start
    return out, buf.getvalue(), status, seconds


@pytest.fixture(scope="module")
def page(written: tuple[Path, str, int, float]) -> tuple[str, _Page]:
    out = written[0]
    text = (out / "index.html").read_text(encoding="utf-8")
    parser = _Page()
    parser.feed(text)
    parser.close()
    return text, parser


def test_the_command_writes_one_file_and_prints_its_path(
    written: tuple[Path, str, int, float],
) -> None:
    out, printed, status, _ = written
    assert status == 0
    assert printed.strip() == str((out / "index.html").resolve())
    assert [p.name for p in out.iterdir()] == ["index.html"]


def test_without_matplotlib_the_command_says_what_to_install(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    assert main(["tour", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("knotwork: error: ") and "knotwork[plot]" in err
    assert not (tmp_path / "out").exists()


def test_default_folder() -> None:
    assert DEFAULT_DIR == "knotwork-tour"
    assert build_parser().parse_args(["tour"]).out == "knotwork-tour"


def test_well_formed(page: tuple[str, _Page]) -> None:
    text, parser = page
    assert text.startswith("<!DOCTYPE html>")
    assert parser.errors == []
    assert parser.stack == []
    assert len(parser.ids) == len(set(parser.ids)), "ids must be unique across the figures"
    assert "\ue000" not in text and "\ue001" not in text


STUDIO_LINK = re.compile(r"^http://127\.0\.0\.1:8765/#preset=([a-z0-9.-]+)$")


def test_nothing_external(page: tuple[str, _Page]) -> None:
    text, parser = page
    for tag, _attr, value in parser.links:
        # In-page anchors, and the links to the local studio's presets (never fetched).
        assert value.startswith("#") or (tag == "a" and STUDIO_LINK.match(value)), value
    for tag in ("script", "link", "img", "iframe", "object", "embed"):
        assert tag not in parser.tags
    # The other URLs are the XML namespaces of the inline SVG (never fetched).
    urls = set(re.findall(r"https?://[^\s\"'<>)]+", text))
    urls = {u for u in urls if not STUDIO_LINK.match(u)}
    assert urls <= {"http://www.w3.org/2000/svg", "http://www.w3.org/1999/xlink"}


def test_every_figure_links_to_its_studio_preset(page: tuple[str, _Page]) -> None:
    text, _ = page
    figures = re.findall(r"<figure.*?</figure>", text, flags=re.S)
    for figure in figures:
        links = re.findall(r'<a class="live" href="([^"]+)"', figure)
        assert len(links) == 1, figure[-300:]
        assert STUDIO_LINK.match(links[0]), links[0]
        named = re.search(r'data-preset="([^"]+)"', figure)
        assert named and PRESETS[named.group(1)].url() == links[0]


def test_what_the_notes_have(page: tuple[str, _Page]) -> None:
    text, parser = page
    # The motivation: pieces joined by hand have kinks, the B-spline's pieces are C2.
    why = parser.section_text("why-bsplines")
    assert "joined by hand have kinks; the B-spline's Bezier pieces are C2: " in why
    # The degree 0 basis is drawn: N_{i,1} in the notes' order notation.
    assert re.search(r"<!-- \$N_\{2,1\}\$ -->", text)
    # Each exercise has a figure of its curve.
    for sid in ("ex-degree2-3points", "ex-degree1-4points", "ex-degree3-5points"):
        section = text[text.index(f'id="{sid}"') :]
        section = section[: section.index("</section>")]
        assert "<figure" in section and f'data-preset="{sid}"' in section, sid


def test_the_drawn_bezier_polygons_are_the_segments_own() -> None:
    # The uniform cubic's segment on P_{i-1} .. P_{i+2} has the Bezier points
    # (P_{i-1} + 4 P_i + P_{i+1}) / 6, (2 P_i + P_{i+1}) / 3, (P_i + 2 P_{i+1}) / 3,
    # (P_i + 4 P_{i+1} + P_{i+2}) / 6 (the notes' matrix M times the Bernstein change of
    # basis); the fourth segment of the clamped cubic on ten points is uniform (knots 1 .. 6).
    import numpy as np

    from knotwork import BSpline
    from knotwork.notes.presets import NECK

    p = np.array(NECK[:10], dtype=float)
    pieces = BSpline.clamped(p, 3).to_beziers()
    a, b, c, d = p[3], p[4], p[5], p[6]
    expected = [(a + 4 * b + c) / 6, (2 * b + c) / 3, (b + 2 * c) / 3, (b + 4 * c + d) / 6]
    assert np.allclose(pieces[3].control_points, expected, rtol=0, atol=1e-14)


def test_every_figure_is_inline_svg(page: tuple[str, _Page]) -> None:
    text, parser = page
    assert parser.tags.get("figure", 0) >= 12
    assert parser.tags.get("svg", 0) == parser.tags["figure"]
    for figure in re.findall(r"<figure.*?</figure>", text, flags=re.S):
        assert figure.count("<svg") == 1
        assert "viewBox" in figure
    assert "could not be drawn" not in text


def test_walks_the_notes_in_order(page: tuple[str, _Page]) -> None:
    _, parser = page
    top = [s for s in parser.sections if not s.startswith("ex-")]
    assert top == [
        "bernstein",
        "de-casteljau",
        "bezier-properties",
        "why-bsplines",
        "definitions",
        "knot-vectors",
        "cox-de-boor",
        "exercises",
        "periodic",
        "bspline-properties",
        "errata",
    ]


def test_every_check_passed(page: tuple[str, _Page]) -> None:
    text, _ = page
    assert re.search(r"All \d+ checks passed", text)
    assert 'class="check fail"' not in text
    assert "FAILED" not in text


def test_every_exercise_is_marked_passed(page: tuple[str, _Page]) -> None:
    _, parser = page
    ids = [e["id"] for e in parser.exercises]
    assert ids == [
        "ex-degree2-3points",
        "ex-degree1-4points",
        "ex-degree3-5points",
        "ex-degree1-5points",
    ]
    for exercise in parser.exercises:
        assert "passed" in exercise["class"].split(), exercise
        assert exercise["data-status"] == "passed"
    text = parser.section_text("ex-degree1-4points")
    # The notes' answer, as a student reads it (minus signs are typographic).
    assert "(2 \u2212 u) p1 + (u \u2212 1) p2" in text
    assert "for 1 \u2264 u < 2" in text


def test_errata_section(page: tuple[str, _Page]) -> None:
    _, parser = page
    text = parser.section_text("errata")
    assert "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in text
    assert "(0, 1, 2, 3, 4, 5, 6, 7)" in text
    assert (
        "knots must number n_control + degree + 1 = 5 + 3 + 1 = 9 (in the notes' notation" in text
    )
    assert "n (P1 \u2212 P0)" in text
    assert "C1" in text  # the double knot of a cubic: C^(p - r) = C^1


def test_errata_are_all_listed_once_and_fairly_attributed(page: tuple[str, _Page]) -> None:
    text, parser = page
    for e in errata.ERRATA:
        assert e.anchor in parser.ids, e.key
    section = parser.section_text("errata")
    # The continuity row quotes the notes' rule and gives the correction.
    assert "degree m has Cm\u22121 continuity" in section or "degree m has Cm-1" in section
    assert "Cp-r" in section.replace("\u2212", "-")
    # The two new errata: the domain holds on all of [u0, um] only for clamped knots (the
    # cubic's basis on 0 .. 7 sums to (1/2)^3 / 6 = 1/48 at u = 1/2, by (1.1) by hand), and
    # first = last points do not close a periodic curve.
    assert "u0 < u < um" in section and "(1/2) = 148" in section
    assert "first = last does not close a periodic curve" in section
    assert "(erratum E7 of the tour)" in section  # recognised where it is typed
    # E1 shows two different messages: the library's rule, then the courseware's name.
    pres = re.findall(r"<pre>(.*?)</pre>", text[text.index('id="erratum-1"') :], flags=re.S)
    core, named = pres[0], pres[1]
    assert core.startswith("KnotError: knots must number") and "erratum" not in core
    assert "notes' printed" in named and "E1" in named
    # Nowhere does the page credit the notes with knotwork's C^(p-r).
    assert "notes' C^(p-r)" not in text and "notes' Cp" not in section


def test_periodic_section_has_the_notes_matrix(page: tuple[str, _Page]) -> None:
    _, parser = page
    text = parser.section_text("periodic")
    assert "uniform_matrix(3) is the notes' M: identical" in text


def test_no_raw_latex_or_text_markup(page: tuple[str, _Page]) -> None:
    _, parser = page
    body = " ".join(parser.section_text(s) for s in parser.sections if not s.startswith("ex-"))
    for raw in ("\\frac", "$$", "\\le", "\\begin", "_{", "^{", "<="):
        assert raw not in body, raw


def test_to_html_renders_derivations() -> None:
    d = explain.basis([0, 0, 1, 2, 3, 3], 1, notation="order")
    out = to_html(d)
    assert "N<sub>1,2</sub>" in out
    assert '<span class="fr">' in out  # (1.1) as stacked fractions
    assert "&lt;" in out  # "0 <= u < 1", escaped
    assert "\\frac" not in out and "$" not in out
    matrix = to_html(symbolic.uniform_matrix(3))
    assert matrix.count("<tr>") == 4 + 1 + 4  # M, the row of powers, the column of points
    with pytest.raises(TypeError):
        to_html(object())  # type: ignore[arg-type]


def _svgs(text: str) -> list[str]:
    return re.findall(r"<svg.*?</svg>", text, flags=re.S)


def _basis_label_indices(text: str) -> set[int]:
    """The second index j of every N_{i,j} label drawn in the page's figures (matplotlib
    writes each label's source as a comment before its text)."""
    found = set()
    for svg in _svgs(text):
        found |= {int(j) for j in re.findall(r"<!-- \$N_\{\d+,(\d+)\}", svg)}
    return found


def test_one_notation_on_the_page(page: tuple[str, _Page], tmp_path: Path) -> None:
    text, _ = page
    # The triangle of a cubic (degrees 0 .. 3) is labelled by order k = 1 .. 4 ...
    assert _basis_label_indices(text) == {1, 2, 3, 4}
    assert text.count('class="notation"') == 1 and "order</b> k = degree + 1" in text
    # ... and by degree 0 .. 3 with --notation degree, text and figures alike.
    assert main(["tour", "--out", str(tmp_path), "--notation", "degree"]) == 0
    by_degree = (tmp_path / "index.html").read_text(encoding="utf-8")
    assert _basis_label_indices(by_degree) == {0, 1, 2, 3}
    assert "N<sub>0,3</sub>" in by_degree and "N<sub>0,4</sub>" not in by_degree
    assert "N<sub>0,4</sub>" in text


def test_figure_text_carries_no_raw_markup(page: tuple[str, _Page]) -> None:
    text, _ = page
    for svg in _svgs(text):
        for label in re.findall(r"<text[^>]*>([^<]*)</text>", svg):  # plain (non-math) text
            assert "_" not in label and "^" not in label, label


def test_the_knot_points_are_exact(page: tuple[str, _Page]) -> None:
    # The cubic on 8 points at u = 1 lies on span [1, 2) with N_1 = 1/4, N_2 = 7/12,
    # N_3 = 1/6 (Cox-de Boor by hand on 0,0,0,0,1,2,3,4,5,5,5,5): (1, 2)/4 + 7 (2, 3)/12 +
    # (4, 2)/6 = (25/12, 31/12).
    text, _ = page
    row = re.search(r"<tr><td><span class=\"m\">P\(1\)</span></td><td>(.*?)</td></tr>", text)
    assert row is not None
    fractions = re.findall(r'class="nu">(\d+)</span><span class="de">(\d+)<', row.group(1))
    assert fractions == [("25", "12"), ("31", "12")]
