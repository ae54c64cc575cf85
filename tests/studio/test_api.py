"""The studio's JSON API (FastAPI TestClient): every endpoint against its OpenAPI schema,
the numbers against knotwork, and bad input (malformed JSON, huge bodies, NaN,
wrong types, curves knotwork refuses) answered with a 4xx JSON error, after which
the server still answers.

Reference values: the notes' degree 1 exercise on knots (0, 0, 1, 2, 3, 3),
``P(u) = (2 - u) p_1 + (u - 1) p_2`` on ``[1, 2)``; the quadratic Bezier curve
``(1 - u)^2 p_0 + 2u(1 - u) p_1 + u^2 p_2``; local support of ``N_{i,p}`` on
``[u_i, u_{i+p+1})``.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import pytest
from fastapi.testclient import TestClient
from referencing import Registry, Resource
from referencing.jsonschema import DRAFT202012

import knotwork as kw
from knotwork.studio import api
from knotwork.studio.cli import add_parser
from knotwork.studio.models import CurveSpec
from knotwork.studio.server import MAX_BODY, create_app

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
CUBIC8: list[list[float]] = [
    [0, 0],
    [1, 2],
    [2.5, 2.5],
    [3.5, 0.5],
    [5, 0],
    [6, 2],
    [7.5, 2.5],
    [8, 0.5],
]
SQUARE6: list[list[float]] = [[0, 0], [2, 0], [3, 1], [2, 2], [0, 2], [-1, 1]]


@pytest.fixture(scope="module")
def app() -> Any:
    return create_app(allowed_hosts=["testserver"])


@pytest.fixture(scope="module")
def client(app: Any) -> Iterator[TestClient]:
    with TestClient(app) as c:
        yield c


@pytest.fixture(scope="module")
def openapi(app: Any) -> dict[str, Any]:
    document: dict[str, Any] = app.fastapi.openapi()
    return document


def _validator(openapi: dict[str, Any], ref: str) -> jsonschema.Draft202012Validator:
    resource = Resource.from_contents(openapi, default_specification=DRAFT202012)
    registry: Registry[Any] = Registry().with_resource("urn:studio", resource)
    return jsonschema.Draft202012Validator({"$ref": f"urn:studio{ref}"}, registry=registry)


def _response_schema(openapi: dict[str, Any], method: str, path: str, status: int) -> str:
    responses = openapi["paths"][path][method]["responses"]
    assert str(status) in responses, f"{method.upper()} {path} does not declare {status}"
    content = responses[str(status)]["content"]["application/json"]["schema"]
    ref: str = content["$ref"]
    return ref.replace("#", "#", 1)


def _check(openapi: dict[str, Any], method: str, path: str, response: Any) -> dict[str, Any]:
    """The response's body validated against the schema its path declares for its status."""
    ref = _response_schema(openapi, method, path, response.status_code)
    body: dict[str, Any] = response.json()
    _validator(openapi, ref).validate(body)
    assert response.headers["content-type"].startswith("application/json")
    return body


def _spec(**kw_: Any) -> dict[str, Any]:
    base: dict[str, Any] = {"control_points": CUBIC8, "degree": 3}
    base.update(kw_)
    return base


def _post(
    client: TestClient, path: str, body: bytes, content_type: str = "application/json"
) -> Any:
    return client.post(path, content=body, headers={"content-type": content_type})


def _alive(client: TestClient) -> None:
    r = client.get("/api/health")
    assert r.status_code == 200 and r.json()["status"] == "ok"


def _error(response: Any, status: int, kind: str | None = None) -> dict[str, Any]:
    assert response.status_code == status, response.text
    body: dict[str, Any] = response.json()
    assert set(body) == {"error", "type", "field", "rule", "value", "detail"}
    assert isinstance(body["error"], str) and body["error"]
    if kind is not None:
        assert body["type"] == kind, body
    return body


# --------------------------------------------------------------------------------------
# Every endpoint against its schema
# --------------------------------------------------------------------------------------

GOOD_REQUESTS: dict[tuple[str, str], Any] = {
    ("get", "/api/health"): None,
    ("get", "/api/initial"): None,
    ("get", "/api/presets"): None,
    ("post", "/api/curve"): _spec(selected=2, t=0.3),
    ("post", "/api/symbolic"): _spec(t=0.3),
    ("post", "/api/save"): _spec(name="my curve"),
    ("post", "/api/load"): {"text": (EXAMPLES / "clamped-cubic.json").read_text()},
    ("post", "/api/edit"): {"op": "insert_knot", "curve": _spec()},
}

BAD_REQUESTS: dict[tuple[str, str], Any] = {
    ("post", "/api/curve"): _spec(degree=9),
    ("post", "/api/symbolic"): _spec(knot_type="custom", knots=[0, 1]),
    ("post", "/api/save"): _spec(weights=[-1.0] * 8),
    ("post", "/api/load"): {"text": "{"},
    ("post", "/api/edit"): {"op": "elevate", "curve": _spec(degree=8)},
}


