"""The ``knotwork`` command.

``knotwork eval FILE --u 0 0.5 1`` prints one point per line;
``knotwork info FILE`` describes the curves of a file;
``knotwork convert IN OUT [--tol T]`` converts between file formats (by extension:
.json, .dxf, .svg, .3dm, .step/.stp, .iges/.igs; see :mod:`knotwork.io`), ``--tol``
allowing an approximation where the target cannot hold a curve exactly;
``knotwork tour [--out DIR] [--notation order|degree]`` writes the lecture notes, made
executable, as one self-contained HTML page (``./knotwork-tour/index.html`` by default);
``knotwork explain basis|knots|de-casteljau ...`` prints a derivation step by step::

    knotwork explain basis --degree 1 --points 4 --notation order
    knotwork explain basis --degree 2 --knots 0 0 0 1 1 1 --format latex
    knotwork explain knots --kind clamped --points 5 --degree 3
    knotwork explain de-casteljau --points "0,0 1,2 3,0" --u 0.25 0.5

Invalid input (bad knots, the notes' misprinted knot vectors...) prints
``knotwork: error: ...`` and exits with status 2.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from . import __version__
from .errors import CurveError
from .io import SkippedContentWarning, load, load_all, save

if TYPE_CHECKING:
    from .notes.symbolic import Kind

_FORMATS = ("text", "markdown", "latex")


class _InputError(Exception):
    """Invalid command-line input that argparse cannot see (reported like a CurveError)."""


def _format_point(point: np.ndarray) -> str:
    return " ".join(repr(float(x)) for x in np.atleast_1d(point))


def _eval(args: argparse.Namespace) -> int:
    curve = load(args.file)
    u = np.asarray(args.u, dtype=float)
    # curve(u, k): every class evaluates its k-th derivative itself (a NURBS curve by
    # the quotient rule, the others through their derivative curve).
    values = curve(u, args.derivative, extrapolate=args.extrapolate)
    for point in values:
        print(_format_point(point))
    return 0


def _info(args: argparse.Namespace) -> int:
    curves = _load_all(args.file)
    for i, curve in enumerate(curves):
        if len(curves) > 1:
            print(f"# curve {i}")
        print(repr(curve))
        print("control_points:", np.asarray(curve.control_points).tolist())
        knots = getattr(curve, "knots", None)
        if knots is not None:
            print("knots:", knots.tolist())
        weights = getattr(curve, "weights", None)
        if weights is not None:
            print("weights:", weights.tolist())
    return 0


def _load_all(path: str) -> list[Any]:
    """The file's curves, content it skipped reported on stderr as a warning."""
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SkippedContentWarning)
        curves = load_all(path)
    for w in caught:
        print(f"knotwork: warning: {w.message}", file=sys.stderr)
    return curves


def _convert(args: argparse.Namespace) -> int:
    curves = _load_all(args.input)
    if not curves:
        raise _InputError(f"{args.input}: no curves to convert")
    bound = save(curves, args.output, tol=args.tol)
    note = "exactly" if bound == 0 else f"within {bound:.3g}"
    print(f"{args.output}: {len(curves)} curve(s) written {note}")
    return 0


def _tour(args: argparse.Namespace) -> int:
    from .notes.tour import write_tour

    try:
        path, tour = write_tour(args.out, args.notation)
    except ModuleNotFoundError as exc:
        raise _InputError(str(exc)) from None
    print(path)
    if not tour.passed:
        failed = "; ".join(f"{c.section}: {c.name}" for c in tour.failures)
        print(
            f"knotwork: warning: {len(tour.failures)} of {len(tour.checks)} checks failed: "
            f"{failed}",
            file=sys.stderr,
        )
        return 1
    return 0


def _render(derivation: Any, fmt: str, notation: str | None = None) -> str:
    if fmt == "markdown":
        return str(derivation.to_markdown(notation))
    if fmt == "latex":
        return str(derivation.to_latex(notation))
    return str(derivation.to_text(notation))


