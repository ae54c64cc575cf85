"""The studio's web server: a FastAPI app (:func:`create_app`) and :func:`run`.

The app serves the static page under ``/`` and the JSON API under ``/api``, described
by its OpenAPI schema at ``/openapi.json`` (the interactive docs page is off: it
would load its scripts from a CDN, and the studio works offline). Every error is a
JSON object ``{"error", "type", "field", "detail"}`` with a 4xx status:

- 400: the body is not JSON (or nested too deep), or the Host header is not local;
- 413: the body exceeds ``max_body`` bytes (1 MB by default);
- 422: the JSON does not fit the schema (wrong type, NaN or Infinity, unknown field)
  or knotwork refuses the curve (its message, e.g. ``KnotError``).

The server binds to 127.0.0.1 only and answers only requests whose Host is local
(a page elsewhere cannot reach it through DNS rebinding).

This module does not use ``from __future__ import annotations``: FastAPI reads the
endpoint annotations at run time.
"""

import json
import math
import os
import re
import socket
import threading
import webbrowser
from collections.abc import Awaitable, MutableMapping, Sequence
from pathlib import Path
from typing import Any, Callable, Optional

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from pydantic import ValidationError
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException as StarletteHTTPException

from .. import __version__
from ..errors import CurveError
from ..io import load
from . import api
from .models import (
    CurveResponse,
    CurveSpec,
    EditRequest,
    ErrorResponse,
    Health,
    InitialResponse,
    LoadRequest,
    PresetList,
    SaveResponse,
    SymbolicResponse,
)
from .presets import PRESETS

__all__ = ["MAX_BODY", "create_app", "listen", "run"]

#: The largest request body accepted, in bytes.
MAX_BODY = 1_000_000
#: /api/curve requests up to this many control points x samples run on the event loop.
_INLINE_WORK = 500 * 2000

STATIC = Path(__file__).resolve().parent / "static"

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

_ERRORS: dict[Any, dict[str, Any]] = {
    400: {"model": ErrorResponse, "description": "the body is not JSON"},
    413: {"model": ErrorResponse, "description": "the body is too large"},
    415: {"model": ErrorResponse, "description": "the body is not sent as application/json"},
    422: {"model": ErrorResponse, "description": "invalid input, with knotwork's message"},
}

_SECURITY_HEADERS = [
    (b"x-content-type-options", b"nosniff"),
    (b"referrer-policy", b"no-referrer"),
    (
        b"content-security-policy",
        b"default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; "
        b"connect-src 'self'; frame-ancestors 'none'",
    ),
]


def _error_body(
    message: str,
    kind: str,
    field: Optional[str] = None,
    detail: Optional[list[Any]] = None,
    rule: Optional[str] = None,
    value: Any = None,
) -> dict[str, Any]:
    return {
        "error": message,
        "type": kind,
        "field": field,
        "rule": rule,
        "value": value,
        "detail": detail,
    }


def _json_value(value: Any) -> Any:
    """An error's ``value`` as JSON: numbers and strings as they are, tuples as lists,
    non-finite floats and anything else as its text."""
    if isinstance(value, (bool, int, str)) or value is None:
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else repr(value)
    if isinstance(value, (tuple, list)) and len(value) <= 16:
        return [_json_value(v) for v in value]
    try:
        number = float(value)
    except (TypeError, ValueError, OverflowError):
        return repr(value)[:200]
    return number if math.isfinite(number) else repr(number)


async def _send_json(send: Send, status: int, body: dict[str, Any]) -> None:
    """The guard's own answers, with the same security headers as every other response."""
    data = json.dumps(body).encode()
    headers = [
        (b"content-type", b"application/json"),
        (b"content-length", str(len(data)).encode()),
    ]
    await send(
        {"type": "http.response.start", "status": status, "headers": headers + _SECURITY_HEADERS}
    )
    await send({"type": "http.response.body", "body": data})


#: A URL authority without its user part (RFC 3986, 3.2): ``host[:port]``, the host a
#: name, an IPv4 address or a bracketed IPv6 address.
_AUTHORITY = re.compile(r"(\[[0-9A-Fa-f:.]+\]|[^\[\]@/?#:\s]+)(?::([0-9]{0,5}))?")