def test_every_endpoint_is_exercised(openapi: dict[str, Any]) -> None:
    declared = {(m, p) for p, ops in openapi["paths"].items() for m in ops}
    assert declared == set(GOOD_REQUESTS)
    assert openapi["openapi"].startswith("3.1")


@pytest.mark.parametrize(("method", "path"), sorted(GOOD_REQUESTS))
def test_endpoint_answers_to_its_schema(
    client: TestClient, openapi: dict[str, Any], method: str, path: str
) -> None:
    body = GOOD_REQUESTS[(method, path)]
    if method == "post":
        request_ref = openapi["paths"][path]["post"]["requestBody"]["content"]["application/json"]
        _validator(openapi, request_ref["schema"]["$ref"].replace("#", "#", 1)).validate(body)
        response = client.post(path, json=body)
    else:
        response = client.get(path)
    assert response.status_code == 200, response.text
    _check(openapi, method, path, response)


@pytest.mark.parametrize(("method", "path"), sorted(BAD_REQUESTS))
def test_endpoint_errors_to_its_schema(
    client: TestClient, openapi: dict[str, Any], method: str, path: str
) -> None:
    response = client.post(path, json=BAD_REQUESTS[(method, path)])
    assert response.status_code == 422, response.text
    body = _check(openapi, method, path, response)
    assert body["type"].endswith("Error")
    for status, raw in ((400, b"{"), (413, b" " * (MAX_BODY + 1))):
        r = _post(client, path, raw)
        assert r.status_code == status
        _check(openapi, method, path, r)
    _alive(client)


def test_openapi_describes_the_models(openapi: dict[str, Any]) -> None:
    schemas = openapi["components"]["schemas"]
    spec = schemas["CurveSpec"]
    assert spec["additionalProperties"] is False
    assert spec["properties"]["degree"]["maximum"] == 64
    assert {"curve", "knots", "segments", "construction", "influence", "basis"} <= set(
        schemas["CurveResponse"]["properties"]
    )
    jsonschema.Draft202012Validator.check_schema(spec)


def test_the_page_and_its_files_are_served(client: TestClient) -> None:
    page = client.get("/")
    assert page.status_code == 200 and "knotwork studio" in page.text
    # offline: nothing is loaded from another host
    for name in ("/static/studio.js", "/static/studio.css", "/"):
        text = client.get(name).text
        assert not re.search(r"(src|href)=\"https?://", text), name
        assert "cdn" not in text.lower(), name
    assert client.get("/static/studio.js").headers["content-type"].startswith("text/javascript")
    csp = page.headers["content-security-policy"]
    assert "default-src 'self'" in csp
    assert client.get("/docs").status_code == 404  # the docs page would need a CDN


# --------------------------------------------------------------------------------------
# The numbers are knotwork's
# --------------------------------------------------------------------------------------


def test_curve_matches_knotwork(client: TestClient) -> None:
    r = client.post("/api/curve", json=_spec(selected=3, t=0.3)).json()
    c = kw.BSpline.clamped(CUBIC8, 3)
    u = np.array(r["curve"]["u"])
    np.testing.assert_array_equal(np.array(r["curve"]["points"]), c(u))
    assert r["knots"]["values"] == c.knots.tolist()
    assert r["knots"]["multiplicities"] == [4, 1, 1, 1, 1, 4]
    # every knot is a sample, so segments are ranges of the polyline
    assert set(r["knots"]["breakpoints"]) <= set(u.tolist())
    np.testing.assert_array_equal(np.array(r["knots"]["knot_points"]), c(c.breakpoints))
    segments = r["segments"]
    assert len(segments) == 5  # the notes: a cubic on 8 points is five Bezier segments
    for seg, bez in zip(segments, c.to_beziers()):
        a, b = seg["range"]
        assert u[a] == seg["interval"][0] and u[b - 1] == seg["interval"][1]
        np.testing.assert_array_equal(np.array(seg["control_points"]), bez.control_points)
    k = r["construction"]
    assert k["u"] == pytest.approx(1.5) and k["span"] == 4 and k["algorithm"] == "de_boor"
    assert [len(level) for level in k["levels"]] == [4, 3, 2, 1]
    np.testing.assert_allclose(k["point"], c(1.5), rtol=1e-14)
    assert k["active"] == [1, 2, 3, 4]
    # influence of p_3: [u_3, u_7) = [0, 4]
    assert r["influence"]["intervals"] == [[0.0, 4.0]]
    ((a, b),) = r["influence"]["ranges"]
    assert u[a] == 0.0 and u[b - 1] == 4.0


