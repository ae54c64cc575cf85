"""The tour in a real browser (Playwright on Debian's chromium): its figures can be read
and its equations fit a phone.

Every figure's text is real SVG ``<text>`` (``svg.fonttype = "none"``), so the browser
measures each label as it draws it: no two labels of a figure may overprint, and no
legend may cover a label. At 375 px wide (a phone) no element may be wider than the
viewport and no equation block may scroll sideways.

Skipped only when ``/usr/bin/chromium`` is absent (``apt-get install chromium``).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = Path("/usr/bin/chromium")
if not CHROMIUM.exists():
    pytest.skip("Debian's chromium is not installed at /usr/bin/chromium", allow_module_level=True)
pytest.importorskip("matplotlib")

from playwright.sync_api import Browser, sync_playwright  # noqa: E402

from knotwork.notes.tour import write_tour  # noqa: E402

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"]
ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts" / "tour"

# Each figure's text boxes, and the boxes of its legends (a legend's own texts excluded).
_BOXES = """
() => [...document.querySelectorAll("figure")].map((fig) => {
  const box = (el) => { const r = el.getBoundingClientRect();
    return {x0: r.left, x1: r.right, y0: r.top, y1: r.bottom}; };
  const legends = [...fig.querySelectorAll("svg g[id*='legend_']")]
    .filter((g) => !g.parentElement.closest("g[id*='legend_']"));
  const texts = [...fig.querySelectorAll("svg text")]
    .filter((t) => t.textContent.trim() !== "")
    .map((t) => ({text: t.textContent.replace(/\\s+/g, ""), box: box(t),
                  legend: legends.findIndex((g) => g.contains(t))}));
  return {id: fig.id, texts, legends: legends.map((g) => box(g.querySelector("path") || g))};
})
"""


def _overlap(a: dict[str, float], b: dict[str, float], slack: float = 1.0) -> bool:
    """Whether two boxes share more than ``slack`` pixels in both directions."""
    w = min(a["x1"], b["x1"]) - max(a["x0"], b["x0"])
    h = min(a["y1"], b["y1"]) - max(a["y0"], b["y0"])
    return w > slack and h > slack


@pytest.fixture(scope="module")
def page_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path, tour = write_tour(tmp_path_factory.mktemp("tour"))
    assert tour.passed
    return path


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    playwright = sync_playwright().start()
    try:  # stopping Playwright closes the browser it launched
        yield playwright.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
    finally:
        playwright.stop()


def _figures(browser: Browser, path: Path) -> list[dict[str, Any]]:
    page = browser.new_page(viewport={"width": 1100, "height": 900})
    page.goto(path.as_uri())
    figures: list[dict[str, Any]] = page.evaluate(_BOXES)
    page.close()
    return figures


def test_no_two_labels_of_a_figure_overprint(browser: Browser, page_path: Path) -> None:
    figures = _figures(browser, page_path)
    assert len(figures) >= 12
    clashes = []
    for fig in figures:
        texts = fig["texts"]
        assert texts, fig["id"]  # real <text>, not glyph paths
        for i, a in enumerate(texts):
            for b in texts[i + 1 :]:
                if _overlap(a["box"], b["box"]):
                    clashes.append((fig["id"], a["text"], b["text"]))
    assert clashes == []


def test_no_legend_covers_a_label(browser: Browser, page_path: Path) -> None:
    covered = []
    for fig in _figures(browser, page_path):
        for k, legend in enumerate(fig["legends"]):
            for t in fig["texts"]:
                if t["legend"] != k and _overlap(legend, t["box"]):
                    covered.append((fig["id"], k, t["text"]))
    assert covered == []


def test_the_overlap_measure_sees_an_overlap() -> None:
    # The measure itself, on boxes whose overlap is known: 4 x 4 px shared, then none.
    a = {"x0": 0.0, "x1": 10.0, "y0": 0.0, "y1": 10.0}
    assert _overlap(a, {"x0": 6.0, "x1": 20.0, "y0": 6.0, "y1": 20.0})
    assert not _overlap(a, {"x0": 10.0, "x1": 20.0, "y0": 0.0, "y1": 10.0})


_WIDE = """
(width) => {
  const out = [];
  for (const el of document.querySelectorAll("main *")) {
    const r = el.getBoundingClientRect();
    if (r.width > 0 && r.right > width + 0.5) out.push(el.tagName + "." + el.className);
  }
  const scrolls = [...document.querySelectorAll(".result, .eqs, .cases, .matrixeq, details")]
    .filter((el) => el.scrollWidth > el.clientWidth + 1)
    .map((el) => el.tagName + "." + el.className + ": " + el.textContent.slice(0, 60));
  return {page: document.documentElement.scrollWidth, wide: out.slice(0, 20), scrolls};
}
"""


def test_equations_do_not_clip_at_phone_width(browser: Browser, page_path: Path) -> None:
    page = browser.new_page(viewport={"width": 375, "height": 800})
    page.goto(page_path.as_uri())
    for details in page.query_selector_all("details"):
        details.evaluate("(d) => { d.open = true; }")
    found = page.evaluate(_WIDE, 375)
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "phone.png"), full_page=False)
    page.close()
    assert found["page"] <= 375, found
    assert found["wide"] == [], found
    assert found["scrolls"] == [], found
