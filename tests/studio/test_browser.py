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
from knotwork.notes import symbolic  # noqa: E402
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
    assert "for 4 <= u <= 5" in (page.text_content("#poly") or "")
    assert "for4≤u≤5" in _math_text(page, "#poly-global")  # the MathML says the same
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


# --------------------------------------------------------------------------------------
# Issue 15: curves drawn as they are, closed curves kept closed, errors that go, numbers
# --------------------------------------------------------------------------------------

SIX = [[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0], [4.0, 0.0], [5.0, 1.0], [6.0, 1.0]]
EIGHT = [*SIX, [7.0, 0.0]]


def _open_spec(pg: Page, base_url: str, spec: dict[str, Any]) -> None:
    """Opens the page on ``spec`` as a link would (the state in the URL's fragment)."""
    pg.goto("about:blank")
    _open(pg, base_url + "#" + urllib.parse.quote(json.dumps({"curve": spec})))


def _subpaths(d: str) -> list[list[tuple[float, float]]]:
    """The subpaths of an SVG path of M / L / l commands, as absolute screen points."""
    out: list[list[tuple[float, float]]] = []
    for command, x, y in re.findall(r"([MLl])\s*(-?[\d.]+),(-?[\d.]+)", d):
        if command == "M":
            out.append([(float(x), float(y))])
        elif command == "L":
            out[-1].append((float(x), float(y)))
        else:
            last = out[-1][-1]
            out[-1].append((last[0] + float(x), last[1] + float(y)))
    return out


def _screen(pg: Page, point: Any) -> tuple[float, float]:
    """Where the page draws the world point (its own view mapping)."""
    v = _state(pg, "S.view")
    return v["ox"] + v["scale"] * float(point[0]), v["oy"] - v["scale"] * float(point[1])


def _near(a: tuple[float, float], b: tuple[float, float], tol: float = 0.02) -> bool:
    return abs(a[0] - b[0]) <= tol and abs(a[1] - b[1]) <= tol


def test_degree_zero_draws_its_isolated_points_not_the_polygon(page: Page, base_url: str) -> None:
    points = SIX[:4]
    _open_spec(page, base_url, {"degree": 0, "control_points": points})
    curve = kw.BSpline.clamped(points, 0)
    # closed form: degree 0 is p_i on [u_i, u_{i+1}): four separate points, three jumps
    assert curve.breakpoints.tolist() == [0, 1, 2, 3, 4]
    paths = _subpaths(page.get_attribute("#curve-path", "d") or "")
    assert len(paths) == 4 == _state(page, "S.resp.pieces.length")
    for path, p in zip(paths, points):
        assert all(_near(q, _screen(page, p)) for q in path)  # a dot, not a line
    dots = page.locator("circle.isolated-point")
    assert dots.count() == 4
    for k, p in enumerate(points):
        cx = float(dots.nth(k).get_attribute("cx") or "nan")
        cy = float(dots.nth(k).get_attribute("cy") or "nan")
        assert _near((cx, cy), _screen(page, p))
    # each jump: the left limit p_{i-1} (open circle), the value p_i = P(u_i) (filled)
    lefts, rights = page.locator("circle.jump-left"), page.locator("circle.jump-right")
    assert lefts.count() == rights.count() == 3
    for j in range(3):
        u = float(lefts.nth(j).get_attribute("data-u") or "nan")
        left = [float(lefts.nth(j).get_attribute(a) or "nan") for a in ("data-x", "data-y")]
        right = [float(rights.nth(j).get_attribute(a) or "nan") for a in ("data-x", "data-y")]
        assert u == j + 1 and left == points[j] and right == points[j + 1]
        assert curve(u).tolist() == right
    _shot(page, "degree-0")