def test_basis_is_knotworks_and_sums_to_one(client: TestClient) -> None:
    r = client.post("/api/curve", json=_spec(knot_type="unclamped")).json()
    basis = r["basis"]
    u = np.array(basis["u"])
    dense = np.zeros((len(u), len(basis["functions"])))
    for f in basis["functions"]:
        dense[f["start"] : f["start"] + len(f["values"]), f["index"]] = f["values"]
    knots = r["knots"]["values"]
    np.testing.assert_array_equal(dense, kw.basis(knots, 3, u))
    a, b = r["knots"]["domain"]
    inside = (u >= a) & (u <= b)
    np.testing.assert_allclose(dense[inside].sum(axis=1), 1.0, rtol=1e-14)
    assert basis["range"] == [knots[0], knots[-1]]
    assert client.post("/api/curve", json=_spec(basis=False)).json()["basis"] is None


def test_hull_holds_the_point(client: TestClient) -> None:
    for t in (0.0, 0.13, 0.5, 0.77, 1.0):
        k = client.post("/api/curve", json=_spec(t=t)).json()["construction"]
        hull = np.array(k["hull"])
        x, y = k["point"]
        edges = np.roll(hull, -1, axis=0) - hull
        cross = edges[:, 0] * (y - hull[:, 1]) - edges[:, 1] * (x - hull[:, 0])
        assert np.all(cross >= -1e-12), (t, hull, k["point"])  # counter-clockwise, inside


def test_closed_curve_influence_wraps(client: TestClient) -> None:
    r = client.post("/api/curve", json=_spec(control_points=SQUARE6, knot_type="closed")).json()
    assert r["periodic"] and r["knots"]["domain"] == [0.0, 6.0]
    assert r["control_points"] == [[float(x), float(y)] for x, y in SQUARE6]
    points = np.array(r["curve"]["points"])
    np.testing.assert_allclose(points[0], points[-1], atol=1e-14)
    # p_5 sits on [0, 3) and, wrapped, on [5, 6]
    r5 = client.post(
        "/api/curve", json=_spec(control_points=SQUARE6, knot_type="closed", selected=5)
    ).json()
    assert r5["influence"]["intervals"] == [[0.0, 3.0], [5.0, 6.0]]
    funcs = r5["basis"]["functions"]
    assert [f["point"] for f in funcs] == [3, 4, 5, 0, 1, 2, 3, 4, 5]


def test_bezier(client: TestClient) -> None:
    pts = [[0, 0], [1, 2], [3, 2], [4, 0]]
    r = client.post("/api/curve", json={"kind": "bezier", "control_points": pts, "t": 0.25}).json()
    b = kw.Bezier(pts)
    assert r["degree"] == 3 and r["knots"]["implied"]
    k = r["construction"]
    assert k["algorithm"] == "de_casteljau"
    for level, expected in zip(k["levels"], b.de_casteljau(0.25)):
        np.testing.assert_array_equal(np.array(level), expected)
    assert r["influence"] is None and len(r["segments"]) == 1
    sel = client.post("/api/curve", json={"kind": "bezier", "control_points": pts, "selected": 0})
    assert sel.json()["influence"]["intervals"] == [[0.0, 1.0]]  # global modification


def test_symbolic_reproduces_the_notes(client: TestClient) -> None:
    pts = [[0, 0], [1, 1], [2, 0], [3, 1]]
    spec = {"control_points": pts, "degree": 1, "knot_type": "custom", "knots": [0, 0, 1, 2, 3, 3]}
    r = client.post("/api/symbolic", json={**spec, "t": 0.5}).json()
    assert r["exact"] and r["available"] and r["span"] == 2
    assert "P(u) = (2 - u) p_1 + (u - 1) p_2   for 1 <= u < 2" in r["text"]
    last = client.post("/api/symbolic", json={**spec, "t": 1.0}).json()
    assert "P(u) = (3 - u) p_2 + (u - 2) p_3   for 2 <= u <= 3" in last["text"]
    bez = client.post(
        "/api/symbolic", json={"kind": "bezier", "control_points": [[0, 0], [1, 1], [2, 0]]}
    ).json()
    assert "P(u) = (1 - u)^2 p_0 + 2u(1 - u) p_1 + u^2 p_2" in bez["text"]
    assert r"\frac" not in bez["latex"] and "p_{1}" in bez["latex"]


def test_symbolic_agrees_with_the_basis(client: TestClient) -> None:
    r = client.post("/api/symbolic", json=_spec(t=0.3)).json()  # span 4, u = 1.5
    assert r["span"] == 4 and r["interval"] == [1.0, 2.0]
    values = kw.basis(kw.BSpline.clamped(CUBIC8, 3).knots, 3, 1.5)
    assert "N_{1,3}(u) = 1/4 (2 - u)^3" in r["text"]
    assert values[1] == pytest.approx(0.25 * 0.5**3)
    assert "N_{4,3}(u) = 1/6 (u - 1)^3" in r["text"]
    assert values[4] == pytest.approx(0.5**3 / 6)


