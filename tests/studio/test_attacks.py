"""The studio attacked (issue 10's list): each attack, passing or failing before, a test.

- it binds 127.0.0.1 only, and no flag or environment variable moves it;
- it answers only a local Host, the header read as a URL authority reads it;
- it serves nothing outside ``static/``, answers no foreign origin, and refuses
  cross-origin "simple" requests (form and text bodies) with 415;
- it caps bodies at 1 MB, and its own 400/413 answers carry the security headers
  every response carries;
- a JSON body with a key given twice is refused, not read with its last value;
- no request answers 5xx: numbers beyond float64's range in the result, knots whose
  powers underflow, exact rationals too long to print, saved files nested too deep,
  and requests mutated from the OpenAPI schema all get a 4xx JSON error that names the
  request field at fault.
"""

from __future__ import annotations

import asyncio
import json
import os
import re
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import knotwork as kw
from knotwork.studio.cli import add_parser
from knotwork.studio.server import MAX_BODY, authority_host, create_app, listen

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
SECURITY_HEADERS = ("x-content-type-options", "referrer-policy", "content-security-policy")


def _subclasses(cls: type) -> set[str]:
    return {cls.__name__}.union(*(_subclasses(sub) for sub in cls.__subclasses__()))


#: The names of knotwork's typed errors (what a refused curve's "type" may be).
CURVE_ERRORS = _subclasses(kw.CurveError)
OPENAPI: dict[str, Any] = create_app().fastapi.openapi()


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(allowed_hosts=["testserver"])) as c:
        yield c


def _spec(**change: Any) -> dict[str, Any]:
    return {"control_points": CUBIC8, "degree": 3, **change}


def _secure(headers: Any) -> None:
    for name in SECURITY_HEADERS:
        assert name in headers, (name, dict(headers))
    assert headers["x-content-type-options"] == "nosniff"


def _refused(response: Any, status: int, field: str | None, *words: str) -> dict[str, Any]:
    """A 4xx JSON error naming ``field`` and containing ``words``, security headers on."""
    assert response.status_code == status, response.text
    _secure(response.headers)
    body: dict[str, Any] = response.json()
    assert body["field"] == field, body
    for word in words:
        assert word in body["error"], (word, body)
    return body


# --------------------------------------------------------------------------------------
# Raw ASGI: headers exactly as sent (two Host headers, none, odd bytes)
# --------------------------------------------------------------------------------------


def _asgi(
    app: Any, headers: list[tuple[bytes, bytes]], method: str = "GET", path: str = "/api/health"
) -> tuple[int, dict[bytes, bytes], bytes]:
    sent: list[dict[str, Any]] = []

    async def receive() -> dict[str, Any]:
        return {"type": "http.request", "body": b"", "more_body": False}

    async def send(message: dict[str, Any]) -> None:
        sent.append(message)

    scope = {
        "type": "http",
        "asgi": {"version": "3.0"},
        "http_version": "1.1",
        "method": method,
        "scheme": "http",
        "path": path,
        "raw_path": path.encode(),
        "query_string": b"",
        "root_path": "",
        "headers": headers,
        "client": ("127.0.0.1", 5000),
        "server": ("127.0.0.1", 8000),
    }
    asyncio.run(app(scope, receive, send))
    start = sent[0]
    body = b"".join(m.get("body", b"") for m in sent[1:])
    return start["status"], dict(start["headers"]), body


LOCAL_HOSTS = ["127.0.0.1", "127.0.0.1:8000", "localhost:1", "LOCALHOST", "[::1]:8000", "[::1]"]
FOREIGN_HOSTS = [
    "attacker.example",
    "evil.com:8000",
    "127.0.0.1:8000@evil.com",  # a URL authority: user "127.0.0.1", password "8000"
    "127.0.0.1@evil.com",
    "localhost:80@evil.com:80",
    "evil.com@127.0.0.1:8000",  # userinfo is never part of a Host header
    "127.0.0.1.evil.com",
    "localhost.evil.com:8000",
    "127.0.0.1:80/x",
    "127.0.0.1:80?x",
    "127.0.0.1#evil.com",
    "127.0.0.1:http",
    "127.0.0.1:99999999999999999999",
    "127.1",
    "0x7f000001",
    "[::1]evil.com",
    "[::1@evil.com]",
    "",
    " 127.0.0.1",
]