def test_a_knot_of_multiplicity_p_plus_1_leaves_a_gap(page: Page, base_url: str) -> None:
    knots = [0, 0, 0, 0, 1, 1, 1, 1, 5, 5, 5, 5]
    spec = {"degree": 3, "knot_type": "custom", "knots": knots, "control_points": EIGHT}
    _open_spec(page, base_url, spec)
    curve = kw.BSpline(knots, EIGHT, 3)
    paths = _subpaths(page.get_attribute("#curve-path", "d") or "")
    # two cubic Bezier pieces, not joined: P(1-) = p_3 (the first piece's end, closed
    # form of a clamped cubic), P(1) = p_4; the ends of the domain p_0 and p_7
    assert len(paths) == 2 == _state(page, "S.resp.pieces.length")
    assert _near(paths[0][0], _screen(page, EIGHT[0]))
    assert _near(paths[0][-1], _screen(page, EIGHT[3]))
    assert _near(paths[1][0], _screen(page, EIGHT[4]))
    assert _near(paths[1][-1], _screen(page, EIGHT[7]))
    assert curve(1.0).tolist() == EIGHT[4] and curve(5.0).tolist() == EIGHT[7]
    np.testing.assert_allclose(curve(1.0 - 1e-9), EIGHT[3], atol=1e-7)  # the left limit
    left = page.locator("circle.jump-left")
    assert left.count() == 1 and float(left.get_attribute("data-x") or "nan") == 3.0
    assert page.locator("text.jump-label").count() == 2
    assert "P(1⁻)" in (page.text_content("#layer-curve") or "")
    # the Bezier segments layer draws each span alone too
    assert page.locator("path.segment").count() == 2
    _shot(page, "discontinuous")


def test_a_closed_curve_stays_closed_through_knots_and_drags(page: Page) -> None:
    page.select_option("#knot-type", "closed")
    _settle(page)
    note = page.inner_text("#closed-note")
    assert "N_{0,k}((u - i) mod (n + 1))" in note and "wrapped" in note
    listed = page.input_value("#knots")
    assert len(listed.split(",")) == 8 + 2 * 3 + 1 == 15
    # typing the 15 knots the page lists is accepted, and the curve stays closed
    page.fill("#knots", listed)
    page.press("#knots", "Enter")
    _settle(page)
    assert page.inner_text("#knots-error") == ""
    assert _state(page, "S.model.knot_type") == "closed"
    assert _state(page, "S.resp.periodic") is True

    def closed_as_knotwork_says() -> None:
        knots = _state(page, "S.resp.knots.values")
        points = np.asarray(_state(page, "S.model.control_points"))
        wrapped = points[(np.arange(len(points) + 3) - 3) % len(points)]
        curve = kw.BSpline(knots, wrapped, 3, periodic=True)
        a, b = curve.domain
        np.testing.assert_allclose(curve(a), curve(b), atol=1e-12)
        drawn = _subpaths(page.get_attribute("#curve-path", "d") or "")
        assert len(drawn) == 1 and _near(drawn[0][0], drawn[0][-1])
        assert _near(drawn[0][0], _screen(page, curve(a)))

    closed_as_knotwork_says()
    # "custom" on a closed curve: its own knots, editable, still closed
    page.select_option("#knot-type", "custom")
    _settle(page)
    assert _state(page, "S.model.knot_type") == "closed"
    assert page.input_value("#knot-type") == "closed-custom"
    closed_as_knotwork_says()
    # a knot dragged: its periodic copy moves with it
    before = _state(page, "S.resp.knots.values")
    _drag(page, 'circle.knot[data-index="6"]', 25, 0)
    after = _state(page, "S.resp.knots.values")
    assert after[6] > before[6] and after[6] - before[6] == pytest.approx(after[14] - before[14])
    assert page.inner_text("#knotline-error") == ""
    closed_as_knotwork_says()
    # a point dragged: the wrapped copy follows (the page edits the distinct points)
    _drag(page, 'circle.cp[data-index="0"]', 30, -40)
    assert _state(page, "S.model.control_points[0]") != [0.0, 0.0]
    closed_as_knotwork_says()
    _shot(page, "closed-custom")
    # a wrong count names the closed curve's rule
    page.fill("#knots", ", ".join(str(k) for k in range(12)))
    page.press("#knots", "Enter")
    _settle(page)
    assert "8 + 6 + 1 = 15 knots, got 12" in page.inner_text("#knots-error")


