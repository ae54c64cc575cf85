"""The studio in a real browser: Playwright driving Debian's chromium.

The server runs in a thread on a free loopback port; each test opens the page, acts
as a person would (drag, type, slide, save, load) and checks what the page draws.
Screenshots go to ``tests/artifacts/studio/`` (ignored by git, kept by CI as
artefacts) and are meant to be looked at.

Skipped only when ``/usr/bin/chromium`` is absent (``apt-get install chromium``);
``playwright install`` is never needed: the browser is Debian's.
"""

from __future__ import annotations

import json
import re
import statistics
import threading
import time
import urllib.parse
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = Path("/usr/bin/chromium")
if not CHROMIUM.exists():
    pytest.skip(
        "Debian's chromium is not installed at /usr/bin/chromium (apt-get install chromium)",
        allow_module_level=True,
    )

import numpy as np  # noqa: E402
import uvicorn  # noqa: E402
from playwright.sync_api import Browser, Page, sync_playwright  # noqa: E402

import knotwork as kw  # noqa: E402
from knotwork.studio.server import create_app, listen  # noqa: E402

ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts" / "studio"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"]
NUMBER = re.compile(r"-?\d+(?:\.\d+)?")


@pytest.fixture(scope="module")
def base_url() -> Iterator[str]:
    sock = listen()  # TCP_NODELAY on its connections: no 40 ms delayed-ACK stalls
    port = sock.getsockname()[1]
    config = uvicorn.Config(
        create_app(), log_level="warning", lifespan="off", ws="none", http="h11", access_log=False
    )
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    url = f"http://127.0.0.1:{port}/"
    for _ in range(100):
        try:
            with urllib.request.urlopen(url + "api/health", timeout=2):
                break
        except OSError:
            time.sleep(0.05)
    yield url
    server.should_exit = True
    thread.join(timeout=10)
    sock.close()


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser: Browser, base_url: str) -> Iterator[Page]:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    context = browser.new_context(viewport={"width": 1400, "height": 900}, accept_downloads=True)
    pg = context.new_page()
    errors: list[str] = []
    elsewhere: list[str] = []
    pg.on("pageerror", lambda exc: errors.append(str(exc)))
    # offline: the page asks nothing of any host but the studio's own
    pg.on(
        "request",
        lambda req: (
            None if req.url.startswith((base_url, "data:", "blob:")) else elsewhere.append(req.url)
        ),
    )
    _open(pg, base_url)
    yield pg
    context.close()
    assert not errors, errors
    assert not elsewhere, elsewhere


def _open(pg: Page, url: str) -> None:
    pg.goto(url)
    pg.wait_for_selector("body[data-ready='1']", timeout=15_000)
    _settle(pg)


def _settle(pg: Page) -> None:
    """Waits until no request of the page is in flight or queued."""
    pg.wait_for_function("() => !window.studio.state.inflight && !window.studio.state.queued")
    pg.wait_for_timeout(50)


def _state(pg: Page, expr: str) -> Any:
    return pg.evaluate(f"() => {{ const S = window.studio.state; return {expr}; }}")


def _path_points(pg: Page) -> list[str]:
    d = pg.get_attribute("#curve-path", "d") or ""
    return [p.strip() for p in re.split(r"[ML]", d) if p.strip()]


def _shot(pg: Page, name: str) -> None:
    pg.screenshot(path=str(ARTIFACTS / f"{name}.png"))


def _centre(pg: Page, selector: str) -> tuple[float, float]:
    box = pg.locator(selector).bounding_box()
    assert box is not None, selector
    return box["x"] + box["width"] / 2, box["y"] + box["height"] / 2


def _drag(pg: Page, selector: str, dx: float, dy: float, steps: int = 12) -> None:
    x, y = _centre(pg, selector)
    pg.mouse.move(x, y)
    pg.mouse.down()
    for k in range(1, steps + 1):
        pg.mouse.move(x + dx * k / steps, y + dy * k / steps)
        pg.wait_for_timeout(16)
    pg.mouse.up()
    _settle(pg)