def _refuse_erratum(knots: Sequence[str], degree: int) -> None:
    """The notes' misprinted knot vectors, given without ``--points``: say what is right."""
    from .notes import symbolic

    try:
        exact = symbolic.check_knots(knots, degree)
    except CurveError:
        return  # the ordinary validation reports it
    hit = symbolic.ERRATUM_INPUTS.get(exact)
    if hit is None or hit[2] != degree:
        return
    kind, n_points, _ = hit
    try:
        symbolic.check_knots(exact, degree, n_control=n_points, kind=kind)  # type: ignore[arg-type]
    except CurveError as exc:
        raise CurveError(
            f"{exc} (to use these knots anyway, as a general knot vector, pass --points "
            f"{len(exact) - degree - 1})"
        ) from None


def _explain_basis(args: argparse.Namespace) -> int:
    from .notes import explain, symbolic

    kind: Kind | None
    if args.knots is None:
        if args.points is None:
            raise _InputError("explain basis needs --points N (with --kind) or --knots ...")
        kind = cast("Kind", args.kind or "clamped")
        knots: Sequence[Any] = symbolic.knot_vector(kind, args.points, args.degree)
        n_control = None
    else:
        knots = args.knots
        kind = cast("Kind | None", args.kind)
        n_control = args.points
        if n_control is None and kind is None:
            _refuse_erratum(args.knots, args.degree)
    d = explain.basis(knots, args.degree, args.notation, n_control=n_control, kind=kind)
    print(_render(d, args.format))
    return 0


def _explain_knots(args: argparse.Namespace) -> int:
    from .notes import explain

    d = explain.knots(args.kind, args.points, args.degree, args.notation)
    print(_render(d, args.format))
    return 0


def _parse_points(tokens: Sequence[str]) -> list[Any]:
    """``"0,0 1,2 3,0"`` (one argument or several) as points of exact strings."""
    words = [w for token in tokens for w in token.split()]
    if not words:
        raise _InputError('--points needs at least one point, e.g. --points "0,0 1,2 3,0"')
    points: list[Any] = []
    for word in words:
        coords = [c.strip() for c in word.split(",")]
        if any(not c for c in coords):
            raise _InputError(f"--points: {word!r} is not a point such as 1,2 or 1/2,3")
        points.append(coords[0] if len(coords) == 1 else coords)
    return points


def _explain_de_casteljau(args: argparse.Namespace) -> int:
    from .notes import explain

    points = _parse_points(args.points)
    blocks = [_render(explain.de_casteljau(points, u), args.format) for u in args.u]
    print("\n\n".join(blocks))
    return 0


def _explains_by(p: argparse.ArgumentParser, run: Any, notation: bool = True) -> None:
    """The output options every explanation ends with, and the function it runs."""
    p.set_defaults(run=run)
    if notation:
        p.add_argument(
            "--notation",
            choices=("degree", "order"),
            default="degree",
            help="degree p (N_{i,p}, the default) or the notes' order k = p + 1 (N_{i,k})",
        )
    p.add_argument("--format", choices=_FORMATS, default="text", help="output format")


def _add_kind(p: argparse.ArgumentParser, help: str, required: bool = False) -> None:
    """``--kind``: one of the notes' uniform knot vector types (checked by the notes)."""
    p.add_argument("--kind", required=required, metavar="{clamped,unclamped,closed}", help=help)