def test_an_error_goes_once_its_cause_is_fixed(page: Page) -> None:
    page.fill("#degree", "9")
    page.dispatch_event("#degree", "change")
    _settle(page)
    assert "degree 9 needs at least 10 control points" in page.inner_text("#degree-error")
    box = page.locator("#view").bounding_box()
    assert box is not None
    # one point more: still too few, and the message says so for 9 points
    page.mouse.dblclick(box["x"] + box["width"] - 80, box["y"] + 70)
    _settle(page)
    assert _state(page, "S.model.control_points.length") == 9
    assert "got 9" in page.inner_text("#degree-error")
    # the tenth point is the cause fixed: the typed degree applies, the error goes
    page.mouse.dblclick(box["x"] + box["width"] - 140, box["y"] + 60)
    _settle(page)
    assert _state(page, "S.model.control_points.length") == 10
    assert page.inner_text("#degree-error") == ""
    assert _state(page, "S.resp.degree") == 9
    assert "invalid" not in (page.get_attribute("#degree", "class") or "")
    # a weight error, then the point deleted: nothing stays on screen
    page.locator('circle.cp[data-index="2"]').click()
    _settle(page)
    page.fill("#pw", "-1")
    page.dispatch_event("#pw", "change")
    _settle(page)
    assert page.inner_text("#weights-error") != ""
    page.fill("#pw", "2")
    page.dispatch_event("#pw", "change")
    _settle(page)
    assert page.inner_text("#weights-error") == ""
    assert page.locator(".error:not(:empty)").count() == 0


def _numbers(pg: Page) -> dict[str, Any]:
    """The numbers the page shows at u, read from its text (6 significant digits)."""
    return pg.evaluate(
        """() => ({
        span: document.getElementById('num-span').textContent,
        levels: [...document.querySelectorAll('#num-levels tr.level-row')].map((tr) => ({
            level: +tr.dataset.level, name: tr.querySelector('th').textContent,
            text: tr.querySelector('td').textContent})),
        basis: [...document.querySelectorAll('#num-basis tr.basis-row')].map((tr) => ({
            name: tr.querySelector('th').textContent, text: tr.querySelector('td').textContent})),
        sum: document.getElementById('num-sum').textContent,
        point: document.getElementById('num-point').textContent,
        derivative: document.getElementById('num-derivative').textContent,
        })"""
    )


