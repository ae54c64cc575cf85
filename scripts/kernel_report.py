"""The evaluation kernels against their references, for docs/reliability.md.

Forces each kernel path in turn (knotwork._core._force_kernel: the library's choice with
and without the AVX2 lanes, the power form, the Bernstein form, de Boor) on a fixed set
of generated B-splines and compares values and derivatives of every order, at each
knot, one ulp either side, between and outside the domain, with

- ``exact``: exact rational arithmetic (tests/naive.py, fractions.Fraction), the error
  also as a fraction of the bound docs/accuracy.md documents;
- ``scipy``: scipy.interpolate.BSpline on the same knots and coefficients (if installed),
  relative to the same bound's scale;
- ``one-answer``: each path's batch against the same parameters one at a time and on
  one thread against four: the number of results that differ in any bit (must be 0).

Run with the source tree on the path: ``bash scripts/dev.sh python scripts/kernel_report.py
--json`` (a table without ``--json``). Takes well under a minute.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

import knotwork as kw
from knotwork import _core

ROOT = Path(__file__).resolve().parent.parent
EPS = float(np.finfo(float).eps) / 2
PATHS = [
    ("auto", False),
    ("auto", True),
    ("power", False),
    ("power", True),
    ("bernstein", False),
    ("deboor", False),
]


def load_naive() -> Any:
    spec = importlib.util.spec_from_file_location(
        "knotwork_tests_naive", ROOT / "tests" / "naive.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def curves() -> list[tuple[str, list[float], np.ndarray, int]]:
    """Degrees 0-10 and 15, 25; clamped k/6, unclamped k/10, non-uniform, a knot of
    multiplicity degree + 1 (a jump)."""
    rng = np.random.default_rng(2026)
    out = []
    for p in [*range(11), 15, 25]:
        kinds = {
            "clamped k/6": [0.0] * (p + 1) + [k / 6 for k in range(1, 4)] + [4 / 6] * (p + 1),
            "unclamped k/10": [k / 10 for k in range(2 * p + 5)],
            "non-uniform": [0.0] * (p + 1)
            + sorted(rng.uniform(0.1, 0.9, 3).tolist())
            + [1.0] * (p + 1),
            "jump": [0.0] * (p + 1) + [1 / 3] + [1 / 2] * (p + 1) + [1.0] * (p + 1),
        }
        for name, t in kinds.items():
            if p > 10 and name != "clamped k/6":
                continue
            n = len(t) - p - 1
            out.append((f"p={p} {name}", t, rng.uniform(-2, 2, (n, 2)), p))
    return out


def bound(p: int, k: int, scale: float) -> float:
    """docs/accuracy.md: ``(4q + 4k + 8) u 3^q M``, ``q = p - k``."""
    q = max(p - k, 0)
    return (4 * q + 4 * k + 8) * EPS * 3.0**q * scale


def report() -> dict[str, Any]:
    naive = load_naive()
    try:
        from scipy.interpolate import BSpline as ScipyBSpline
    except ImportError:  # scipy is optional: the exact reference is the judge
        ScipyBSpline = None
    started = time.perf_counter()
    cases = curves()
    # The references once per curve: exact values and the bound's scale per (u, order).
    refs = []
    for name, t, c, p in cases:
        us = np.array(naive.knot_parameters(t, p))
        orders = list(range(p + 2)) if p <= 5 else [0, 1, p, p + 1]
        table = {}
        for k in orders:
            for u in us:
                if k > p:
                    table[(float(u), k)] = (np.zeros(2), 0.0)
                    continue
                v = naive.exact_bspline(t, c.tolist(), p, float(u), k)
                s = naive.exact_bound_scale(t, c.tolist(), p, float(u), k)
                table[(float(u), k)] = (np.array([float(x) for x in v]), float(s))
        sp = ScipyBSpline(np.array(t), c, p, extrapolate=True) if ScipyBSpline else None
        refs.append((name, t, c, p, us, orders, table, sp))
    results: dict[str, Any] = {}
    for kernel, portable in PATHS:
        _core._force_kernel(kernel, portable)
        label = kernel + ("-portable" if portable else "")
        worst = {"exact": [0.0, 0.0, ""], "points": [0.0, 0.0, ""], "scipy": [0.0, 0.0, ""]}
        count = {"exact": 0, "scipy": 0, "one-answer": 0}
        differ = 0
        for name, t, c, p, us, orders, table, sp in refs:
            curve = kw.BSpline(t, c, p)
            for k in orders:
                got = curve(us, k, extrapolate=True)
                ref_sp = sp(us, nu=min(k, p)) if sp is not None and k <= p else None
                for i, u in enumerate(us):
                    want, scale = table[(float(u), k)]
                    b = bound(p, k, scale)
                    err = float(np.max(np.abs(got[i] - want)))
                    count["exact"] += 1
                    frac = err / b if b > 0 else (0.0 if err == 0 else float("inf"))
                    for slot in ("exact", "points") if k == 0 else ("exact",):
                        if frac > worst[slot][1]:
                            worst[slot] = [err, frac, f"{name} order {k} u={float(u)!r}"]
                    if ref_sp is not None:
                        e = float(np.max(np.abs(got[i] - ref_sp[i])))
                        count["scipy"] += 1
                        f = e / b if b > 0 else 0.0
                        if f > worst["scipy"][1]:
                            worst["scipy"] = [e, f, f"{name} order {k} u={float(u)!r}"]
                    alone = curve(float(u), k, extrapolate=True)
                    count["one-answer"] += 1
                    differ += int(alone.tobytes() != got[i].tobytes())
            # One thread against four on a batch above the threads' threshold.
            a, b_ = curve.domain
            big = np.random.default_rng(0).uniform(a - 0.1, b_ + 0.1, kw._core.PARALLEL_MIN + 5)
            kw.set_num_threads(1)
            one = curve(big, extrapolate=True)
            kw.set_num_threads(4)
            many = curve(big, extrapolate=True)
            kw.set_num_threads(0)
            count["one-answer"] += len(big)
            differ += int(np.sum(np.any(one.view(np.int64) != many.view(np.int64), axis=1)))
        results[label] = {
            "comparisons": count,
            "worst_vs_exact": {
                "abs": worst["exact"][0],
                "fraction_of_bound": worst["exact"][1],
                "where": worst["exact"][2],
            },
            "worst_points_vs_exact": {
                "abs": worst["points"][0],
                "fraction_of_bound": worst["points"][1],
                "where": worst["points"][2],
            },
            "worst_vs_scipy": {
                "abs": worst["scipy"][0],
                "fraction_of_bound": worst["scipy"][1],
                "where": worst["scipy"][2],
            },
            "one_answer_mismatches": differ,
        }
    _core._force_kernel("auto", False)
    return {
        "paths_forced": [k + ("-portable" if p else "") for k, p in PATHS],
        "references": ["exact rational (tests/naive.py)", "scipy.interpolate.BSpline"]
        if ScipyBSpline
        else ["exact rational (tests/naive.py)"],
        "bound": "(4q + 4k + 8) u 3^q max(1,|x|)^q max_r |Q|_r, q = degree - k (docs/accuracy.md)",
        "curves": len(cases),
        "comparisons": sum(sum(r["comparisons"].values()) for r in results.values()),
        "paths": results,
        "seconds": round(time.perf_counter() - started, 1),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args()
    r = report()
    if args.json:
        print(json.dumps(r, indent=2))
        return
    print(f"{r['curves']} curves, {r['comparisons']} comparisons, {r['seconds']} s")
    print(
        "| path | worst vs exact (abs) | of bound | points only: of bound | vs scipy (abs) |"
        " one-answer mismatches |"
    )
    print("|---|---|---|---|---|---|")
    for label, x in r["paths"].items():
        e, s, q = x["worst_vs_exact"], x["worst_vs_scipy"], x["worst_points_vs_exact"]
        print(
            f"| {label} | {e['abs']:.2e} | {e['fraction_of_bound']:.3f} | "
            f"{q['fraction_of_bound']:.3f} | {s['abs']:.2e} | {x['one_answer_mismatches']} |"
        )


if __name__ == "__main__":
    main()