def _add_explain(sub: Any) -> None:
    ex = sub.add_parser(
        "explain",
        help="print a derivation step by step (basis, knots, de-casteljau)",
        description="Print a derivation of the lecture notes step by step, exactly.",
    )
    what = ex.add_subparsers(dest="topic", required=True)

    b = what.add_parser(
        "basis",
        help="the Cox-de Boor triangle and the curve's pieces",
        description="The Cox-de Boor recursion in the notes' triangular scheme: every "
        "basis function piece by piece, every 0/0 shown, then P(u) on each span. Give "
        "--points (the knots of --kind, clamped by default) or the --knots themselves.",
    )
    b.add_argument("--degree", type=int, required=True, help="the degree p (order k = p + 1)")
    b.add_argument("--points", type=int, help="the number of control points n + 1")
    _add_kind(
        b,
        "the notes' uniform knot vector type: clamped (open, the default with --points), "
        "unclamped (periodic), closed",
    )
    b.add_argument(
        "--knots", nargs="+", metavar="U", help="the knots, exact: 0 0 1 2 3 3, 0.25, 1/3"
    )
    _explains_by(b, _explain_basis)

    k = what.add_parser(
        "knots",
        help="how equation (1.3) or the periodic rule makes each knot",
        description="How the notes' rule produces each knot of a uniform knot vector.",
    )
    _add_kind(k, "clamped (the notes' open, non-periodic), unclamped (periodic), closed", True)
    k.add_argument("--points", type=int, required=True, help="the number of control points")
    k.add_argument("--degree", type=int, required=True)
    _explains_by(k, _explain_knots)

    c = what.add_parser(
        "de-casteljau",
        help="every level of de Casteljau's construction",
        description="De Casteljau's construction at each u, every level, exact for exact input.",
    )
    c.add_argument(
        "--points",
        nargs="+",
        required=True,
        metavar="X,Y",
        help='the control points, e.g. "0,0 1,2 3,0" (or 0 1 3 for a 1-D curve)',
    )
    c.add_argument("--u", nargs="+", required=True, metavar="U", help="parameters in [0, 1]")
    _explains_by(c, _explain_de_casteljau, notation=False)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``knotwork`` command."""
    parser = argparse.ArgumentParser(
        prog="knotwork", description="Bezier, B-spline and NURBS curves, fast and explained."
    )
    parser.add_argument("--version", action="version", version=f"knotwork {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    # Each command: its parser, the function it runs (``args.run``), its arguments.

    ev = sub.add_parser("eval", help="evaluate a saved curve at parameters u")
    ev.set_defaults(run=_eval)
    ev.add_argument("file", help="a file of one curve (.json, .dxf, .svg...)")
    ev.add_argument("--u", type=float, nargs="+", required=True, help="parameters")
    ev.add_argument("--derivative", type=int, default=0, metavar="K", help="K-th derivative")
    ev.add_argument("--extrapolate", action="store_true", help="allow u outside the domain")

    info = sub.add_parser("info", help="describe the curves of a file (any format)")
    info.set_defaults(run=_info)
    info.add_argument("file", help="a .json, .dxf, .svg, .3dm, .step or .igs file")

    conv = sub.add_parser(
        "convert",
        help="convert curves between file formats",
        description="Read every curve of IN and write them to OUT, each format chosen by "
        "its extension (.json holds one curve; .dxf, .svg, .3dm, .step, .igs many). Prints "
        "the error bound when OUT cannot hold a curve exactly and --tol allowed an "
        "approximation.",
    )
    conv.set_defaults(run=_convert)
    conv.add_argument("input", metavar="IN")
    conv.add_argument("output", metavar="OUT")
    conv.add_argument(
        "--tol",
        type=float,
        default=None,
        metavar="T",
        help="approximate within T where OUT cannot hold a curve exactly (SVG: NURBS, "
        "degree > 3); without it such a curve is an error",
    )

    tour = sub.add_parser(
        "tour",
        help="write the lecture notes, made executable, as one HTML page",
        description="Write one self-contained HTML page (DIR/index.html) that walks the "
        "lecture notes in order: every exercise solved and checked, every figure drawn, "
        "every property measured, the errata with the right values. Prints its path.",
    )
    tour.set_defaults(run=_tour)
    tour.add_argument(
        "--out",
        default="knotwork-tour",
        metavar="DIR",
        help="the folder to write index.html into (default: ./knotwork-tour)",
    )
    tour.add_argument(
        "--notation",
        choices=("order", "degree"),
        default="order",
        help="name basis functions by the notes' order k (default) or by degree p",
    )

    _add_explain(sub)

    from .studio.cli import add_parser as add_studio_parser

    add_studio_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command; returns the exit status (2 for invalid input)."""
    args = build_parser().parse_args(argv)
    try:
        status: int = args.run(args)
    except BrokenPipeError:  # ``knotwork explain ... | head``: the reader left
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except (CurveError, OSError, _InputError, ImportError) as exc:
        print(f"knotwork: error: {exc}", file=sys.stderr)
        return 2
    return status


if __name__ == "__main__":
    sys.exit(main())