def _floats(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", text)]


def _close(shown: list[float], exact: Any) -> None:
    np.testing.assert_allclose(shown, np.asarray(exact, dtype=float).ravel(), rtol=5e-6, atol=5e-6)


@pytest.mark.parametrize("t", [0.3, 0.55, 0.9])
def test_the_numbers_at_u_are_knotworks(page: Page, t: float) -> None:
    page.fill("#u", str(t))
    _settle(page)
    points = np.asarray(_state(page, "S.model.control_points"))
    curve = kw.BSpline.clamped(points, 3)
    a, b = curve.domain
    u = a + t * (b - a)
    net = curve.de_boor(u)
    shown = _numbers(page)
    assert f"span j = {net.span}" in shown["span"]
    rows = shown["levels"]
    assert len(rows) == sum(len(level) for level in net.levels) == 10
    k = 0
    for r, level in enumerate(net.levels):
        for q, point in enumerate(level):
            assert rows[k]["level"] == r and rows[k]["name"] == f"P{net.span - 3 + r + q}{r}"
            _close(_floats(rows[k]["text"]), point)
            k += 1
    basis = kw.basis(curve.knots, 3, [u])[0, net.span - 3 : net.span + 1]
    assert [row["name"] for row in shown["basis"]] == [
        f"N{i},3" for i in range(net.span - 3, net.span + 1)
    ]
    _close([_floats(row["text"])[0] for row in shown["basis"]], basis)
    assert shown["sum"] == "1"
    _close(_floats(shown["point"])[1:], curve(u))
    _close(_floats(shown["derivative"])[1:], curve(u, 1))
    # the notes' order notation: N_{i,k} with k = p + 1
    page.select_option("#notation", "order")
    _settle(page)
    assert _numbers(page)["basis"][0]["name"] == f"N{net.span - 3},4"
    assert "order k = 4" in _numbers(page)["span"]


def test_the_numbers_of_a_bezier_curve_are_de_casteljaus(page: Page) -> None:
    page.select_option("#kind", "bezier")
    _settle(page)
    page.fill("#u", "0.25")
    _settle(page)
    points = _state(page, "S.model.control_points")
    bezier = kw.Bezier(points)
    shown = _numbers(page)
    levels = bezier.de_casteljau(0.25)
    assert len(shown["levels"]) == sum(len(level) for level in levels)
    _close([x for row in shown["levels"] for x in _floats(row["text"])], np.concatenate(levels))
    assert shown["levels"][-1]["name"] == f"P0{len(points) - 1}"  # P_0^n, the point
    _close(
        [_floats(row["text"])[0] for row in shown["basis"]],
        kw.basis(bezier.to_bspline().knots, len(points) - 1, [0.25])[0],
    )
    _close(_floats(shown["derivative"])[1:], bezier(0.25, 1))
    _shot(page, "numbers-bezier")


def _math_text(pg: Page, selector: str) -> str:
    text = pg.text_content(selector) or ""
    return re.sub(r"[\s\u2062]", "", text)


def test_the_span_polynomial_is_exact_mathml(page: Page, base_url: str) -> None:
    # the notes' degree 1 exercise: knots (0, 0, 1, 2, 3, 3), on [1, 2)
    # P(u) = (2 - u) p_1 + (u - 1) p_2, in t = u - 1: (1 - t) p_1 + t p_2
    spec = {
        "degree": 1,
        "knot_type": "custom",
        "knots": [0, 0, 1, 2, 3, 3],
        "control_points": SIX[:4],
        "t": 0.5,
    }
    _open_spec(page, base_url, spec)
    page.wait_for_selector("#poly-global math")
    assert "P(u)=(-u+2)p1+(u-1)p2for1≤u<2" in _math_text(page, "#poly-global")
    assert "N1,1(u)=-u+2" in _math_text(page, "#poly-global")
    assert "P=(-t+1)p1+(t)p2" in _math_text(page, "#poly-local")
    pieces = symbolic.curve_pieces([0, 0, 1, 2, 3, 3], 1)
    assert pieces.pieces[1].weights[1] == symbolic.Polynomial((2, -1))
    page.select_option("#notation", "order")
    page.wait_for_function(
        "() => document.getElementById('poly-global').textContent.includes('N1,2')"
    )
    assert "N1,2(u)=-u+2" in _math_text(page, "#poly-global")


def test_the_matrix_form_of_the_uniform_cubic_is_the_notes(page: Page, base_url: str) -> None:
    spec = {"degree": 3, "knot_type": "unclamped", "control_points": EIGHT, "t": 0.5}
    _open_spec(page, base_url, spec)
    page.wait_for_selector("#poly-matrix mtable.basis-matrix")
    cells = page.evaluate(
        """() => [...document.querySelectorAll('#poly-matrix mtable.basis-matrix mtr')].map(
            (tr) => [...tr.querySelectorAll('mtd')].map((td) => td.textContent))"""
    )
    matrix = [[int(x) for x in row] for row in cells]
    # the notes' M = 1/6 [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]
    assert matrix == [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]
    uniform = symbolic.uniform_matrix(3)
    assert uniform.denominator == 6 and [list(r) for r in uniform.integer_entries] == matrix
    assert "16" in _math_text(page, "#poly-matrix")  # the 1/6 in front
    # drawn by the browser as mathematics: a 4-row table, not a line of text
    box = page.locator("#poly-matrix math").bounding_box()
    assert box is not None and box["height"] > 40  # a line of text: about 18
    page.locator("#polynomial-panel").screenshot(path=str(ARTIFACTS / "polynomial.png"))


def test_the_bezier_matrix_is_bernsteins(page: Page) -> None:
    page.select_option("#kind", "bezier")
    _settle(page)
    page.wait_for_selector("#poly-matrix mtable.basis-matrix")
    cells = page.evaluate(
        """() => [...document.querySelectorAll('#poly-matrix mtable.basis-matrix mtr')].map(
            (tr) => [...tr.querySelectorAll('mtd')].map((td) => +td.textContent))"""
    )
    assert [tuple(r) for r in cells] == list(symbolic.bezier_matrix(7).integer_entries)


# --------------------------------------------------------------------------------------
# Issue 15, item 6: what Pomax's Primer and the classic applets show
# --------------------------------------------------------------------------------------


def _check(pg: Page, layer: str) -> None:
    pg.check(f'#layers input[data-layer="{layer}"]')
    _settle(pg)


def _polyline(pg: Page, selector: str, k: int = 0) -> list[tuple[float, float]]:
    return _subpaths(pg.locator(selector).nth(k).get_attribute("d") or "")[0]


def test_split_at_u_draws_both_halves(page: Page) -> None:
    _check(page, "split")
    page.fill("#u", "0.4")
    _settle(page)
    u = _state(page, "S.resp.construction.u")
    curve = kw.BSpline.clamped(_state(page, "S.model.control_points"), 3)
    left, right = curve.split(u)
    for k, half in enumerate((left, right)):
        drawn = _polyline(page, f'path.split-polygon[data-half="{k}"]')
        assert len(drawn) == len(half.control_points)
        assert all(_near(q, _screen(page, p)) for q, p in zip(drawn, half.control_points))
    # the halves meet at P(u)
    assert _near(_polyline(page, "path.split-polygon")[-1], _screen(page, curve(u)))


def test_each_span_has_its_bezier_polygon(page: Page) -> None:
    _check(page, "spanpolygons")
    curve = kw.BSpline.clamped(_state(page, "S.model.control_points"), 3)
    pieces = curve.to_beziers()
    assert page.locator("path.span-polygon").count() == len(pieces) == 5
    for k, piece in enumerate(pieces):
        drawn = _polyline(page, "path.span-polygon", k)
        assert all(_near(q, _screen(page, p)) for q, p in zip(drawn, piece.control_points))


def test_tangent_and_curvature_at_u(page: Page) -> None:
    _check(page, "frame")
    u = _state(page, "S.resp.construction.u")
    curve = kw.BSpline.clamped(_state(page, "S.model.control_points"), 3)
    tangent, kappa = curve.tangent(u), float(curve.curvature(u))
    x0, y0 = _screen(page, curve(u))
    line = page.locator("#tangent-arrow")
    x1, y1 = float(line.get_attribute("x2") or "nan"), float(line.get_attribute("y2") or "nan")
    np.testing.assert_allclose([(x1 - x0) / 70, (y0 - y1) / 70], tangent, atol=1e-9)
    # the osculating circle: radius 1 / |kappa|, centre P + N / kappa
    circle = page.locator("#osculating-circle")
    scale = _state(page, "S.view.scale")
    assert float(circle.get_attribute("r") or "nan") == pytest.approx(scale / abs(kappa))
    centre = curve(u) + curve.normal(u) / kappa
    cx, cy = float(circle.get_attribute("cx") or "nan"), float(circle.get_attribute("cy") or "nan")
    assert _near((cx, cy), _screen(page, centre), 1e-6)
    assert f"κ = {float(f'{kappa:.6g}'):g}" in page.inner_text("#num-frame")
    _check(page, "split")
    _check(page, "spanpolygons")
    _shot(page, "pomax")


def test_the_continuity_at_each_knot_is_c_p_minus_r(page: Page, base_url: str) -> None:
    knots = [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4]
    spec = {"degree": 3, "knot_type": "custom", "knots": knots, "control_points": SIX * 2}
    spec["control_points"] = spec["control_points"][:10]
    _open_spec(page, base_url, spec)
    labels = page.locator("text.continuity")
    shown = {
        float(labels.nth(k).get_attribute("data-u") or "nan"): labels.nth(k).text_content()
        for k in range(labels.count())
    }
    # closed form: multiplicity 1, 2, 3 at u = 1, 2, 3 on a cubic: C^2, C^1, C^0
    assert shown == {1.0: "C²", 2.0: "C¹", 3.0: "C⁰"}
    curve = kw.BSpline(knots, spec["control_points"], 3)
    jump = curve(2.0 + 1e-7, 2) - curve(2.0 - 1e-7, 2)  # C^1: the second derivative jumps
    assert np.linalg.norm(jump) > 1e-3
    np.testing.assert_allclose(curve(2.0 + 1e-9, 1), curve(2.0 - 1e-9, 1), atol=1e-6)


def test_every_preset_of_the_notes_loads(page: Page, base_url: str) -> None:
    from knotwork.studio.presets import PRESETS

    names = [o for o in page.eval_on_selector_all("#preset option", "os => os.map(o => o.value)")]
    assert names[1:] == [p["name"] for p in PRESETS]
    for preset in PRESETS:
        page.goto("about:blank")
        _open(page, base_url + f"#preset={preset['name']}")
        spec = preset["curve"]
        assert _state(page, "S.model.control_points") == spec["control_points"], preset["name"]
        assert page.locator(".error:not(:empty)").count() == 0, preset["name"]
        assert page.input_value("#preset") == preset["name"]
        # the page's P(u) is knotwork's for the preset's curve
        points, p = spec["control_points"], spec.get("degree", len(spec["control_points"]) - 1)
        curve: Any
        if spec["kind"] == "bezier":
            curve = kw.Bezier(points)
        elif spec.get("knot_type") == "custom":
            curve = kw.BSpline(spec["knots"], points, p)
        else:
            curve = getattr(kw.BSpline, spec.get("knot_type", "clamped"))(points, p)
        u = _state(page, "S.resp.construction.u")
        np.testing.assert_allclose(_state(page, "S.resp.construction.point"), curve(u), atol=1e-12)
    _shot(page, "preset-last")


def test_a_point_added_goes_into_the_nearest_edge(page: Page) -> None:
    before = _state(page, "S.model.control_points")
    # double-click just off the middle of the edge p4 -> p5
    mid = [(before[4][0] + before[5][0]) / 2, (before[4][1] + before[5][1]) / 2]
    x, y = _screen(page, mid)
    box = page.locator("#view").bounding_box()
    assert box is not None
    page.mouse.dblclick(box["x"] + x + 3, box["y"] + y + 3)
    _settle(page)
    after = _state(page, "S.model.control_points")
    assert len(after) == 9 and after[:5] == before[:5] and after[6:] == before[5:]
    assert _state(page, "S.model.selected") == 5


def test_a_drag_shows_a_ghost_and_undo_redo_restore(page: Page) -> None:
    original = _state(page, "S.model.control_points")
    d0 = page.get_attribute("#curve-path", "d")
    x, y = _centre(page, 'circle.cp[data-index="3"]')
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 7):
        page.mouse.move(x + 6 * k, y - 8 * k)
        page.wait_for_timeout(20)
    _settle(page)
    assert page.get_attribute("#ghost-path", "d") == d0  # the curve before the drag
    assert page.get_attribute("#curve-path", "d") != d0
    page.mouse.up()
    _settle(page)
    assert page.locator("#ghost-path").count() == 0
    moved = _state(page, "S.model.control_points")
    assert moved != original
    page.click("#undo")
    _settle(page)
    assert _state(page, "S.model.control_points") == original
    assert page.get_attribute("#curve-path", "d") == d0
    page.keyboard.press("Control+Shift+Z")
    _settle(page)
    assert _state(page, "S.model.control_points") == moved
    page.keyboard.press("Control+z")
    _settle(page)
    assert _state(page, "S.model.control_points") == original
    assert not page.is_disabled("#redo") and page.is_disabled("#undo")


