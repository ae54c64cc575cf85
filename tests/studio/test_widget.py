"""``knotwork.studio.widget``: the notebook editor, without a Jupyter server.

The kernel side is driven through the widget's traitlets, as the notebook's comm
would; the front end (``static/widget.js``, the anywidget ESM module) runs in
Debian's chromium on a minimal host page whose ``model`` is the anywidget model's
``get`` / ``set`` / ``on`` / ``save_changes``. A point dragged there comes back to the
kernel as the ``spec`` the page wrote, and ``.curve`` follows; a ``view`` the
kernel sends is redrawn. Every expected number is knotwork's own.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("anywidget", reason="the notebook extra: pip install 'knotwork[notebook]'")

import knotwork as kw
from knotwork.studio import widget

POINTS = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0], [6.0, 1.0]]
CHROMIUM = Path("/usr/bin/chromium")
ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts" / "studio"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"]


def test_the_curve_follows_an_edit_of_the_spec() -> None:
    w = widget(kw.BSpline.clamped(POINTS, 3))
    assert w.curve == kw.BSpline.clamped(POINTS, 3)
    moved = [list(p) for p in POINTS]
    moved[2] = [3.5, 3.0]
    w.spec = {**w.spec, "control_points": moved}  # what the front end sends
    expected = kw.BSpline.clamped(moved, 3)
    assert w.curve == expected and w.error == ""
    u = np.asarray(w.view["curve"]["u"])
    np.testing.assert_allclose(w.view["curve"]["points"], expected(u), atol=1e-12)
    # a spec knotwork refuses: the curve stays, the error says why, naming the rule
    w.spec = {**w.spec, "degree": 7}
    assert w.curve == expected
    assert w.error.startswith("DegreeError") and "degree 7" in w.error
    # setting .curve shows another curve, a NURBS included
    nurbs = kw.NURBS(kw.KnotVector.clamped(5, 2), POINTS, weights=[1, 2, 1, 3, 1], degree=2)
    w.curve = nurbs
    assert w.curve == nurbs and w.spec["weights"] == [1, 2, 1, 3, 1]


def test_a_discontinuous_curve_is_sent_in_pieces() -> None:
    knots = [0, 0, 0, 1, 1, 1, 2, 2, 2]
    w = widget(kw.BSpline(knots, [*POINTS, [7.0, 0.0]], 2))
    assert len(w.view["pieces"]) == 2  # a knot of multiplicity p + 1 = 3


_HOST = """<!doctype html><meta charset="utf-8"><div id="host"></div><script type="module">
const state = %s;
const listeners = {};
const model = {
  get: (k) => state[k],
  set: (k, v) => { state[k] = v; (listeners["change:" + k] || []).forEach((f) => f()); },
  on: (name, f) => { (listeners[name] = listeners[name] || []).push(f); },
  save_changes: () => { window.saved = (window.saved || 0) + 1; },
};
window.model = model; window.state = state;
const url = URL.createObjectURL(new Blob([%s], {type: "text/javascript"}));
const mod = await import(url);
mod.default.render({model, el: document.getElementById("host")});
document.body.dataset.ready = "1";
</script>"""


@pytest.fixture
def host() -> Iterator[Any]:
    if not CHROMIUM.exists():
        pytest.skip("Debian's chromium is not installed at /usr/bin/chromium")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        page = browser.new_page(viewport={"width": 700, "height": 500})
        errors: list[str] = []
        page.on("pageerror", lambda exc: errors.append(str(exc)))
        yield page
        browser.close()
        assert not errors, errors


def test_the_front_end_round_trips_a_drag(host: Any) -> None:
    w = widget(kw.BSpline.clamped(POINTS, 3))
    # the front end as the installed package ships it
    esm = (resources.files("knotwork.studio") / "static" / "widget.js").read_text("utf-8")
    state = {"spec": w.spec, "view": w.view, "error": w.error}
    host.set_content(_HOST % (json.dumps(state), json.dumps(esm)))
    host.wait_for_selector("body[data-ready='1']")
    d = host.get_attribute("path.curve", "d") or ""
    assert d.count("M") == 1 and host.locator("circle.cp").count() == 5
    box = host.locator('circle.cp[data-index="2"]').bounding_box()
    assert box is not None
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    host.mouse.move(x, y)
    host.mouse.down()
    for k in range(1, 6):
        host.mouse.move(x + 8 * k, y + 6 * k)
    host.mouse.up()
    sent = host.evaluate("() => window.state.spec")
    assert host.evaluate("() => window.saved") >= 1
    assert sent["control_points"][2] != POINTS[2]
    assert [p for k, p in enumerate(sent["control_points"]) if k != 2] == [
        p for k, p in enumerate(POINTS) if k != 2
    ]
    # the kernel takes the spec the page wrote: .curve follows the drag
    w.spec = sent
    assert w.curve == kw.BSpline.clamped(sent["control_points"], 3)
    # and the view it answers is drawn: the curve's end at knotwork's P(b)
    host.evaluate("(view) => window.model.set('view', view)", w.view)
    path = host.get_attribute("path.curve", "d") or ""
    assert path != d
    end = [float(v) for v in re.findall(r"-?[\d.]+", path)[-2:]]
    start = [float(v) for v in re.findall(r"-?[\d.]+", path)[:2]]
    first = host.locator('circle.cp[data-index="0"]')
    last = host.locator('circle.cp[data-index="4"]')
    # a clamped curve starts at p_0 and ends at p_4: the page's own mapping of them
    assert start == pytest.approx(
        [float(first.get_attribute("cx") or "nan"), float(first.get_attribute("cy") or "nan")],
        abs=0.01,
    )
    assert end == pytest.approx(
        [float(last.get_attribute("cx") or "nan"), float(last.get_attribute("cy") or "nan")],
        abs=0.01,
    )
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    host.locator("#host").screenshot(path=str(ARTIFACTS / "widget.png"))