def test_symbolic_for_inexact_knots_says_so(client: TestClient) -> None:
    knots = [0, 0, 0, 0.1, 0.7, 1, 1, 1]
    spec = _spec(control_points=CUBIC8[:5], degree=2, knot_type="custom", knots=knots, t=0.05)
    r = client.post("/api/symbolic", json=spec).json()
    assert r["available"] and not r["exact"]
    assert "1/10" in r["note"] and "0.1" in r["note"]
    assert "1/10" in r["text"]
    closed = client.post(
        "/api/symbolic", json=_spec(control_points=SQUARE6, knot_type="closed", t=0.0)
    ).json()
    assert closed["exact"] and "p_3" in closed["text"] and "p_0" in closed["text"]
    high = client.post("/api/symbolic", json=_spec(control_points=CUBIC8 * 2, degree=13)).json()
    assert not high["available"] and "degree 12" in high["note"]


# --------------------------------------------------------------------------------------
# Save, load, edit
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "spec",
    [
        _spec(),
        _spec(knot_type="unclamped", degree=2),
        _spec(control_points=SQUARE6, knot_type="closed"),
        _spec(knot_type="custom", knots=[0, 0, 0, 0, 0.25, 0.5, 0.5, 3, 4, 4, 4, 4]),
        {"kind": "bezier", "control_points": CUBIC8[:4]},
    ],
    ids=["clamped", "unclamped", "closed", "custom", "bezier"],
)
def test_save_then_load_gives_the_same_curve(client: TestClient, spec: dict[str, Any]) -> None:
    saved = client.post("/api/save", json={**spec, "name": "fig 3"}).json()
    assert saved["filename"] == "fig-3.json"
    assert saved["document"]["name"] == "fig 3"
    curve = kw.loads(saved["text"])  # the knotwork save format
    assert json.loads(saved["text"]) == saved["document"]
    loaded = client.post("/api/load", json={"text": saved["text"]}).json()
    assert loaded["name"] == "fig 3"
    for key in ("kind", "control_points"):
        assert loaded[key] == CurveSpec(**spec).model_dump()[key]
    assert loaded["knot_type"] == spec.get("knot_type", "clamped")
    again = client.post("/api/save", json=loaded).json()
    assert kw.loads(again["text"]) == curve


