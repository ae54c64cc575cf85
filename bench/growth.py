"""Growth of the linear operations with the number of control points.

Each operation the core documents as linear in the control points (The NURBS Book's
A5.4 refinement, A5.6 decomposition, and everything built on the Bezier pieces:
bounds, arc length, closest point, degree elevation, flattening, intersection, knot
removal for B-splines and for NURBS curves) is timed on clamped cubics of ``n``
control points for a few ``n`` between 1e3 and 1e6, and the exponent ``k`` of
``time ~ n^k`` is fitted by least squares on ``log time`` against ``log n``. Linear
operations fit ``k`` near 1; a quadratic one near 2. This is a benchmark, not a test:
it asserts nothing, it reports.

    python bench/growth.py                 # a markdown table (about a minute)
    python bench/growth.py --json          # the same as JSON (read by scripts/reliability.py)
    python bench/growth.py --sizes 1e3,1e4 --only length,refine
    python bench/growth.py --quick         # 1e3 to 1e5 only (seconds)

The curve: the 2-D clamped cubic with control points ``(i, sin(i / 7) + 0.3 sin(i / 3))``
(a wiggly band, so that every span bends and flattening and arc length have work), on
the integer clamped knots. Each operation runs once per size after one untimed warm-up
call at the smallest size; the time is the best of ``--repeat`` runs (default 1: at
1e6 points one run takes seconds and the exponent is what matters). ``elapsed`` is
wall-clock time on this machine, one thread unless the operation uses more
(``closest_point`` parallelises over its queries only above 1024 of them; 100 are asked).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np

import knotwork as kw

SIZES = (1_000, 10_000, 100_000, 1_000_000)


def curve(n: int) -> kw.BSpline:
    """The clamped cubic of ``n`` control points described in the module docstring."""
    i = np.arange(n, dtype=float)
    points = np.column_stack([i, np.sin(i / 7.0) + 0.3 * np.sin(i / 3.0)])
    return kw.BSpline.clamped(points, 3)


def _mirror(c: kw.BSpline) -> kw.BSpline:
    """The curve reflected in the x axis: it crosses :func:`curve` at every zero of y,
    about n / 10 times, each crossing near one piece of the other curve."""
    return c.transform([[1.0, 0.0], [0.0, -1.0]])


def operations() -> dict[str, Callable[[kw.BSpline, int], Callable[[], Any]]]:
    """Each operation as a factory: given the curve and ``n``, the call to time (its
    inputs prepared outside the timing)."""

    def refine(c: kw.BSpline, n: int) -> Callable[[], Any]:
        # n / 10 new knots at the midpoints of every tenth span (the case).
        a, b = c.domain
        knots = np.linspace(a, b, n // 10 + 2)[1:-1] + 0.5 * (b - a) / (n - 3)
        knots = np.minimum(knots, b)
        return lambda: c.refine(knots)

    def closest(c: kw.BSpline, n: int) -> Callable[[], Any]:
        rng = np.random.default_rng(0)
        q = np.column_stack([rng.uniform(0, n - 1, 100), rng.uniform(-2, 2, 100)])
        return lambda: c.closest_point(q, tol=1e-10)

    def intersect(c: kw.BSpline, n: int) -> Callable[[], Any]:
        o = _mirror(c)
        return lambda: c.intersect(o, tol=1e-9)

    def simplify_nurbs(c: kw.BSpline, n: int) -> Callable[[], Any]:
        # The same points with weights 1 + 0.3 sin(i / 5).
        w = 1.0 + 0.3 * np.sin(np.arange(n) / 5.0)
        r = kw.NURBS(c.knots, c.control_points, c.degree, weights=w)
        return lambda: r.simplify(1e-9)

    return {
        "to_beziers": lambda c, n: c.to_beziers,
        "bounding_box": lambda c, n: c.bounding_box,
        "length": lambda c, n: lambda: c.length(tol=1e-6),
        "closest_point": closest,
        "elevate": lambda c, n: lambda: c.elevate(1),
        "flatten": lambda c, n: lambda: c.flatten(1e-3),
        "refine": refine,
        "intersect": intersect,
        "simplify": lambda c, n: lambda: c.simplify(1e-9),
        "simplify_nurbs": simplify_nurbs,
    }


def timed(call: Callable[[], Any], repeat: int) -> tuple[float, float]:
    """The best wall-clock and the best CPU time of ``repeat`` calls (on a shared
    machine the CPU time of this process is the steadier measure)."""
    wall, cpu = math.inf, math.inf
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        call()
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu


def exponent(sizes: list[int], seconds: list[float]) -> float | None:
    """The least-squares slope of log(time) against log(n), over sizes timed above 1 ms
    (below that the fixed cost of a call hides the growth)."""
    pts = [(math.log(n), math.log(t)) for n, t in zip(sizes, seconds) if t > 1e-3]
    if len(pts) < 2:
        return None
    x = np.array([p[0] for p in pts])
    y = np.array([p[1] for p in pts])
    return float(np.polyfit(x, y, 1)[0])


def run(sizes: list[int], only: list[str] | None, repeat: int) -> dict[str, Any]:
    ops = operations()
    names = [k for k in ops if only is None or any(o in k for o in only)]
    curves = {n: curve(n) for n in sizes}
    results: dict[str, Any] = {}
    for name in names:
        factory = ops[name]
        factory(curves[sizes[0]], sizes[0])()  # warm-up
        times = [timed(factory(curves[n], n), repeat) for n in sizes]
        secs, cpu = [t[0] for t in times], [t[1] for t in times]
        results[name] = {
            "sizes": sizes,
            "seconds": secs,
            "exponent": exponent(sizes, secs),
            "cpu_seconds": cpu,
            "cpu_exponent": exponent(sizes, cpu),
        }
        print(f"{name}: " + ", ".join(f"{t:.3g}s" for t in secs), file=sys.stderr)
    return {
        "benchmark": "growth",
        "curve": "clamped cubic, control points (i, sin(i/7) + 0.3 sin(i/3))",
        "machine": platform.machine(),
        "python": platform.python_version(),
        "repeat": repeat,
        "load_average": os.getloadavg()[0],
        "operations": results,
    }


def markdown(report: dict[str, Any]) -> str:
    ops = report["operations"]
    sizes = next(iter(ops.values()))["sizes"] if ops else []
    head = "| operation | " + " | ".join(f"n = {n:.0e}" for n in sizes)
    rows = [head + " | exponent | CPU exponent |", "|---|" + "---:|" * (len(sizes) + 2)]

    def k(x: float | None) -> str:
        return "-" if x is None else f"{x:.2f}"

    for name, r in ops.items():
        cells = " | ".join(
            f"{t:.3g} s ({c:.3g} s CPU)" for t, c in zip(r["seconds"], r["cpu_seconds"])
        )
        rows.append(f"| `{name}` | {cells} | {k(r['exponent'])} | {k(r['cpu_exponent'])} |")
    load = report.get("load_average")
    return "\n".join(rows) + ("" if load is None else f"\n\nLoad average: {load:.1f}.")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    ap.add_argument(
        "--sizes",
        default=",".join(str(n) for n in SIZES),
        help="comma-separated control-point counts (default 1e3,1e4,1e5,1e6)",
    )
    ap.add_argument("--quick", action="store_true", help="sizes 1e3,1e4,1e5 (overrides --sizes)")
    ap.add_argument("--only", default=None, help="comma-separated operation names")
    ap.add_argument("--repeat", type=int, default=1, help="runs per size, best kept")
    args = ap.parse_args(argv)
    sizes = [int(float(s)) for s in ("1e3,1e4,1e5" if args.quick else args.sizes).split(",")]
    only = args.only.split(",") if args.only else None
    report = run(sizes, only, args.repeat)
    print(json.dumps(report, indent=2) if args.json else markdown(report))


if __name__ == "__main__":
    main()