def _hash_url(base_url: str, curve: dict[str, Any]) -> str:
    return base_url + "#" + urllib.parse.quote(json.dumps({"curve": curve}))


# --------------------------------------------------------------------------------------


def test_drag_moves_the_curve_only_inside_the_influenced_interval(page: Page) -> None:
    before = _path_points(page)
    u = _state(page, "S.resp.curve.u")
    knots = _state(page, "S.resp.knots.values")
    p, i = _state(page, "S.resp.degree"), 3
    assert len(before) == len(u)
    _drag(page, f'circle.cp[data-index="{i}"]', 60, -90)
    after = _path_points(page)
    assert _state(page, "S.resp.curve.u") == u  # the sampling grid does not move
    assert _state(page, "S.model.selected") == i
    lo, hi = knots[i], knots[i + p + 1]
    inside = [k for k, x in enumerate(u) if lo <= x < hi]
    outside = [k for k, x in enumerate(u) if not lo <= x < hi]
    assert outside and inside
    assert [before[k] for k in outside] == [after[k] for k in outside]
    assert sum(before[k] != after[k] for k in inside) > len(inside) // 2
    # the influenced interval is shown: on the curve and in the basis panel
    assert _state(page, "S.resp.influence.intervals") == [[lo, hi]]
    assert page.locator("#layer-influence path.influence").count() == 1
    assert page.locator("rect.influence-band").count() == 1
    assert "[0, 4)" in page.inner_text("#influence-info")
    assert re.search(r"moving p3", page.inner_text("#influence-info"))
    _shot(page, "drag")


def test_add_and_delete_points(page: Page) -> None:
    n = _state(page, "S.model.control_points.length")
    box = page.locator("#view").bounding_box()
    assert box is not None
    page.mouse.dblclick(box["x"] + box["width"] - 60, box["y"] + 60)
    _settle(page)
    assert _state(page, "S.model.control_points.length") == n + 1
    assert page.locator("circle.cp").count() == n + 1
    assert _state(page, "S.resp.knots.values.length") == n + 1 + 3 + 1
    page.keyboard.press("Delete")
    _settle(page)
    assert _state(page, "S.model.control_points.length") == n
    page.locator('circle.cp[data-index="0"]').click()
    _settle(page)
    page.click("#delete-point")
    _settle(page)
    assert _state(page, "S.model.control_points.length") == n - 1


def test_change_the_degree_and_an_invalid_one(page: Page) -> None:
    page.fill("#degree", "2")
    page.dispatch_event("#degree", "change")
    _settle(page)
    assert _state(page, "S.resp.degree") == 2
    assert page.locator("#layer-construction g.level").count() == 3
    assert _state(page, "S.resp.knots.values.length") == 8 + 2 + 1
    before = _path_points(page)
    page.fill("#degree", "9")
    page.dispatch_event("#degree", "change")
    _settle(page)
    error = page.inner_text("#degree-error")
    assert "degree 9 needs at least 10 control points" in error
    assert _path_points(page) == before  # the last valid curve stays
    assert _state(page, "S.model.degree") == 2
    assert page.input_value("#degree") == "9"  # the edit is kept to be fixed
    _shot(page, "degree-error")
    # the curve still answers while the error shows
    _drag(page, 'circle.cp[data-index="5"]', -30, 40)
    assert _path_points(page) != before
    page.fill("#degree", "4")
    page.dispatch_event("#degree", "change")
    _settle(page)
    assert page.inner_text("#degree-error") == ""
    assert _state(page, "S.resp.degree") == 4