def test_load_refuses_what_it_cannot_draw(client: TestClient) -> None:
    body = _error(client.post("/api/load", json={"text": "not json"}), 422, "FormatError")
    assert body["field"] == "text" and "not valid JSON" in body["error"]
    space = json.dumps(
        {"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0, 0, 0], [1, 1, 1]]}
    )
    body = _error(client.post("/api/load", json={"text": space}), 422, "ControlPointError")
    assert "dim 3" in body["error"]
    wrong = json.dumps({"degree": 1, "knots": [0, 0, 1], "control_points": [[0, 0], [1, 1]]})
    body = _error(client.post("/api/load", json={"text": wrong}), 422, "KnotError")
    assert body["field"] == "knots"
    _alive(client)


@pytest.mark.parametrize(
    "spec",
    [_spec(), _spec(knot_type="unclamped"), _spec(control_points=SQUARE6, knot_type="closed")],
    ids=["clamped", "unclamped", "closed"],
)
@pytest.mark.parametrize("op", ["elevate", "insert_knot"])
def test_edit_keeps_the_curve(client: TestClient, spec: dict[str, Any], op: str) -> None:
    before = api.build(CurveSpec(**spec)).spline
    out = client.post("/api/edit", json={"op": op, "curve": {**spec, "t": 0.4}})
    assert out.status_code == 200, out.text
    after = api.build(CurveSpec(**out.json())).spline
    assert after.degree == before.degree + (op == "elevate")
    assert after.domain == pytest.approx(before.domain)
    u = np.linspace(*before.domain, 57)
    np.testing.assert_allclose(after(u), before(u), atol=1e-12)


def test_edit_bezier_insert_knot_gives_a_bspline(client: TestClient) -> None:
    out = client.post(
        "/api/edit",
        json={"op": "insert_knot", "curve": {"kind": "bezier", "control_points": CUBIC8[:4]}},
    ).json()
    assert out["kind"] == "bspline" and out["knot_type"] == "custom"
    assert out["knots"] == [0, 0, 0, 0, 0.5, 1, 1, 1, 1]


def test_initial_comes_from_the_file(tmp_path: Path) -> None:
    spec = api.spec_from_curve(kw.load(EXAMPLES / "notes-degree1.json"))
    app = create_app(spec, source="notes-degree1.json", allowed_hosts=["testserver"])
    with TestClient(app) as c:
        body = c.get("/api/initial").json()
    assert body["source"] == "notes-degree1.json"
    assert body["curve"]["degree"] == 1 and body["curve"]["knot_type"] == "clamped"


# --------------------------------------------------------------------------------------
# Weights: knotwork.NURBS
# --------------------------------------------------------------------------------------


def test_weights_with_nurbs(client: TestClient) -> None:
    weights: list[float] = [1, 1, 4, 1, 1, 0.5, 1, 1]
    r = client.post("/api/curve", json=_spec(weights=weights, t=0.3, selected=2))
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["weights"] == weights
    plain = client.post("/api/curve", json=_spec(t=0.3)).json()
    k = body["construction"]
    np.testing.assert_allclose(
        k["point"],
        kw.NURBS(plain["knots"]["values"], CUBIC8, weights=weights, degree=3)(k["u"]),
        rtol=1e-12,
    )
    # the heavy weight pulls the curve towards p_2
    p2 = np.array(CUBIC8[2])
    assert np.linalg.norm(np.array(k["point"]) - p2) < np.linalg.norm(
        np.array(plain["construction"]["point"]) - p2
    )
    basis = body["basis"]
    assert basis["rational"]
    u = np.array(basis["u"])
    total = np.zeros(len(u))
    for f in basis["functions"]:
        total[f["start"] : f["start"] + len(f["values"])] += f["values"]
    np.testing.assert_allclose(total, 1.0, rtol=1e-13)
    bad = _error(client.post("/api/curve", json=_spec(weights=[1, 1, -1, 1, 1, 1, 1, 1])), 422)
    assert bad["field"] == "weights" and "positive" in bad["error"]
    short = _error(client.post("/api/curve", json=_spec(weights=[1, 1])), 422)
    assert "n_control = 8, got 2 weights" in short["error"]
    sym = client.post("/api/symbolic", json=_spec(weights=weights)).json()
    assert "weights" in sym["note"]


@pytest.mark.parametrize("knot_type", ["clamped", "unclamped", "closed"])
def test_weights_save_load_and_edit(client: TestClient, knot_type: str) -> None:
    weights: list[float] = [1, 2, 1, 3, 1, 0.5]
    spec = _spec(control_points=SQUARE6, knot_type=knot_type, weights=weights, t=0.35)
    saved = client.post("/api/save", json=spec).json()
    assert saved["document"]["kind"] == "nurbs"
    curve = kw.loads(saved["text"])
    loaded = client.post("/api/load", json={"text": saved["text"]}).json()
    assert loaded["weights"] == weights and loaded["knot_type"] == knot_type
    drawn = client.post("/api/curve", json=loaded).json()
    u = np.array(drawn["curve"]["u"])
    np.testing.assert_allclose(np.array(drawn["curve"]["points"]), curve(u), atol=1e-14)
    for op in ("elevate", "insert_knot"):
        out = client.post("/api/edit", json={"op": op, "curve": spec})
        assert out.status_code == 200, out.text
        again = client.post("/api/curve", json={**out.json(), "basis": False}).json()
        v = np.array(again["curve"]["u"])
        np.testing.assert_allclose(np.array(again["curve"]["points"]), curve(v), atol=1e-12)


# --------------------------------------------------------------------------------------
# Bad input: 4xx JSON, and the server keeps answering
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "raw",
    [b"{", b"", b"{'degree': 3}", b'{"a": 1,}', b"\xff\xfe\x00", b"[" * 200_000, b"null null"],
    ids=["open", "empty", "quotes", "trailing-comma", "bad-utf8", "deep", "two-values"],
)
@pytest.mark.parametrize(
    "path", ["/api/curve", "/api/symbolic", "/api/save", "/api/load", "/api/edit"]
)
def test_malformed_json(client: TestClient, path: str, raw: bytes) -> None:
    body = _error(_post(client, path, raw), 400, "JSONError")
    assert "JSON" in body["error"]
    _alive(client)


