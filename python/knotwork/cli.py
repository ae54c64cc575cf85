"""The ``knotwork`` command.

``knotwork eval FILE.json --u 0 0.5 1`` prints one point per line.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

import numpy as np

from . import __version__
from .errors import CurveError
from .io import load


def _format_point(point: np.ndarray) -> str:
    return " ".join(repr(float(x)) for x in np.atleast_1d(point))


def _eval(args: argparse.Namespace) -> int:
    curve = load(args.file)
    u = np.asarray(args.u, dtype=float)
    if args.derivative:
        values = curve.derivative(args.derivative)(u, extrapolate=args.extrapolate)
    else:
        values = curve(u, extrapolate=args.extrapolate)
    for point in values:
        print(_format_point(point))
    return 0


def _info(args: argparse.Namespace) -> int:
    curve = load(args.file)
    print(repr(curve))
    print("control_points:", np.asarray(curve.control_points).tolist())
    knots = getattr(curve, "knots", None)
    if knots is not None:
        print("knots:", knots.tolist())
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``knotwork`` command."""
    parser = argparse.ArgumentParser(
        prog="knotwork", description="Bezier, B-spline and NURBS curves, fast and explained."
    )
    parser.add_argument("--version", action="version", version=f"knotwork {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    ev = sub.add_parser("eval", help="evaluate a saved curve at parameters u")
    ev.add_argument("file", help="a curve in the knotwork JSON format")
    ev.add_argument("--u", type=float, nargs="+", required=True, help="parameters")
    ev.add_argument("--derivative", type=int, default=0, metavar="K", help="K-th derivative")
    ev.add_argument("--extrapolate", action="store_true", help="allow u outside the domain")
    ev.set_defaults(run=_eval)

    info = sub.add_parser("info", help="describe a saved curve")
    info.add_argument("file")
    info.set_defaults(run=_info)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command; returns the exit status (2 for invalid input)."""
    args = build_parser().parse_args(argv)
    try:
        status: int = args.run(args)
    except (CurveError, OSError) as exc:
        print(f"knotwork: error: {exc}", file=sys.stderr)
        return 2
    return status


if __name__ == "__main__":
    sys.exit(main())
