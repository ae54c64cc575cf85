"""knotwork.dask on a local cluster against one process, at sizes no process holds whole.

Evaluates a cubic 3-D B-spline of 100 control points at ``--size`` parameters
(default 1e8: 2.4 GB of points, 0.8 GB of parameters), chunk by chunk, and reduces the
points to their sum, so that nothing but one chunk per worker and one number ever sits in
memory. Three ways, each on the same chunks:

- one process, a Python loop over the chunks (``curve(u_chunk)``, one thread);
- ``knotwork.dask.evaluate`` on a ``distributed.LocalCluster`` of ``--workers`` worker
  processes (one thread each), the parameters made on the workers (``da.linspace``);
- the same for ``knotwork.dask.fit``: a least-squares fit of ``--fit-size`` noisy points
  against the in-memory ``knotwork.fit.fit`` on the same points.

It reports throughput (points per second) and the ratio to one process; it asserts
nothing. The sums of the two evaluations are compared (they differ only in the order of
the floating-point sum).

    python bench/dask_scale.py                       # 1e8, 2 workers -> bench/DASK.md
    python bench/dask_scale.py --size 1e7 --workers 4 --out -

The same code runs on a cluster of many machines: replace the ``LocalCluster`` by
``distributed.Client("tcp://SCHEDULER:8786")`` (see docs/dask.md).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time

import dask.array as da
import distributed
import numpy as np

import knotwork as kw
from knotwork import dask as kwd
from knotwork import fit as kwfit


def _curve() -> kw.BSpline:
    i = np.arange(100, dtype=float)
    return kw.BSpline.clamped(np.c_[np.cos(i / 9), np.sin(i / 7), i / 100], 3)


def one_process(curve: kw.BSpline, size: int, chunk: int) -> tuple[float, float]:
    """(seconds, sum) of a loop over the chunks in this process."""
    lo, hi = curve.domain
    total, start = 0.0, time.perf_counter()
    for a in range(0, size, chunk):
        b = min(size, a + chunk)
        u = lo + (hi - lo) * np.arange(a, b, dtype=float) / (size - 1)
        total += float(curve(u).sum())
    return time.perf_counter() - start, total


def on_cluster(client: distributed.Client, curve: kw.BSpline, size: int, chunk: int):
    lo, hi = curve.domain
    # dask's linspace adds i * step to each chunk's start, which can round past hi
    # (97.00000000000007 on [0, 97]): clip, as one process's parameters are exact there.
    u = da.clip(da.linspace(lo, hi, size, chunks=chunk), lo, hi)
    start = time.perf_counter()
    total = float(client.compute(kwd.evaluate(curve, u).sum()).result())
    return time.perf_counter() - start, total


def fits(client: distributed.Client, size: int, chunk: int) -> tuple[float, float, float]:
    """(seconds in memory, seconds on the cluster, largest control-point difference)."""
    x = np.linspace(0, 1, size)
    pts = np.c_[np.sin(3 * x), np.cos(2 * x), x**3]
    pts += 1e-3 * np.random.default_rng(0).standard_normal(pts.shape)
    start = time.perf_counter()
    ref = kwfit.fit(pts, 200)
    t_mem = time.perf_counter() - start
    lazy = client.scatter(pts)  # the points live on the cluster, as a user's would
    arr = da.from_delayed(lazy, pts.shape, dtype=float).rechunk((chunk, 3))
    arr = arr.persist()
    distributed.wait(arr)
    start = time.perf_counter()
    got = kwd.fit(arr, 200)
    t_dist = time.perf_counter() - start
    return t_mem, t_dist, float(np.abs(got.control_points - ref.control_points).max())


def rows(size: int, chunk: int, fit_size: int, workers: int) -> list[str]:
    """The markdown table of the three measurements (also used by bench/peers.py)."""
    curve = _curve()
    os.environ.setdefault("KNOTWORK_NUM_THREADS", "1")
    with (
        distributed.LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        client.run(kw.set_num_threads, 1)
        t1, s1 = one_process(curve, size, chunk)
        tc, sc = on_cluster(client, curve, size, chunk)
        fm, fd, fdiff = fits(client, fit_size, max(1, chunk // 4))
    return [
        f"{workers} worker processes x 1 thread against this process (1 thread), the same "
        f"chunks of {chunk:.0e} parameters.",
        "",
        "| case | points | one process | cluster | ratio |",
        "|---|---|---|---|---|",
        f"| evaluate + sum, cubic 3-D, 100 control points | {size:.0e} | "
        f"{size / t1 / 1e6:.1f} M pt/s ({t1:.1f} s) | {size / tc / 1e6:.1f} M pt/s "
        f"({tc:.1f} s) | {t1 / tc:.2f}x |",
        f"| least squares, 200 control points | {fit_size:.0e} | {fit_size / fm / 1e6:.2f} "
        f"M pt/s ({fm:.2f} s, QR) | {fit_size / fd / 1e6:.2f} M pt/s ({fd:.2f} s, normal "
        f"equations) | {fm / fd:.2f}x |",
        "",
        f"The two sums differ by {abs(s1 - sc) / abs(s1):.1e} relative (summation order); "
        f"the fits' control points by {fdiff:.1e}.",
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=float, default=1e8)
    ap.add_argument("--chunk", type=float, default=2e6)
    ap.add_argument("--fit-size", type=float, default=2e6)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "DASK.md"))
    args = ap.parse_args()
    table = rows(int(args.size), int(args.chunk), int(args.fit_size), args.workers)
    text = "\n".join(
        [
            "# knotwork.dask against one process",
            "",
            f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, Python "
            f"{sys.version.split()[0]}; `python bench/dask_scale.py --size {args.size:g} "
            f"--workers {args.workers}`.",
            "",
            *table,
            "",
        ]
    )
    print(text)
    if args.out != "-":
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
