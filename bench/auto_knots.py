"""Smoothing with automatic knots: knotwork against FITPACK, for docs/analysis.md.

For each noisy test signal (200 points, noise 0.05) and each ``s`` (0.5, 1 and 2 times
``m sigma^2``): the knots knotwork's ``smooth_to_residual`` places, FITPACK's
(``scipy.interpolate.splrep``) and scipy's Python re-implementation
(``make_splrep``), the residual reached, and the time of each relative to FITPACK's
(best of 5; the machine is shared, so ratios only). Prints a Markdown table.

    python bench/auto_knots.py
"""

from __future__ import annotations

import importlib.util
import time
from pathlib import Path

import numpy as np
from scipy.interpolate import make_splrep, splev, splrep

import knotwork.fit

SIGMA = 0.05  # as in the tests


def _load_signal():  # type: ignore[no-untyped-def]
    """The test signals of tests/analysis/test_auto_knots.py, read from there."""
    path = Path(__file__).resolve().parent.parent / "tests" / "analysis" / "test_auto_knots.py"
    spec = importlib.util.spec_from_file_location("knotwork_tests_auto_knots", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module._signal


signal = _load_signal()


def best(f, repeat: int = 5) -> float:  # type: ignore[no-untyped-def]
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    print(
        "| signal | k | s | knots: knotwork | FITPACK | make_splrep | residual: knotwork | FITPACK | time / FITPACK: knotwork | make_splrep |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in ("sine", "step", "decay", "runge"):
        x, y = signal(name)
        for k in (1, 3, 5):
            for factor in (0.5, 1.0, 2.0):
                s = factor * len(x) * SIGMA**2
                ours = knotwork.fit.smooth_to_residual(y, s, k, parametrization=x, full_output=True)
                tck = splrep(x, y, k=k, s=s)
                other = make_splrep(x, y, k=k, s=s)
                fp = float(np.sum((splev(x, tck) - y) ** 2))
                t_f = best(lambda: splrep(x, y, k=k, s=s))
                t_k = best(lambda: knotwork.fit.smooth_to_residual(y, s, k, parametrization=x))
                t_m = best(lambda: make_splrep(x, y, k=k, s=s), 2)
                print(
                    f"| {name} | {k} | {s:.3f} | {len(ours.curve.knots)} | {len(tck[0])} | "
                    f"{len(other.t)} | {ours.rss:.5f} | {fp:.5f} | {t_k / t_f:.1f} | {t_m / t_f:.0f} |"
                )


if __name__ == "__main__":
    main()