def test_huge_bodies(client: TestClient) -> None:
    big = json.dumps(_spec(control_points=[[1.0, 2.0]] * 200_000)).encode()
    assert len(big) > MAX_BODY
    body = _error(_post(client, "/api/curve", big), 413, "PayloadTooLarge")
    assert str(MAX_BODY) in body["error"]

    def chunks() -> Iterator[bytes]:  # no Content-Length: counted as it streams
        for _ in range(MAX_BODY // 10_000 + 2):
            yield b" " * 10_000

    _error(_post(client, "/api/curve", chunks()), 413, "PayloadTooLarge")  # type: ignore[arg-type]
    lying = client.post(
        "/api/curve",
        content=b"{}",
        headers={"content-type": "application/json", "content-length": "x"},
    )
    assert 400 <= lying.status_code < 500
    _alive(client)


def test_too_many_points_within_the_body_limit(client: TestClient) -> None:
    body = _error(client.post("/api/curve", json=_spec(control_points=[[0, 0]] * 2001)), 422)
    assert body["field"] == "control_points" and "2000" in body["error"]


@pytest.mark.parametrize(
    ("text", "field"),
    [
        ('{"control_points": [[NaN, 0], [1, 1]], "degree": 1}', "control_points"),
        ('{"control_points": [[0, 0], [1, Infinity]], "degree": 1}', "control_points"),
        ('{"control_points": [[0, 0], [1, -Infinity]], "degree": 1}', "control_points"),
        ('{"control_points": [[0, 0], [1, 1e999]], "degree": 1}', "control_points"),
        ('{"control_points": [[0, 0], [1, 1]], "degree": 1, "t": NaN}', "t"),
        (
            '{"control_points": [[0, 0], [1, 1]], "degree": 1, "knot_type": "custom",'
            ' "knots": [0, 0, NaN, 1]}',
            "knots",
        ),
        ('{"control_points": [[0, 0], [1, 1]], "degree": 1, "weights": [1, NaN]}', "weights"),
    ],
)
def test_nan_and_infinity_are_refused(client: TestClient, text: str, field: str) -> None:
    body = _error(_post(client, "/api/curve", text.encode()), 422, "ValidationError")
    assert body["field"] == field
    assert "finite" in body["error"]
    _alive(client)


def test_nan_in_a_saved_file_is_refused(client: TestClient) -> None:
    text = '{"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0, NaN], [1, 1]]}'
    body = _error(client.post("/api/load", json={"text": text}), 422, "FormatError")
    assert "finite" in body["error"]


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"degree": "3"}, "degree"),
        ({"degree": 2.0}, "degree"),
        ({"degree": True}, "degree"),
        ({"degree": -1}, "degree"),
        ({"degree": 10**30}, "degree"),
        ({"control_points": [[0, 0, 0]] * 4}, "control_points"),
        ({"control_points": [[0, "1"]] * 4}, "control_points"),
        ({"control_points": {"0": [0, 0]}}, "control_points"),
        ({"control_points": []}, "control_points"),
        ({"knot_type": "open"}, "knot_type"),
        ({"kind": "nurbs"}, "kind"),
        ({"t": 1.5}, "t"),
        ({"t": "0.5"}, "t"),
        ({"selected": -1}, "selected"),
        ({"periodic": "yes"}, "periodic"),
        ({"samples": 10**9}, "samples"),
        ({"colour": "red"}, "colour"),
    ],
)
def test_wrong_types_are_refused(client: TestClient, change: dict[str, Any], field: str) -> None:
    body = _error(client.post("/api/curve", json=_spec(**change)), 422, "ValidationError")
    assert body["field"] == field, body
    assert body["detail"]
    _alive(client)


def test_missing_and_non_object_bodies(client: TestClient) -> None:
    _error(client.post("/api/curve", json={"degree": 3}), 422, "ValidationError")
    _error(client.post("/api/curve", json=[1, 2, 3]), 422, "ValidationError")
    _error(client.post("/api/load", json={"text": 3}), 422, "ValidationError")
    _error(client.post("/api/edit", json={"op": "explode", "curve": _spec()}), 422)
    _alive(client)


@pytest.mark.parametrize(
    ("change", "kind", "field", "words"),
    [
        ({"degree": 9}, "DegreeError", "degree", "needs at least 10 control points"),
        ({"control_points": SQUARE6[:2], "knot_type": "closed"}, "DegreeError", "degree", "needs"),
        ({"knot_type": "custom", "knots": [0, 0, 1, 1]}, "KnotError", "knots", "knots must number"),
        (
            {"knot_type": "custom", "knots": [0, 0, 0, 0, 1, 0.5, 3, 4, 5, 5, 5, 5]},
            "KnotError",
            "knots",
            "non-decreasing",
        ),
        ({"knot_type": "custom"}, "KnotError", "knots", "needs knots"),
        ({"selected": 8}, "ControlPointError", "selected", "not a control point"),
        (
            {"kind": "bezier", "control_points": [[0, 0]] * 70},
            "DegreeError",
            "degree",
            "up to degree",
        ),
    ],
)
def test_curves_knotwork_refuses(
    client: TestClient, change: dict[str, Any], kind: str, field: str, words: str
) -> None:
    body = _error(client.post("/api/curve", json=_spec(**change)), 422, kind)
    assert body["field"] == field and words in body["error"], body
    _alive(client)


def test_other_http_errors_are_json(client: TestClient) -> None:
    _error(client.get("/api/nothing"), 404)
    _error(client.get("/api/curve"), 405)
    body = _error(_post(client, "/api/curve", b"{}", "text/plain"), 415)
    assert "application/json" in body["error"]
    body = _error(client.get("/api/health", headers={"host": "attacker.example"}), 400, "Host")
    _alive(client)


def test_default_app_answers_only_local_hosts() -> None:
    with TestClient(create_app(), base_url="http://127.0.0.1:8000") as c:
        assert c.get("/api/health").status_code == 200
    with TestClient(create_app(), base_url="http://localhost") as c:
        assert c.get("/api/health").status_code == 200
    with TestClient(create_app()) as c:  # Host: testserver
        assert c.get("/api/health").status_code == 400


# --------------------------------------------------------------------------------------
# The command
# --------------------------------------------------------------------------------------