def test_type_an_invalid_knot_vector_and_the_curve_stays(page: Page) -> None:
    page.select_option("#knot-type", "custom")
    _settle(page)
    assert _state(page, "S.model.knot_type") == "custom"
    before = _path_points(page)
    page.fill("#knots", "0, 0, 0, 0, 1, 0.5, 3, 4, 5, 5, 5, 5")
    page.press("#knots", "Enter")
    _settle(page)
    assert "non-decreasing" in page.inner_text("#knots-error")
    assert _path_points(page) == before
    assert "invalid" in (page.get_attribute("#knots", "class") or "")
    _shot(page, "knots-error")
    page.fill("#knots", "0, 0, 0, 0, 1, 1, 1, 1")
    page.press("#knots", "Enter")
    _settle(page)
    assert "knots must number n_control + degree + 1 = 8 + 3 + 1 = 12" in page.inner_text(
        "#knots-error"
    )
    page.fill("#knots", "0, 0, 0, 0, abc, 2, 3, 4, 5, 5, 5, 5")
    page.press("#knots", "Enter")
    _settle(page)
    assert "knots.4" in page.inner_text("#knots-error")
    assert _path_points(page) == before
    page.fill("#knots", "0, 0, 0, 0, 0.5, 2, 3, 4.5, 5, 5, 5, 5")
    page.press("#knots", "Enter")
    _settle(page)
    assert page.inner_text("#knots-error") == ""
    assert _state(page, "S.resp.knots.values") == [0, 0, 0, 0, 0.5, 2, 3, 4.5, 5, 5, 5, 5]
    assert _path_points(page) != before


def test_drag_a_knot_on_the_knot_line(page: Page) -> None:
    knots = _state(page, "S.resp.knots.values")
    assert page.locator("text.multiplicity").count() == 2  # 0 and 5, four times each
    # drag knot 5 (u = 2) onto knot 4 (u = 1): a double knot
    x4, _ = _centre(page, 'circle.knot[data-index="4"]')
    x5, _ = _centre(page, 'circle.knot[data-index="5"]')
    _drag(page, 'circle.knot[data-index="5"]', x4 - x5 + 1, 0)
    new = _state(page, "S.resp.knots.values")
    assert _state(page, "S.model.knot_type") == "custom"
    assert new[5] == new[4] == 1.0 and new[:4] == knots[:4] and new[6:] == knots[6:]
    assert _state(page, "S.resp.knots.multiplicities") == [4, 2, 1, 1, 4]
    assert page.locator("text.multiplicity").count() == 3
    # and further right, between its neighbours
    _drag(page, 'circle.knot[data-index="7"]', 40, 0)
    moved = _state(page, "S.resp.knots.values")
    assert 3.0 < moved[7] < 5.0 and moved == sorted(moved)
    assert page.input_value("#knots").startswith("0, 0, 0, 0, 1, 1, 3,")
    _shot(page, "knot-drag")


def test_u_slider_draws_the_construction(page: Page) -> None:
    page.fill("#u", "0.8")
    _settle(page)
    p = _state(page, "S.resp.degree")
    levels = page.locator("#layer-construction g.level")
    assert levels.count() == p + 1
    assert [levels.nth(k).locator("circle").count() for k in range(p + 1)] == [4, 3, 2, 1]
    assert page.inner_text("#u-value") == "u = 4"
    assert "de Boor, span 7" in page.inner_text("#span-info")
    point = _state(page, "S.resp.construction.point")
    curve = kw.BSpline.clamped(_state(page, "S.model.control_points"), 3)
    np.testing.assert_allclose(point, curve(4.0), rtol=1e-14)
    page.wait_for_function("() => document.querySelector('#poly').textContent.includes('span 7')")
    assert "for 4 <= u <= 5" in page.inner_text("#poly")
    assert page.locator("#span-highlight").count() == 1
    assert page.locator("path.basis-fn.active").count() == p + 1
    _shot(page, "construction-de-boor")
    # a Bezier curve: de Casteljau, one level per degree
    page.select_option("#kind", "bezier")
    _settle(page)
    page.fill("#u", "0.5")
    _settle(page)
    assert page.locator("#layer-construction g.level").count() == 8
    assert "de Casteljau" in page.inner_text("#span-info")
    assert page.is_disabled("#degree")
    _shot(page, "construction-de-casteljau")


