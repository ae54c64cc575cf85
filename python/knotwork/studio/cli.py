"""The ``knotwork studio`` subcommand: :func:`add_parser` adds it to the ``knotwork`` CLI.

``knotwork studio [--port N] [--no-browser] [FILE.json]`` serves the studio on
127.0.0.1 (a free port unless ``--port``), prints the address and opens it in the
browser. It needs the optional extra: ``pip install 'knotwork[studio]'``.

Examples
--------
>>> import argparse
>>> parser = argparse.ArgumentParser(prog="knotwork")
>>> _ = add_parser(parser.add_subparsers(dest="command"))
>>> args = parser.parse_args(["studio", "--port", "8123", "--no-browser", "curve.json"])
>>> args.port, args.browser, args.file
(8123, False, 'curve.json')
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

__all__ = ["add_parser", "run_studio"]


def _port(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"port must be an integer, got {text!r}") from None
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"port must be in 0 .. 65535, got {value}")
    return value


def run_studio(args: argparse.Namespace) -> int:
    """Runs the studio for parsed ``args``; 2 when FastAPI or uvicorn is missing."""
    try:
        from .server import run
    except ImportError as exc:
        print(
            f"knotwork: error: the studio needs FastAPI and uvicorn ({exc}); "
            "install them with: pip install 'knotwork[studio]'",
            file=sys.stderr,
        )
        return 2
    from ..errors import CurveError

    try:
        return run(args.file, port=args.port, open_browser=args.browser)
    except (CurveError, OSError) as exc:
        print(f"knotwork: error: {exc}", file=sys.stderr)
        return 2


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Adds ``studio`` to ``subparsers`` (from ``ArgumentParser.add_subparsers``).

    The parsed namespace gets ``run`` (call ``args.run(args)``), ``port``, ``browser``
    and ``file``.
    """
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "studio",
        help="drag control points and edit knots in a local web page",
        description=(
            "Serves the knotwork studio on 127.0.0.1 and opens it in the browser: drag "
            "control points, edit knots and degree, watch the de Casteljau / de Boor "
            "construction, the basis functions and the exact polynomial of each span."
        ),
    )
    parser.add_argument(
        "file", nargs="?", default=None, metavar="FILE.json", help="a curve to open"
    )
    parser.add_argument(
        "--port", type=_port, default=0, metavar="N", help="port to listen on (default: a free one)"
    )
    parser.add_argument(
        "--no-browser",
        dest="browser",
        action="store_false",
        help="print the address without opening a browser",
    )
    parser.set_defaults(run=run_studio)
    return parser