def test_cli_parser() -> None:
    import argparse

    parser = argparse.ArgumentParser(prog="knotwork")
    add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["studio"])
    assert (args.port, args.browser, args.file) == (0, True, None)
    args = parser.parse_args(["studio", "--port", "8765", "--no-browser", "a.json"])
    assert (args.port, args.browser, args.file) == (8765, False, "a.json")
    with pytest.raises(SystemExit):
        parser.parse_args(["studio", "--port", "70000"])


def _start(*extra: str) -> tuple[subprocess.Popen[str], str]:
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "knotwork.studio", "--no-browser", *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    assert proc.stdout is not None
    line = proc.stdout.readline()
    return proc, line


def test_command_serves_on_loopback_and_prints_the_address() -> None:
    proc, line = _start(str(EXAMPLES / "notes-degree1.json"))
    try:
        match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        assert match, line
        url = match.group(0)
        with urllib.request.urlopen(url + "api/initial", timeout=10) as response:
            body = json.loads(response.read())
        assert body["source"].endswith("notes-degree1.json")
        assert body["curve"]["degree"] == 1
        with urllib.request.urlopen(url, timeout=10) as response:
            assert b"knotwork studio" in response.read()
    finally:
        proc.terminate()
        proc.communicate(timeout=10)


def test_command_reports_a_bad_file_and_a_busy_port(tmp_path: Path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"degree": 3, "knots": [0, 1], "control_points": [[0, 0]]}')
    proc = subprocess.run(
        [sys.executable, "-m", "knotwork.studio", "--no-browser", str(bad)],
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert proc.returncode == 2 and "knotwork: error:" in proc.stderr and "bad.json" in proc.stderr
    first, line = _start()
    try:
        port = re.search(r":(\d+)/", line).group(1)  # type: ignore[union-attr]
        busy = subprocess.run(
            [sys.executable, "-m", "knotwork.studio", "--no-browser", "--port", port],
            capture_output=True,
            text=True,
            timeout=30,
        )
        assert busy.returncode == 2 and f"127.0.0.1:{port}" in busy.stderr
    finally:
        first.terminate()
        first.communicate(timeout=10)


# --------------------------------------------------------------------------------------
# Issue 15: pieces and jumps, closed curves with their own knots, the numbers at u
# --------------------------------------------------------------------------------------


def test_a_discontinuous_curve_comes_in_pieces_with_its_one_sided_values(
    client: TestClient,
) -> None:
    points = [[0, 0], [1, 2], [2, 2], [3, 0], [4, 0], [5, 1], [6, 1], [7, 0]]
    knots = [0, 0, 0, 0, 1, 1, 1, 1, 5, 5, 5, 5]
    spec = {"knot_type": "custom", "knots": knots, "control_points": points, "samples": 40}
    body = client.post("/api/curve", json=spec).json()
    # closed form: two clamped cubic Bezier pieces, P(1-) = p_3 and P(1) = p_4
    assert [p["interval"] for p in body["pieces"]] == [[0, 1], [1, 5]]
    assert [p["start"] for p in body["pieces"]] == [[0, 0], [4, 0]]
    assert [p["end"] for p in body["pieces"]] == [[3, 0], [7, 0]]
    assert body["jumps"] == [{"u": 1.0, "left": [3.0, 0.0], "right": [4.0, 0.0]}]
    curve = kw.BSpline(knots, points, 3)
    u, drawn = np.asarray(body["curve"]["u"]), np.asarray(body["curve"]["points"])
    a, b = body["pieces"][1]["range"]
    np.testing.assert_allclose(drawn[a:b], curve(u[a:b]), atol=1e-12)
    # the polyline runs through every piece, the break twice (left limit, then value)
    assert body["pieces"][0]["range"][1] == a and list(u).count(1.0) == 2
    assert [s["range"] for s in body["segments"]] == [p["range"] for p in body["pieces"]]


def test_degree_zero_is_one_point_per_span(client: TestClient) -> None:
    points = [[0, 0], [1, 2], [2, 2], [3, 0]]
    body = client.post("/api/curve", json={"degree": 0, "control_points": points}).json()
    assert [p["isolated"] for p in body["pieces"]] == [True] * 4
    assert [p["start"] for p in body["pieces"]] == points
    assert [(j["u"], j["left"], j["right"]) for j in body["jumps"]] == [
        (1.0, points[0], points[1]),
        (2.0, points[1], points[2]),
        (3.0, points[2], points[3]),
    ]


def test_a_closed_curve_takes_its_own_periodic_knots(client: TestClient) -> None:
    closed = client.post("/api/curve", json={"knot_type": "closed", "control_points": CUBIC8})
    listed = closed.json()["knots"]["values"]
    assert len(listed) == 15
    assert "mod (n + 1)" in closed.json()["knots"]["closed_rule"]
    # the listed knots typed back, then a non-uniform periodic vector: still closed
    knots = [-3, -2, -1, 0, 1, 2, 3.5, 4, 5, 6, 7, 8, 9, 10, 11.5]
    for typed in (listed, knots):
        spec = {"knot_type": "closed", "knots": typed, "control_points": CUBIC8}
        body = client.post("/api/curve", json=spec).json()
        assert body["knots"]["values"] == typed and body["periodic"] is True
        assert len(body["pieces"]) == 1
        drawn = body["curve"]["points"]
        np.testing.assert_allclose(drawn[0], drawn[-1], atol=1e-12)
    wrapped = np.asarray(CUBIC8)[(np.arange(11) - 3) % 8]
    curve = kw.BSpline(knots, wrapped, 3, periodic=True)
    np.testing.assert_allclose(body["curve"]["points"], curve(body["curve"]["u"]), atol=1e-12)
    # the notes' closed curve edited keeps its closure: knot insertion stays closed
    edited = client.post("/api/edit", json={"op": "insert_knot", "curve": spec}).json()
    assert edited["knot_type"] == "closed" and len(edited["control_points"]) == 9
    # a wrong count: the closed curve's rule, in the notes' words
    wrong = client.post("/api/curve", json={**spec, "knots": list(range(12))})
    assert wrong.status_code == 422
    error = wrong.json()
    assert error["field"] == "knots" and error["rule"] == "knot_count"
    assert "8 + 6 + 1 = 15 knots, got 12" in error["error"] and "wrapped" in error["error"]
    # spacing that does not repeat: knotwork's own periodic rule
    bad = client.post("/api/curve", json={**spec, "knots": [*knots[:6], 3.2, *knots[7:]]})
    assert bad.status_code == 422 and bad.json()["rule"] == "periodic"


@pytest.mark.parametrize("weights", [None, [1, 2, 1, 3, 1, 1, 0.5, 1]])
def test_the_numbers_at_u_are_knotworks(client: TestClient, weights: Any) -> None:
    spec = {"control_points": CUBIC8, "t": 0.37, "weights": weights}
    c = client.post("/api/curve", json=spec).json()["construction"]
    if weights is None:
        curve: Any = kw.BSpline.clamped(CUBIC8, 3)
        basis = kw.basis(curve.knots, 3, [c["u"]])[0]
    else:
        curve = kw.NURBS(kw.KnotVector.clamped(8, 3), CUBIC8, weights=weights, degree=3)
        basis = curve.rational_basis(c["u"])
    net = curve.de_boor(c["u"])
    assert c["span"] == net.span and c["levels"] == [lv.tolist() for lv in net.levels]
    j = net.span
    assert c["basis_values"] == basis[j - 3 : j + 1].tolist()
    assert c["basis_sum"] == pytest.approx(1.0, abs=1e-15)
    assert c["derivative"] == curve(c["u"], 1).tolist()
    assert c["function_points"] == list(range(j - 3, j + 1))


def test_the_notes_misprinted_knots_are_recognised_where_they_are_typed(
    client: TestClient,
) -> None:
    five = CUBIC8[:5]
    # the notes' eight knots for a cubic on 5 points: refused, with the right vector
    spec = {"knot_type": "custom", "knots": [0, 0, 0, 0, 1, 2, 2, 2], "control_points": five}
    r = client.post("/api/curve", json=spec)
    assert r.status_code == 422
    error = r.json()
    assert error["field"] == "knots" and error["type"] == "KnotError"
    assert "lecture notes" in error["error"] and "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in error["error"]
    # the notes' periodic (0, ..., 6, 8): a valid vector, but not the uniform one they mean
    spec = {"knot_type": "custom", "knots": [0, 1, 2, 3, 4, 5, 6, 8], "control_points": CUBIC8[:4]}
    body = client.post("/api/curve", json=spec).json()
    assert "(0, 1, 2, 3, 4, 5, 6, 7)" in body["knots"]["erratum"]
    assert body["knots"]["values"] == [0, 1, 2, 3, 4, 5, 6, 8]  # drawn as typed
    right = {**spec, "knots": list(range(8))}
    assert client.post("/api/curve", json=right).json()["knots"]["erratum"] is None


def test_first_equal_to_last_on_periodic_knots_is_named_the_notes_erratum(
    client: TestClient,
) -> None:
    # the notes: "used to generate closed curves (when first = last control points)"
    points = [*CUBIC8[:5], CUBIC8[0]]
    body = client.post("/api/curve", json={"knot_type": "unclamped", "control_points": points})
    words = body.json()["knots"]["erratum"]
    assert "does not close the curve" in words and "wraps degree points" in words
    ends = (
        np.asarray(body.json()["pieces"][0]["start"]),
        np.asarray(body.json()["pieces"][-1]["end"]),
    )
    curve = kw.BSpline.unclamped(points, 3)
    a, b = curve.domain
    np.testing.assert_allclose(ends, [curve(a), curve(b)], atol=1e-12)
    assert np.linalg.norm(curve(a) - curve(b)) > 0.1  # open, as the erratum says
    closed = client.post("/api/curve", json={"knot_type": "closed", "control_points": points[:5]})
    assert closed.json()["knots"]["erratum"] is None