@pytest.mark.parametrize("host", LOCAL_HOSTS)
def test_local_hosts_are_answered(host: str) -> None:
    status, headers, _ = _asgi(create_app(), [(b"host", host.encode())])
    assert status == 200
    assert headers[b"x-content-type-options"] == b"nosniff"


@pytest.mark.parametrize("host", FOREIGN_HOSTS)
def test_foreign_hosts_are_refused(host: str) -> None:
    status, headers, body = _asgi(create_app(), [(b"host", host.encode())])
    assert status == 400, host
    assert json.loads(body)["type"] == "Host"
    assert headers[b"x-content-type-options"] == b"nosniff"


def test_host_header_missing_or_twice_is_refused() -> None:
    app = create_app()
    assert _asgi(app, [])[0] == 400
    two = [(b"host", b"127.0.0.1"), (b"host", b"evil.com")]
    assert _asgi(app, two)[0] == 400
    assert _asgi(app, two[::-1])[0] == 400


def test_authority_host_reads_a_url_authority() -> None:
    assert authority_host("127.0.0.1:8000@evil.com") is None
    assert authority_host("[::1]:80") == "[::1]"
    assert authority_host("LocalHost:80") == "localhost"
    assert authority_host("127.0.0.1:") == "127.0.0.1"


# --------------------------------------------------------------------------------------
# Where it listens
# --------------------------------------------------------------------------------------


def _answers_on_127_0_0_2(port: int) -> bool:
    """Whether ``port`` accepts a connection at 127.0.0.2: this machine too, which a
    socket bound to 127.0.0.1 does not answer."""
    probe = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    probe.settimeout(2)
    try:
        return probe.connect_ex(("127.0.0.2", port)) == 0
    finally:
        probe.close()


def test_listens_on_loopback_only() -> None:
    sock = listen()
    try:
        host, port = sock.getsockname()
        assert host == "127.0.0.1" and port > 0
        assert not _answers_on_127_0_0_2(port)
    finally:
        sock.close()


def test_no_flag_moves_the_address() -> None:
    import argparse

    parser = argparse.ArgumentParser(prog="knotwork")
    add_parser(parser.add_subparsers(dest="command"))
    for flag in ("--host", "--bind", "--address", "--listen"):
        with pytest.raises(SystemExit):
            parser.parse_args(["studio", flag, "0.0.0.0"])