def test_save_and_reload_a_file(page: Page, tmp_path: Path) -> None:
    page.fill("#u", "0.6")
    _settle(page)
    original = _path_points(page)
    points = _state(page, "S.model.control_points")
    with page.expect_download() as info:
        page.click("#save")
    saved = ARTIFACTS / "saved.json"
    info.value.save_as(saved)
    assert info.value.suggested_filename == "curve.json"
    curve = kw.load(saved)  # the knotwork save format
    assert curve.control_points.tolist() == points
    _drag(page, 'circle.cp[data-index="2"]', 80, 80)
    assert _path_points(page) != original
    page.set_input_files("#file", str(saved))
    page.wait_for_function("() => window.studio.state.source === 'saved.json'")
    _settle(page)
    assert _state(page, "S.model.control_points") == points
    assert _state(page, "S.resp.curve.points") == curve(_state(page, "S.resp.curve.u")).tolist()
    # a bad file: the error shows and the curve stays
    bad = tmp_path / "bad.json"
    bad.write_text('{"degree": 3, "knots": [0, 1, 2], "control_points": [[0, 0]]}')
    kept = _path_points(page)
    page.set_input_files("#file", str(bad))
    page.wait_for_function("() => document.querySelector('#file-error').textContent !== ''")
    assert "bad.json" in page.inner_text("#file-error")
    assert _path_points(page) == kept
    _shot(page, "loaded")


def test_the_url_carries_the_state(page: Page, browser: Browser, base_url: str) -> None:
    page.select_option("#knot-type", "unclamped")
    _settle(page)
    page.fill("#u", "0.25")
    _settle(page)
    page.locator('#layers input[data-layer="hull"]').uncheck()
    _settle(page)
    url = page.url
    assert "#" in url
    shared = json.loads(urllib.parse.unquote(url.split("#", 1)[1]))
    assert shared["curve"]["knot_type"] == "unclamped" and shared["hidden"] == ["hull"]
    other = browser.new_page(viewport={"width": 1400, "height": 900})
    try:
        _open(other, url)
        assert _state(other, "S.model.knot_type") == "unclamped"
        assert _state(other, "S.model.t") == 0.25
        assert other.get_attribute("#layer-hull", "display") == "none"
        assert _path_points(other) == _path_points(page)
        _open(other, base_url + "#not-json")
        assert "not readable" in other.inner_text("#general-error")
        assert _state(other, "S.model.control_points.length") == 8  # the default opens
    finally:
        other.close()


def test_layers_toggle(page: Page) -> None:
    for layer in ("construction", "segments", "basis", "polynomial"):
        page.locator(f'#layers input[data-layer="{layer}"]').uncheck()
    _settle(page)
    assert page.get_attribute("#layer-construction", "display") == "none"
    assert page.get_attribute("#layer-segments", "display") == "none"
    assert page.locator("path.basis-fn").count() == 0
    assert page.is_hidden("#polynomial-panel")
    _shot(page, "layers-off")
    for layer in ("construction", "segments", "basis", "polynomial"):
        page.locator(f'#layers input[data-layer="{layer}"]').check()
    _settle(page)
    assert page.get_attribute("#layer-construction", "display") == "inline"


def test_closed_curve_and_weights_note(page: Page) -> None:
    page.select_option("#knot-type", "closed")
    _settle(page)
    assert _state(page, "S.resp.periodic") is True
    assert (page.get_attribute("#polygon-path", "d") or "").endswith("Z")
    page.locator('circle.cp[data-index="7"]').click()
    _settle(page)
    assert len(_state(page, "S.resp.influence.intervals")) == 2  # wraps around
    assert not page.is_disabled("#pw")
    assert "knotwork.NURBS" in page.inner_text("#weight-note")
    _shot(page, "closed")