@pytest.mark.parametrize("op", ["insert-knot", "elevate"])
def test_an_edit_keeps_the_curve_and_rings_the_new_points(page: Page, op: str) -> None:
    points = _state(page, "S.model.control_points")
    curve = kw.BSpline.clamped(points, 3)
    u = _state(page, "S.resp.construction.u")
    page.click(f"#{op}")
    _settle(page)
    new = curve.insert_knot(u) if op == "insert-knot" else curve.elevate()
    shown = np.asarray(_state(page, "S.model.control_points"))
    np.testing.assert_allclose(shown, new.control_points, atol=1e-12)
    # the same curve: the page's polyline is the old curve at the new grid
    grid = np.asarray(_state(page, "S.resp.curve.u"))
    np.testing.assert_allclose(_state(page, "S.resp.curve.points"), curve(grid), atol=1e-12)
    rings = page.locator("circle.new-point")
    fresh = [k for k, q in enumerate(new.control_points.tolist()) if q not in points]
    assert rings.count() == len(fresh) > 0
    assert [int(rings.nth(k).get_attribute("data-index") or -1) for k in range(len(fresh))] == fresh
    assert page.locator("#before-polygon").count() == 1
    _shot(page, f"edit-{op}")


# --------------------------------------------------------------------------------------
# Issue 15, item 7: the layout at 1024 x 700, refitted on resize, labels that never overlap
# --------------------------------------------------------------------------------------