def test_no_environment_variable_moves_the_address() -> None:
    env = {
        **os.environ,
        "PYTHONUNBUFFERED": "1",
        **{k: "0.0.0.0" for k in ("HOST", "KNOTWORK_HOST", "KNOTWORK_STUDIO_HOST", "UVICORN_HOST")},
        "BIND": "0.0.0.0:0",
    }
    proc = subprocess.Popen(
        [sys.executable, "-m", "knotwork.studio", "--no-browser"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        assert match, line
        assert not _answers_on_127_0_0_2(int(match.group(1)))
    finally:
        proc.terminate()
        proc.communicate(timeout=10)


# --------------------------------------------------------------------------------------
# Files, origins, content types, sizes
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "path",
    [
        "/static/../server.py",
        "/static/%2e%2e/server.py",
        "/static/..%2fserver.py",
        "/static/%2e%2e%2f%2e%2e%2fio.py",
        "/static/....//server.py",
        "/static//etc/passwd",
        "/static/%2fetc%2fpasswd",
        "/static/..\\server.py",
        "/static/studio.js%00.py",
        "/../../pyproject.toml",
        "/server.py",
        "/api/../server.py",
    ],
)
def test_nothing_outside_static_is_served(client: TestClient, path: str) -> None:
    r = client.get(path)
    assert 400 <= r.status_code < 500, (path, r.status_code)
    assert "def create_app" not in r.text and "root:" not in r.text and "[project]" not in r.text
    _secure(r.headers)


def test_no_foreign_origin_is_answered(client: TestClient) -> None:
    evil = {"origin": "http://evil.example"}
    for r in (
        client.get("/api/health", headers=evil),
        client.post("/api/curve", json=_spec(), headers=evil),
        client.options("/api/curve", headers={**evil, "access-control-request-method": "POST"}),
    ):
        assert "access-control-allow-origin" not in r.headers
        assert "access-control-allow-credentials" not in r.headers
        _secure(r.headers)
    assert client.options("/api/curve", headers=evil).status_code == 405


@pytest.mark.parametrize(
    "content_type",
    [
        "text/plain",
        "application/x-www-form-urlencoded",
        "multipart/form-data; boundary=x",
        "text/plain; charset=utf-8",
        "application/json-patch+json",
        "",
    ],
)
def test_cross_origin_simple_requests_get_415(client: TestClient, content_type: str) -> None:
    body = json.dumps(_spec()).encode()
    headers = {"content-type": content_type, "origin": "http://evil.example"}
    r = client.post("/api/curve", content=body, headers=headers)
    _refused(r, 415, None, "application/json")


def test_body_cap_is_one_megabyte(client: TestClient) -> None:
    assert MAX_BODY == 1_000_000
    spec = json.dumps(_spec()).encode()
    exact = spec + b" " * (MAX_BODY - len(spec))
    ok = client.post("/api/curve", content=exact, headers={"content-type": "application/json"})
    assert ok.status_code == 200 and len(exact) == MAX_BODY
    _secure(ok.headers)
    over = client.post(
        "/api/curve", content=exact + b" ", headers={"content-type": "application/json"}
    )
    _refused(over, 413, None, str(MAX_BODY))
    for length in ("-1", "1e9", "x"):
        r = client.post(
            "/api/curve",
            content=b"{}",
            headers={"content-type": "application/json", "content-length": length},
        )
        _refused(r, 400, None, "Content-Length")


@pytest.mark.parametrize(
    "raw", [b"{", b"\xff\xfe", b"[" * 100_000], ids=["open", "not-utf8", "deep"]
)
def test_the_guards_own_answers_carry_the_headers(client: TestClient, raw: bytes) -> None:
    r = client.post("/api/curve", content=raw, headers={"content-type": "application/json"})
    _refused(r, 400, None, "JSON")


def test_every_kind_of_answer_carries_the_headers(client: TestClient) -> None:
    answers = [
        client.get("/"),
        client.get("/static/studio.js"),
        client.get("/api/health"),
        client.get("/openapi.json"),
        client.get("/api/nothing"),
        client.get("/api/curve"),
        client.post("/api/curve", json=_spec(degree=9)),
        client.post("/api/curve", json={"degree": "x"}),
        client.get("/api/health", headers={"host": "evil.example"}),
    ]
    assert [r.status_code for r in answers] == [200, 200, 200, 200, 404, 405, 422, 422, 400]
    for r in answers:
        _secure(r.headers)


@pytest.mark.parametrize(
    "raw",
    [
        b'{"control_points": [[0, 0], [1, 1]], "degree": 1, "degree": 7}',
        b'{"control_points": [[0, 0], [1, 1]], "degree": 1, "t": 0.1, "t": 0.9}',
        b'{"op": "elevate", "curve": {"control_points": [[0, 0], [1, 1]], "degree": 1},'
        b' "op": "insert_knot"}',
        b'{"op": "elevate", "curve": {"control_points": [[0, 0]], "control_points": [[1, 1]]}}',
    ],
    ids=["degree", "t", "op", "nested"],
)
def test_duplicate_keys_are_refused(client: TestClient, raw: bytes) -> None:
    for path in ("/api/curve", "/api/edit"):
        r = client.post(path, content=raw, headers={"content-type": "application/json"})
        body = _refused(r, 400, None, "duplicate key")
        assert body["type"] == "JSONError"


# --------------------------------------------------------------------------------------
# The five 500s: each a 4xx (or an answer) now, naming the field at fault
# --------------------------------------------------------------------------------------


def _no_5xx(response: Any, field: str) -> None:
    """An answer, or a knotwork error naming ``field``: never a 5xx."""
    assert response.status_code < 500, response.text
    _secure(response.headers)
    if response.status_code != 200:
        body = response.json()
        assert response.status_code == 422, body
        assert body["type"] in CURVE_ERRORS and body["field"] == field, body


def test_coordinates_near_the_largest_float(client: TestClient) -> None:
    points = [[0, 0], [1.7e308, 1.7e308], [-1.7e308, 1], [1, 1]]
    for path in ("/api/curve", "/api/save", "/api/symbolic"):
        _no_5xx(client.post(path, json=_spec(control_points=points)), "control_points")
    for op in ("elevate", "insert_knot"):
        out = client.post("/api/edit", json={"op": op, "curve": _spec(control_points=points)})
        _no_5xx(out, "control_points")
    r = client.post("/api/curve", json=_spec(control_points=points))
    if r.status_code == 422:
        assert "1.7e+308" in r.json()["error"]


def test_bezier_of_65_points_near_1e300(client: TestClient) -> None:
    points = [[1e300 * ((i % 3) - 1), 1e300 * (((7 * i) % 5) - 2)] for i in range(65)]
    r = client.post("/api/curve", json={"kind": "bezier", "control_points": points})
    _no_5xx(r, "control_points")


def test_cubic_on_knots_1e_200_apart(client: TestClient) -> None:
    knots = [0, 0, 0, 0, 1e-200, 2e-200, 3e-200, 4e-200, 5e-200, 5e-200, 5e-200, 5e-200]
    spec = _spec(knot_type="custom", knots=knots)
    r = client.post("/api/curve", json=spec)
    _no_5xx(r, "knots")
    if r.status_code == 422:
        assert "1e-200" in r.json()["error"]
    else:
        assert all(map(lambda p: abs(p[0]) <= 8, r.json()["curve"]["points"]))


def test_symbolic_on_knots_1e_300_and_1e300_answers_at_once(client: TestClient) -> None:
    points = [[i, i % 2] for i in range(14)]
    for knots in ([0] * 13 + [1e-300, 1e300] + [1e300] * 12, [0] * 13 + [1e-300] + [1e300] * 13):
        spec = _spec(control_points=points, degree=12, knot_type="custom", knots=knots)
        start = time.perf_counter()
        r = client.post("/api/symbolic", json=spec)
        elapsed = time.perf_counter() - start
        _no_5xx(r, "knots")
        assert r.status_code == 422 and "1e-300" in r.json()["error"]
        # refused from the knots' sizes before any exact arithmetic (it took a second)
        assert elapsed < 0.5, elapsed


def test_load_of_a_curve_nested_5000_deep(client: TestClient) -> None:
    deep = "[" * 5000 + "]" * 5000
    text = '{"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0, 0], [1, 1]], "x": %s}'
    r = client.post("/api/load", json={"text": text % deep})
    body = _refused(r, 422, "text", "nested")
    assert body["type"] == "FormatError"
    dup = '{"degree": 1, "degree": 2, "knots": [0, 0, 1, 1], "control_points": [[0, 0], [1, 1]]}'
    _refused(client.post("/api/load", json={"text": dup}), 422, "text", "duplicate")


# --------------------------------------------------------------------------------------
# Requests mutated from the OpenAPI schema: never a 5xx
# --------------------------------------------------------------------------------------

HOSTILE_VALUES: list[Any] = [
    None,
    True,
    0,
    -1,
    2**63,
    -(2**64),
    10**400,
    0.5,
    1.7e308,
    -1.7e308,
    1e-300,
    5e-324,
    "",
    "x" * 300,
    "1e308",
    [],
    [[]],
    [[0, 0]],
    [[1e308, -1e308]] * 3,
    [[0, 0]] * 70,
    [0, 0, 0, 1e-300, 1e300, 1e300, 1e300],
    [1e-200 * i for i in range(12)],
    {},
    {"a": 1},
]


def _fields(path: str) -> list[str]:
    """The request body's fields of a POST endpoint, from its OpenAPI schema."""
    body = OPENAPI["paths"][path]["post"]["requestBody"]["content"]["application/json"]
    name = body["schema"]["$ref"].rsplit("/", 1)[-1]
    return sorted(OPENAPI["components"]["schemas"][name]["properties"])


SAVED = {"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0, 0], [1, 1]]}
VALID: dict[str, dict[str, Any]] = {
    "/api/curve": _spec(selected=2),
    "/api/symbolic": _spec(),
    "/api/save": _spec(name="c"),
    "/api/load": {"text": json.dumps(SAVED)},
    "/api/edit": {"op": "elevate", "curve": _spec()},
}


@st.composite
def _mutated(draw: st.DrawFn) -> tuple[str, Any]:
    """A valid request with one to three fields replaced by hostile values or dropped."""
    path = draw(st.sampled_from(sorted(VALID)))
    body = json.loads(json.dumps(VALID[path]))
    nested = path == "/api/edit" and draw(st.booleans())
    target = body["curve"] if nested else body
    fields = _fields("/api/curve") if nested else _fields(path)
    for _ in range(draw(st.integers(1, 3))):
        name = draw(st.sampled_from(fields))
        if draw(st.integers(0, 9)) == 0:
            target.pop(name, None)
        else:
            target[name] = draw(st.sampled_from(HOSTILE_VALUES))
    return path, body


def test_mutated_requests_never_answer_5xx(client: TestClient) -> None:
    assert {p for p, ops in OPENAPI["paths"].items() if "post" in ops} == set(VALID)
    seen: set[int] = set()

    @settings(
        max_examples=300,
        deadline=None,
        derandomize=True,
        suppress_health_check=list(HealthCheck),
        database=None,
    )
    @given(_mutated())
    def one(request: tuple[str, Any]) -> None:
        path, body = request
        r = client.post(path, json=body)
        seen.add(r.status_code)
        assert r.status_code < 500, (path, body, r.text)
        _secure(r.headers)
        if r.status_code != 200:
            error = r.json()
            assert set(error) >= {"error", "type", "field"}, error

    one()
    assert 422 in seen and 200 in seen


@pytest.mark.parametrize(
    ("change", "field", "rule", "value"),
    [
        (
            {"knot_type": "custom", "knots": [0, 0, 0, 0, 1, 0.5, 3, 4, 5, 5, 5, 5]},
            "knots",
            "non_decreasing",
            0.5,
        ),
        ({"degree": 9}, "degree", "enough_control_points", 9),
        ({"selected": 8}, "selected", "index_in_range", 8),
        ({"weights": [1, 1, -2, 1, 1, 1, 1, 1]}, "weights", "positive", -2.0),
    ],
)
def test_refusals_carry_the_errors_argument_rule_and_value(
    client: TestClient, change: dict[str, Any], field: str, rule: str, value: Any
) -> None:
    body = _refused(client.post("/api/curve", json=_spec(**change)), 422, field)
    assert (body["rule"], body["value"]) == (rule, value), body
    assert body["type"] in CURVE_ERRORS