def authority_host(value: str) -> Optional[str]:
    """The host of a ``Host`` header read as a URL authority, in lower case.

    ``None`` where the header is not a plain ``host[:port]``: a user part
    (``127.0.0.1:8000@evil.com`` is the host ``evil.com`` to a URL parser, and browsers
    never send one), a path, query or fragment, or a port that is not a number up to
    65535. Reading the host as "everything before the last colon" would take
    ``127.0.0.1:8000@evil.com`` for ``127.0.0.1:8000@evil.com`` and ``[::1]evil.com``
    for ``[::1]``.

    >>> authority_host("127.0.0.1:8000"), authority_host("127.0.0.1:8000@evil.com")
    ('127.0.0.1', None)
    """
    match = _AUTHORITY.fullmatch(value)
    if match is None or (match.group(2) and int(match.group(2)) > 65535):
        return None
    return match.group(1).lower()


def _duplicate_keys_refused(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """``json.loads``'s object hook: a key given twice is an error, not its last value."""
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise ValueError(f"duplicate key {key!r} in a JSON object (each key once)")
        out[key] = value
    return out


def parse_json(body: bytes) -> Any:
    """The request body as Python's ``json`` reads it, refusing duplicate keys."""
    return json.loads(body, object_pairs_hook=_duplicate_keys_refused)


class Guard:
    """ASGI middleware: local Host only, bodies up to ``max_body`` bytes, JSON that parses.

    The body is read whole (it is small), parsed once to catch what Python's ``json``
    cannot parse (including nesting deep enough to raise ``RecursionError``), then
    handed on unchanged. Security headers are added to every response.
    """

    def __init__(self, app: ASGIApp, max_body: int, allowed_hosts: Sequence[str]) -> None:
        self.app = app
        self.max_body = max_body
        self.allowed_hosts = {h.lower() for h in allowed_hosts}

    def _host_ok(self, scope: Scope) -> bool:
        if "*" in self.allowed_hosts:
            return True
        hosts = [v for k, v in scope.get("headers", []) if k == b"host"]
        if len(hosts) != 1:  # none, or two that could be read either way
            return False
        return authority_host(hosts[0].decode("latin-1")) in self.allowed_hosts

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        if not self._host_ok(scope):
            await _send_json(
                send, 400, _error_body("the studio answers only requests to 127.0.0.1", "Host")
            )
            return

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                message["headers"] = list(message.get("headers", [])) + _SECURITY_HEADERS
            await send(message)

        if scope["method"] not in ("POST", "PUT", "PATCH"):
            await self.app(scope, receive, send_with_headers)
            return
        headers = dict(scope.get("headers", []))
        length = headers.get(b"content-length")
        too_large = _error_body(
            f"the request body must be at most {self.max_body} bytes", "PayloadTooLarge"
        )
        if length is not None:
            try:
                declared = int(length)
            except ValueError:
                declared = -1
            if declared < 0:
                await _send_json(send, 400, _error_body("invalid Content-Length", "BadRequest"))
                return
            if declared > self.max_body:
                await _send_json(send, 413, too_large)
                return
        chunks: list[bytes] = []
        total = 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            total += len(chunk)
            if total > self.max_body:
                await _send_json(send, 413, too_large)
                return
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        content_type = headers.get(b"content-type", b"").split(b";")[0].strip().lower()
        if content_type != b"application/json":
            await _send_json(
                send,
                415,
                _error_body(
                    "the request body must be JSON (Content-Type: application/json)",
                    "UnsupportedMediaType",
                ),
            )
            return
        try:
            parse_json(body)
        except RecursionError:
            await _send_json(send, 400, _error_body("the JSON is nested too deeply", "JSONError"))
            return
        except ValueError as exc:  # JSONDecodeError and UnicodeDecodeError
            await _send_json(
                send, 400, _error_body(f"the request body is not valid JSON: {exc}", "JSONError")
            )
            return
        sent = False

        async def replay() -> Message:
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send_with_headers)


def _validation_message(errors: Sequence[Any]) -> tuple[str, Optional[str]]:
    """One line for the page: the first error's place and message, and its field."""
    if not errors:
        return "invalid request", None
    first = errors[0]
    loc = [str(x) for x in first.get("loc", ()) if x != "body"]
    field = loc[-1] if loc else None
    for part in loc:
        if part in CurveSpec.model_fields or part in ("text", "op"):
            field = part
    place = ".".join(loc) or "body"
    message = str(first.get("msg", "invalid"))
    value = first.get("input")
    shown = "" if isinstance(value, (dict, list)) or value is None else f", got {value!r}"
    if len(shown) > 80:
        shown = shown[:72] + "..."
    extra = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
    return f"{place}: {message}{shown}{extra}", field