_OVERLAPS = """(svg) => {
    const boxes = [...document.querySelectorAll(`#${svg} text`)]
        .filter((t) => t.textContent && t.closest('[display="none"]') === null)
        .map((t) => ({text: t.textContent, box: t.getBoundingClientRect()}))
        .filter((b) => b.box.width > 0 && b.box.height > 0);
    const out = [];
    for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i].box, b = boxes[j].box;
        const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
        const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
        if (w > 0.5 && h > 0.5) out.push([boxes[i].text, boxes[j].text, w * h]);
    }
    return {count: boxes.length, overlaps: out};
}"""


def _no_overlaps(pg: Page, where: str) -> None:
    for svg in ("view", "basis"):
        found = pg.evaluate(_OVERLAPS, svg)
        assert found["count"] > 0, (where, svg)
        assert found["overlaps"] == [], (where, svg, found["overlaps"])


def _inside(pg: Page, selector: str, width: int, height: int) -> None:
    box = pg.locator(selector).bounding_box()
    assert box is not None, selector
    assert box["x"] >= 0 and box["y"] >= 0, (selector, box)
    assert box["x"] + box["width"] <= width + 0.5, (selector, box)
    assert box["y"] + box["height"] <= height + 0.5, (selector, box)


def test_the_layout_fits_1024_by_700_and_refits(page: Page, base_url: str) -> None:
    page.set_viewport_size({"width": 1024, "height": 700})
    page.wait_for_timeout(150)
    _settle(page)
    assert page.evaluate("() => document.documentElement.scrollWidth") <= 1024
    assert page.evaluate("() => document.documentElement.scrollHeight") <= 700
    for selector in ("#view", "#basis", "header", "#panel"):
        _inside(page, selector, 1024, 700)
    view = page.locator("#view").bounding_box()
    assert view is not None
    # every control point and the curve drawn inside the view
    for k in range(page.locator("circle.cp").count()):
        x, y = _centre(page, f'circle.cp[data-index="{k}"]')
        assert (
            view["x"] < x < view["x"] + view["width"] and view["y"] < y < view["y"] + view["height"]
        )
    small = _state(page, "S.view.scale")
    _shot(page, "layout-1024x700")
    page.set_viewport_size({"width": 1400, "height": 900})
    page.wait_for_timeout(150)
    _settle(page)
    assert _state(page, "S.view.scale") > small  # refitted to the larger view
    _inside(page, 'circle.cp[data-index="7"]', 1400, 900)