def test_weights_make_a_nurbs(page: Page) -> None:
    before = _path_points(page)
    page.locator('circle.cp[data-index="2"]').click()
    _settle(page)
    page.fill("#pw", "6")
    page.dispatch_event("#pw", "change")
    _settle(page)
    assert _state(page, "S.model.weights") == [1, 1, 6, 1, 1, 1, 1, 1]
    assert _state(page, "S.resp.basis.rational") is True
    after = _path_points(page)
    assert after != before
    spec = _state(page, "S.model")
    curve = kw.NURBS(
        _state(page, "S.resp.knots.values"),
        spec["control_points"],
        weights=spec["weights"],
        degree=3,
    )
    np.testing.assert_allclose(
        _state(page, "S.resp.curve.points"), curve(_state(page, "S.resp.curve.u")), atol=1e-13
    )
    page.fill("#pw", "-1")
    page.dispatch_event("#pw", "change")
    _settle(page)
    assert "positive" in page.inner_text("#weights-error")
    assert _path_points(page) == after
    _shot(page, "weights")


def test_export_svg_and_png(page: Page) -> None:
    with page.expect_download() as info:
        page.click("#export-svg")
    svg_path = ARTIFACTS / "export.svg"
    info.value.save_as(svg_path)
    text = svg_path.read_text()
    assert text.startswith("<svg") and 'id="curve-path"' in text and "basis-fn" in text
    with page.expect_download() as info:
        page.click("#export-png")
    png_path = ARTIFACTS / "export.png"
    info.value.save_as(png_path)
    data = png_path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_round_trip_of_a_drag_with_100_points(page: Page, base_url: str) -> None:
    """The round trip of /api/curve while dragging one of 100 control points, measured
    in the browser (fetch to drawn): reported, never asserted against a time."""
    pts = [[i * 0.25, round(float(np.sin(i * 0.35)) * 3, 3)] for i in range(100)]
    _open(page, _hash_url(base_url, {"control_points": pts, "degree": 3, "t": 0.5}))
    assert _state(page, "S.model.control_points.length") == 100
    page.evaluate("() => { window.studio.state.timings.length = 0; }")
    x, y = _centre(page, 'circle.cp[data-index="50"]')
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 121):
        page.mouse.move(x + 80 * np.sin(k / 10), y + 40 * np.cos(k / 7))
        page.wait_for_timeout(8)
    page.mouse.up()
    _settle(page)
    timings = _state(page, "S.timings")
    drags = [t for t in timings if t["points"] == 100][1:]  # the first carries the basis
    assert len(drags) >= 20
    # the same requests without the test driver's mouse events competing for the CPU:
    # 60 drag steps proposed one after the other by the page itself
    steps = page.evaluate(
        """async () => {
          const S = window.studio.state;
          S.timings.length = 0;
          for (let k = 0; k < 60; k++) {
            const spec = JSON.parse(JSON.stringify(S.model));
            const [x, y] = spec.control_points[50];
            spec.control_points[50] = [x + 0.01 * Math.sin(k), y + 0.01 * Math.cos(k)];
            await window.studio.propose(spec, "control_points", {transient: true});
          }
          return S.timings.slice();
        }"""
    )
    assert len(steps) == 60

    def median(rows: list[dict[str, float]], key: str) -> float:
        return round(statistics.median(r[key] for r in rows), 2)

    report = {
        "control_points": 100,
        "mouse_drag": {
            "requests": len(drags),
            "median_round_trip_ms": median(drags, "rtt"),
            "median_draw_ms": median(drags, "draw"),
            "median_server_ms": median(drags, "server"),
        },
        "page_steps": {
            "requests": len(steps),
            "median_round_trip_ms": median(steps, "rtt"),
            "median_draw_ms": median(steps, "draw"),
            "median_server_ms": median(steps, "server"),
            "p90_round_trip_ms": round(sorted(s["rtt"] for s in steps)[54], 2),
        },
        "median_response_bytes": int(statistics.median(t["bytes"] for t in drags)),
    }
    (ARTIFACTS / "round-trip.json").write_text(json.dumps(report, indent=2) + "\n")
    print("\nstudio drag round trip, 100 control points:", json.dumps(report))
    _shot(page, "drag-100-points")