def _jsonable(errors: Sequence[Any]) -> list[dict[str, Any]]:
    out = []
    for e in errors:
        item = {k: e[k] for k in ("type", "loc", "msg") if k in e}
        item["loc"] = [x if isinstance(x, (int, str)) else str(x) for x in item.get("loc", ())]
        out.append(item)
    return out


def _curve_error(exc: CurveError) -> JSONResponse:
    """knotwork's error as a 422: its message, class, rule and value, and the request
    field its argument names."""
    body = _error_body(
        str(exc),
        type(exc).__name__,
        api.error_field(exc),
        rule=exc.rule,
        value=_json_value(exc.value),
    )
    return JSONResponse(body, status_code=422)


def _json(body: dict[str, Any], spec: CurveSpec, server_ms: Optional[float] = None) -> JSONResponse:
    """``body`` as JSON; a number float64 could not hold (inf, NaN) is the curve's error.

    Rendering refuses non-finite numbers (``allow_nan=False``), so the check costs
    nothing when all is well; only then is the culprit looked for.
    """
    headers = {} if server_ms is None else {"Server-Timing": f"compute;dur={server_ms:.3f}"}
    try:
        return JSONResponse(body, headers=headers)
    except ValueError:
        return _curve_error(api.overflow_error(spec))


def create_app(
    initial: Optional[CurveSpec] = None,
    *,
    source: Optional[str] = None,
    max_body: int = MAX_BODY,
    allowed_hosts: Sequence[str] = ("127.0.0.1", "localhost", "[::1]"),
) -> Any:
    """The studio's ASGI app (a FastAPI app wrapped in :class:`Guard`).

    Parameters
    ----------
    initial : CurveSpec, optional
        The curve the page opens with (default: the notes' cubic on 8 points).
    source : str, optional
        The file it came from, shown on the page.
    max_body : int
        The largest request body accepted, in bytes.
    allowed_hosts : sequence of str
        Host header values answered (``"testserver"`` for Starlette's TestClient).

    Examples
    --------
    >>> app = create_app()
    >>> sorted(p for p in app.fastapi.openapi()["paths"] if p.startswith("/api/"))[:3]
    ['/api/curve', '/api/edit', '/api/health']
    """
    start_spec = initial if initial is not None else api.DEFAULT_SPEC
    app = FastAPI(
        title="knotwork studio",
        version=__version__,
        description=(
            "The JSON API of `knotwork studio`: the page sends the curve it edits and "
            "draws what comes back. Every number is computed by knotwork."
        ),
        docs_url=None,
        redoc_url=None,
    )

    @app.exception_handler(CurveError)
    async def on_curve_error(request: Request, exc: CurveError) -> JSONResponse:
        return _curve_error(exc)

    # A request the models refuse (FastAPI's RequestValidationError) and a model built
    # inside a handler that pydantic refuses (ValidationError) answer alike: 422.
    @app.exception_handler(RequestValidationError)
    @app.exception_handler(ValidationError)
    async def on_invalid(
        request: Request, exc: RequestValidationError | ValidationError
    ) -> JSONResponse:
        errors = exc.errors()
        message, field = _validation_message(errors)
        body = _error_body(message, "ValidationError", field, _jsonable(errors))
        return JSONResponse(body, status_code=422)

    @app.exception_handler(StarletteHTTPException)
    async def on_http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        body = _error_body(str(exc.detail), "HTTPException")
        return JSONResponse(body, status_code=exc.status_code, headers=exc.headers)

    @app.get("/api/health", response_model=Health, tags=["studio"])
    def health() -> dict[str, Any]:
        """Whether the server runs, and which optional parts of knotwork it found."""
        return {"status": "ok", "version": __version__}

    @app.get("/api/presets", response_model=PresetList, tags=["studio"])
    def presets() -> dict[str, Any]:
        """Every example and exercise of the notes, each opened by ``/#preset=NAME``."""
        return {"presets": PRESETS}

    @app.get("/api/initial", response_model=InitialResponse, tags=["studio"])
    def initial_curve() -> dict[str, Any]:
        """The curve the page opens with: the file given on the command line, or the
        notes' cubic B-spline on 8 points."""
        return {"curve": start_spec.model_dump(), "source": source}

    @app.post("/api/curve", response_model=CurveResponse, responses=_ERRORS, tags=["curve"])
    async def curve(spec: CurveSpec) -> Response:
        """The curve as the page draws it: polyline, knots, knot points, Bezier segments,
        the de Casteljau / de Boor construction at u with every level and the convex
        hull of the span, the selected point's interval of influence, the basis."""
        # A drag's request takes about a millisecond: it runs on the event loop, where a
        # worker thread's hop would cost more; a large one goes to a worker thread.
        if len(spec.control_points) * spec.samples <= _INLINE_WORK:
            body = api.curve_view(spec)
        else:
            body = await run_in_threadpool(api.curve_view, spec)
        return _json(body, spec, body["server_ms"])

    @app.post("/api/symbolic", response_model=SymbolicResponse, responses=_ERRORS, tags=["curve"])
    def symbolic(spec: CurveSpec) -> Response:
        """The exact polynomial of the span holding u (knotwork.symbolic), text and LaTeX."""
        return _json(api.symbolic_view(spec), spec)

    @app.post("/api/save", response_model=SaveResponse, responses=_ERRORS, tags=["files"])
    def save(spec: CurveSpec) -> Response:
        """The curve in the knotwork JSON save format."""
        return _json(api.save_document(spec), spec)

    @app.post("/api/load", response_model=CurveSpec, responses=_ERRORS, tags=["files"])
    def load_curve(request: LoadRequest) -> Response:
        """The studio's spec of a saved curve (the text of a knotwork JSON file)."""
        return JSONResponse(api.load_text(request.text).model_dump())

    @app.post("/api/edit", response_model=CurveSpec, responses=_ERRORS, tags=["curve"])
    def edit(request: EditRequest) -> Response:
        """The same curve in a new form: its degree elevated, or a knot inserted at u."""
        try:
            result = api.edit(request.op, request.curve)
        except ValidationError as exc:
            if not any(e["type"] == "finite_number" for e in exc.errors()):
                raise
            # the new form's numbers left float64's range
            return _curve_error(api.overflow_error(request.curve))
        return _json(result.model_dump(), request.curve)

    @app.get("/", include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-cache"})

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    guarded = Guard(app, max_body, allowed_hosts)
    guarded.fastapi = app  # type: ignore[attr-defined]
    return guarded


def listen(port: int = 0, host: str = "127.0.0.1") -> socket.socket:
    """A listening TCP socket on ``host:port`` (``port=0``: a free one).

    Made with ``IPPROTO_TCP`` so that asyncio sets ``TCP_NODELAY`` on its connections:
    without it every response waits for the client's delayed ACK (about 40 ms).
    """
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM, socket.IPPROTO_TCP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        raise OSError(f"cannot listen on {host}:{port}: {exc.strerror or exc}") from exc
    sock.listen(64)
    return sock


def run(
    path: Optional[str] = None,
    *,
    port: int = 0,
    open_browser: bool = True,
    ready: Optional[Callable[[str], None]] = None,
) -> int:
    """Serves the studio on 127.0.0.1 until interrupted; returns the exit status.

    ``port=0`` picks a free port. Prints the address, and opens it in the browser
    unless ``open_browser`` is false; ``ready(url)`` is called once it listens.
    """
    import uvicorn

    initial = None
    if path is not None:
        initial = api.spec_from_curve(load(path))
    app = create_app(initial, source=os.fspath(path) if path is not None else None)
    sock = listen(port)
    url = f"http://127.0.0.1:{sock.getsockname()[1]}/"
    print(f"knotwork studio: {url}  (Ctrl-C stops it)", flush=True)
    if open_browser:
        threading.Timer(0.3, webbrowser.open, args=(url,)).start()
    if ready is not None:
        ready(url)
    config = uvicorn.Config(app, log_level="warning", access_log=False, lifespan="off")
    server = uvicorn.Server(config)
    try:
        server.run(sockets=[sock])
    except KeyboardInterrupt:  # pragma: no cover - interactive
        pass
    finally:
        sock.close()
    return 0