def test_no_two_labels_overlap_in_any_preset(page: Page, base_url: str) -> None:
    from knotwork.studio.presets import PRESETS

    page.set_viewport_size({"width": 1024, "height": 700})
    for preset in PRESETS:
        page.goto("about:blank")
        _open(page, base_url + f"#preset={preset['name']}")
        _no_overlaps(page, preset["name"])
    # the two collisions the issue names: p3 / u=2 and P(5) / p7 on the notes' cubic
    page.goto("about:blank")
    _open(page, base_url + "#preset=cubic-8-points")
    page.fill("#u", "1")
    _settle(page)
    _no_overlaps(page, "u = 5")
    _drag(page, 'circle.cp[data-index="3"]', 40, 30)
    _no_overlaps(page, "after a drag")


def test_the_knot_field_names_the_notes_erratum(page: Page, base_url: str) -> None:
    _open_spec(page, base_url, {"degree": 3, "control_points": EIGHT[:5]})
    page.fill("#knots", "0, 0, 0, 0, 1, 2, 2, 2")
    page.press("#knots", "Enter")
    _settle(page)
    error = page.inner_text("#knots-error")
    assert "lecture notes" in error and "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in error
    _shot(page, "erratum")
    page.fill("#knots", "0, 0, 0, 0, 1, 2, 2, 2, 2")
    page.press("#knots", "Enter")
    _settle(page)
    assert page.inner_text("#knots-error") == ""
    assert _state(page, "S.resp.knots.values") == [0, 0, 0, 0, 1, 2, 2, 2, 2]
