#!/usr/bin/env python3
"""knotwork against its peers, measured in the same process on the same machine.

    python bench/peers.py                 # full run (1e3 and 1e6 points), writes bench/RESULTS.md
    python bench/peers.py --quick         # short run (1e4 and 1e5 points)
    python bench/peers.py --out FILE      # write the table elsewhere
    python bench/peers.py --only bezier   # only the cases whose name contains "bezier"

It installs nothing: it imports knotwork and every peer that is installed (scipy,
dhermes/bezier, geomdl, splipy, tinyspline, rhino3dm; ``pip install -e ".[bench]"``
brings them). A missing peer is reported as "not installed", never an error.

For each case every library runs on the same parameters, interleaved round by round
(so that the machine's load hits all of them alike); the time is the median over the
repeats, in ns per point; the ratio is ``peer_time / knotwork_time`` (above 1: knotwork
is faster); each result is checked against knotwork's (max abs difference, flagged
above 1e-9). Slow per-point APIs are timed on an evenly strided subset of the
parameters (marked ``[n]``): their cost per point does not depend on the count.

One thread unless noted: ``KNOTWORK_NUM_THREADS=1`` and the BLAS/OpenMP thread
variables are set here before anything is imported; the two-thread row runs in a
subprocess. On machines where OPENBLAS_CORETYPE is set (see bench/README.md), unset it
in the benchmark command only.
"""

from __future__ import annotations

import argparse
import datetime
import gc
import importlib
import json
import os
import platform
import resource
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

if "--worker" not in sys.argv:
    # One thread unless noted: before numpy, scipy or knotwork are imported.
    os.environ["KNOTWORK_NUM_THREADS"] = "1"
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

import knotwork as kw  # noqa: E402

MISMATCH = 1e-9
PEERS = ["scipy", "bezier", "tinyspline", "splipy", "geomdl", "rhino3dm"]
# Largest number of points timed per call for the per-point (Python-loop) APIs.
CAPS_FULL = {"tinyspline": 200_000, "splipy": 100_000, "geomdl": 10_000, "rhino3dm": 20_000}
CAPS_QUICK = {"tinyspline": 50_000, "splipy": 20_000, "geomdl": 2_000, "rhino3dm": 5_000}


# --------------------------------------------------------------------------- peers


def _import(name: str) -> Any:
    try:
        return importlib.import_module(name)
    except Exception:  # a peer that fails to import is simply not there
        return None


scipy_interp = _import("scipy.interpolate")
bezier_mod = _import("bezier")
ts = _import("tinyspline")
splipy = _import("splipy")
geomdl_bs = _import("geomdl.BSpline")
geomdl_ops = _import("geomdl.operations")
r3 = _import("rhino3dm")
INSTALLED = {
    "scipy": scipy_interp is not None,
    "bezier": bezier_mod is not None,
    "tinyspline": ts is not None,
    "splipy": splipy is not None,
    "geomdl": geomdl_bs is not None,
    "rhino3dm": r3 is not None,
}


def _version(name: str) -> str:
    try:
        from importlib.metadata import version

        return version(name)
    except Exception:
        mod = _import(name)
        return str(getattr(mod, "__version__", "?")) if mod else "not installed"


# --------------------------------------------------------------------------- data


def make_curve(n: int, dim: int, degree: int, seed: int = 7) -> tuple[np.ndarray, np.ndarray]:
    """Clamped knots (interior spacing 0.5..1.5: non-uniform, > tinyspline's 1e-4 snap)
    and control points in [-1, 1]."""
    rng = np.random.default_rng(seed)
    inner = np.cumsum(rng.uniform(0.5, 1.5, n - degree))
    t = np.concatenate([np.zeros(degree + 1), inner, np.full(degree, inner[-1])])
    return t, rng.uniform(-1, 1, (n, dim))


def bezier_knots(degree: int) -> np.ndarray:
    return np.concatenate([np.zeros(degree + 1), np.ones(degree + 1)])


def make_params(a: float, b: float, m: int, order: str, seed: int = 11) -> np.ndarray:
    """``m`` uniform parameters of ``[a, b)``, sorted or in random order (same values)."""
    u = np.random.default_rng(seed).uniform(a, b, m)
    return np.sort(u) if order == "sorted" else u


def subset(m: int, cap: int | None) -> np.ndarray | None:
    """Evenly strided indices of ``m`` points (sorted stays sorted, random stays random)."""
    if cap is None or m <= cap:
        return None
    return np.linspace(0, m - 1, cap).astype(np.int64)


# --------------------------------------------------------------------------- timing


class NotApplicable(Exception):
    """The library has no way to do this case."""


@dataclass
class Impl:
    """One library's way to run a case: ``run()`` is timed, ``result(raw)`` is checked."""

    run: Callable[[], Any]
    result: Callable[[Any], Any]
    count: int  # points (or knots) per call
    capped: bool = False
    index: np.ndarray | None = None  # which of the reference's rows it computed
    note: str = ""


@dataclass
class Cell:
    ns: float | None = None
    count: int = 0
    capped: bool = False
    diff: float | None = None
    text: str = ""  # "not installed", "n/a", "error: ...", "not in knotwork yet"
    samples: int = 0


@dataclass
class Case:
    key: str
    group: str
    label: str
    m: int
    unit: str  # "pt" or "knot"
    floor_bytes: float | None
    build: Callable[[Case], dict[str, Callable[[], Impl]]]
    params: dict[str, Any] = field(default_factory=dict)
    cells: dict[str, Cell] = field(default_factory=dict)
    compare: str = "dense"  # "dense", "sparse", "curve"


def timed(fn: Callable[[], Any]) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def run_round_robin(
    impls: dict[str, Impl],
    budget: float,
    slot: float,
    min_samples: int,
    max_samples: int,
    first: dict[str, float] | None = None,
) -> dict[str, list[float]]:
    """Times every library round after round, each getting about ``slot`` seconds per
    round, until ``budget`` seconds have passed and each has ``min_samples``.

    ``first`` holds each library's time of a call already made (the warm-up); one that
    took over twice the budget is not run again: that time is its only sample."""
    first = dict(first or {})
    samples: dict[str, list[float]] = {}
    reps: dict[str, int] = {}
    for k, im in list(impls.items()):
        if k not in first:
            first[k] = timed(im.run)  # warm-up
        if first[k] > 2 * budget:
            samples[k] = [first[k]]
            continue
        samples[k] = []
        reps[k] = int(min(max(1, slot // max(first[k], 1e-7)), max_samples))
    impls = {k: v for k, v in impls.items() if k in reps}
    start = time.perf_counter()
    gc_was = gc.isenabled()
    gc.disable()
    try:
        while True:
            for k, im in impls.items():
                for _ in range(reps[k]):
                    if len(samples[k]) < max_samples:
                        samples[k].append(timed(im.run))
            elapsed = time.perf_counter() - start
            enough = all(len(samples[k]) >= min_samples for k in impls)
            if enough and (elapsed >= budget or all(len(samples[k]) >= max_samples for k in impls)):
                break
            if enough and elapsed >= 10 * budget:
                break
            gc.collect()
    finally:
        if gc_was:
            gc.enable()
    return samples


def max_diff(a: Any, b: Any, kind: str) -> float:
    if kind == "sparse":
        d = (a - b).tocsr()
        return float(abs(d).max()) if d.nnz else 0.0
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"shape {a.shape} != knotwork's {b.shape}")
    return float(np.max(np.abs(a - b))) if a.size else 0.0


def run_case(case: Case, cfg: Config, libs: list[str]) -> None:
    builders = case.build(case)
    impls: dict[str, Impl] = {}
    for lib in libs:
        if lib != "knotwork" and not lib.startswith("knotwork ") and not INSTALLED.get(lib, True):
            case.cells[lib] = Cell(text="not installed")
            continue
        if lib not in builders:
            case.cells[lib] = Cell(text="—")
            continue
        try:
            impls[lib] = builders[lib]()
        except NotApplicable as exc:
            case.cells[lib] = Cell(text=str(exc) or "—")
        except Exception as exc:
            case.cells[lib] = Cell(text=f"error: {type(exc).__name__}: {str(exc)[:60]}")
    # Results first (also a warm-up), checked against knotwork's.
    ref = None
    first: dict[str, float] = {}
    if "knotwork" in impls:
        try:
            t0 = time.perf_counter()
            raw = impls["knotwork"].run()
            first["knotwork"] = time.perf_counter() - t0
            ref = impls["knotwork"].result(raw)
        except Exception as exc:
            case.cells["knotwork"] = Cell(text=f"error: {type(exc).__name__}: {str(exc)[:60]}")
            del impls["knotwork"]
    good: dict[str, Impl] = {}
    diffs: dict[str, float | None] = {}
    for lib, im in impls.items():
        try:
            t0 = time.perf_counter()
            raw = im.run()
            if lib != "knotwork":
                first[lib] = time.perf_counter() - t0
            res = im.result(raw)
            if ref is None or lib == "knotwork":
                diffs[lib] = 0.0 if lib == "knotwork" else None
            else:
                r = ref if im.index is None else ref[im.index]
                diffs[lib] = max_diff(res, r, case.compare)
            good[lib] = im
        except Exception as exc:
            case.cells[lib] = Cell(text=f"error: {type(exc).__name__}: {str(exc)[:60]}")
    if not good:
        return
    samples = run_round_robin(good, cfg.budget, cfg.slot, cfg.min_samples, cfg.max_samples, first)
    for lib, im in good.items():
        s = samples[lib]
        case.cells[lib] = Cell(
            ns=float(np.median(s)) * 1e9 / im.count,
            count=im.count,
            capped=im.capped,
            diff=diffs.get(lib),
            samples=len(s),
            text=im.note,
        )


# --------------------------------------------------------------------------- adapters


def _cap(lib: str, cfg: Config, m: int) -> np.ndarray | None:
    return subset(m, cfg.caps.get(lib))


def _sub(u: np.ndarray, idx: np.ndarray | None) -> np.ndarray:
    return u if idx is None else u[idx]


def _on_rows(
    run: Callable[[], Any], result: Callable[[Any], Any], us: Any, idx: np.ndarray | None
) -> Impl:
    """A peer's Impl on the parameters ``us``: the reference's rows ``idx`` (all if None)."""
    return Impl(run, result, len(us), idx is not None, idx)


def bspline_builders(
    t: np.ndarray, c: np.ndarray, p: int, u: np.ndarray, cfg: Config, nu: int = 0
) -> dict[str, Callable[[], Impl]]:
    """Adapters for evaluating the B-spline ``(t, c, p)`` (or its ``nu``-th derivative)
    at ``u`` in each library. Peers' set-up (objects, derivative curves, Python lists of
    the parameters) is done outside the timing."""
    m, dim = len(u), c.shape[1]
    b: dict[str, Callable[[], Impl]] = {}

    def knotwork_() -> Impl:
        curve = kw.BSpline(t, c, p)
        curve(u[:1], nu)  # makes the derivative curve it keeps, as scipy's set-up does
        if m == 1:  # one parameter: the float call (its short route), as a user writes it
            x = float(u[0])
            return Impl(lambda: curve(x, nu), lambda r: np.reshape(r, (1, dim)), 1)
        return Impl(lambda: curve(u, nu), lambda r: r, m)

    b["knotwork"] = knotwork_

    def knotwork_out() -> Impl:
        curve = kw.BSpline(t, c, p)
        buf = np.empty((m, dim))
        curve(u[:1], nu)
        return Impl(lambda: curve(u, nu, out=buf), lambda r: r, m)

    b["knotwork out="] = knotwork_out

    def scipy_() -> Impl:
        spl = scipy_interp.BSpline(t, c, p)
        if m == 1:
            x = float(u[0])
            return Impl(lambda: spl(x, nu), lambda r: np.reshape(r, (1, dim)), 1)
        return Impl(lambda: spl(u, nu), lambda r: r, m)

    b["scipy"] = scipy_

    def tinyspline_() -> Impl:
        idx = _cap("tinyspline", cfg, m)
        s = ts.BSpline(len(c), dim, p, ts.BSpline.Clamped)
        s.control_points = c.ravel().tolist()
        s.knots = t.tolist()
        if nu:
            s = s.derive(nu)
        ul = _sub(u, idx).tolist()
        return _on_rows(lambda: s.eval_all(ul), lambda r: np.asarray(r).reshape(-1, dim), ul, idx)

    b["tinyspline"] = tinyspline_

    def splipy_() -> Impl:
        idx = _cap("splipy", cfg, m)
        curve = splipy.Curve(splipy.BSplineBasis(order=p + 1, knots=t), c)
        us = np.ascontiguousarray(_sub(u, idx))
        if nu == 0:
            return _on_rows(lambda: curve(us), lambda r: r, us, idx)
        return _on_rows(lambda: curve.derivative(us, d=nu), lambda r: r, us, idx)

    b["splipy"] = splipy_

    def geomdl_() -> Impl:
        idx = _cap("geomdl", cfg, m)
        g = geomdl_bs.Curve(normalize_kv=False)
        g.degree = p
        g.ctrlpts = c.tolist()
        g.knotvector = t.tolist()
        ul = _sub(u, idx).tolist()
        if nu == 0:
            return _on_rows(lambda: g.evaluate_list(ul), np.asarray, ul, idx)
        return _on_rows(lambda: [g.derivatives(x, nu)[nu] for x in ul], np.asarray, ul, idx)

    b["geomdl"] = geomdl_

    def rhino_() -> Impl:
        idx = _cap("rhino3dm", cfg, m)
        nc = rhino_curve(t, c, p)
        ul = _sub(u, idx).tolist()
        if nu == 0:
            run = lambda: [nc.PointAt(x) for x in ul]  # noqa: E731
            res = lambda r: np.array([(q.X, q.Y, q.Z) for q in r])[:, :dim]  # noqa: E731
        else:
            run = lambda: [nc.DerivativeAt(x, nu)[nu] for x in ul]  # noqa: E731
            res = lambda r: np.array([(q.X, q.Y, q.Z) for q in r])[:, :dim]  # noqa: E731
        return _on_rows(run, res, ul, idx)

    b["rhino3dm"] = rhino_
    return b


def rhino_curve(t: np.ndarray, c: np.ndarray, p: int) -> Any:
    """openNURBS drops the two superfluous end knots; 2-D points get z = 0."""
    n, dim = c.shape
    nc = r3.NurbsCurve(3, False, p + 1, n)
    for i, q in enumerate(c):
        xyz = list(q) + [0.0] * (3 - dim)
        nc.Points[i] = r3.Point4d(xyz[0], xyz[1], xyz[2], 1.0)
    for i, k in enumerate(t[1:-1]):
        nc.Knots[i] = float(k)
    return nc


def build_all_orders(case: Case) -> dict[str, Callable[[], Impl]]:
    """Orders 0..nu at once: knotwork's ``derivatives`` (one basis pass, A3.2) against
    scipy called once per order; the peers that return every order per point (geomdl,
    rhino3dm) are timed by the single-order rows already."""
    nu, order, m = (case.params[k] for k in ("nu", "order", "m"))
    t, c = make_curve(100, 3, 3)
    u = make_params(t[3], t[-1], m, order)
    curve = kw.BSpline(t, c, 3)
    buf = np.empty((nu + 1, m, 3))

    def scipy_() -> Impl:
        spl = scipy_interp.BSpline(t, c, 3)
        return Impl(lambda: [spl(u, k) for k in range(nu + 1)], np.stack, m)

    return {
        "knotwork": lambda: Impl(lambda: curve.derivatives(u, nu), lambda r: r, m),
        "knotwork out=": lambda: Impl(lambda: curve.derivatives(u, nu, out=buf), lambda r: r, m),
        "scipy": scipy_,
    }


def build_eval(case: Case) -> dict[str, Callable[[], Impl]]:
    p, dim, order, m, cfg = (case.params[k] for k in ("degree", "dim", "order", "m", "cfg"))
    t, c = make_curve(100, dim, p)
    u = make_params(t[p], t[-1], m, order)
    return bspline_builders(t, c, p, u, cfg, case.params.get("nu", 0))


def build_bezier(case: Case) -> dict[str, Callable[[], Impl]]:
    p, m, cfg = (case.params[k] for k in ("degree", "m", "cfg"))
    rng = np.random.default_rng(5)
    c = rng.uniform(-1, 1, (p + 1, 2))
    u = make_params(0.0, 1.0, m, "sorted")
    b = bspline_builders(bezier_knots(p), c, p, u, cfg)
    # knotwork's own Bezier class (scaled Bernstein form), not the B-spline path.
    curve = kw.Bezier(c)
    buf = np.empty((m, 2))
    b["knotwork"] = lambda: Impl(lambda: curve(u), lambda r: r, m)
    b["knotwork out="] = lambda: Impl(lambda: curve(u, out=buf), lambda r: r, m)

    def dhermes() -> Impl:
        bz = bezier_mod.Curve(np.asfortranarray(c.T), degree=p)
        return Impl(lambda: bz.evaluate_multi(u), lambda r: np.asarray(r).T, m)

    b["bezier"] = dhermes
    return b


def build_basis(case: Case) -> dict[str, Callable[[], Impl]]:
    p, n, m, sparse = (case.params[k] for k in ("degree", "n", "m", "sparse"))
    t, _ = make_curve(n, 1, p)
    u = make_params(t[p], t[-1], m, "sorted")
    b: dict[str, Callable[[], Impl]] = {}
    if sparse:
        b["knotwork"] = lambda: Impl(lambda: kw.basis_sparse(t, p, u), lambda r: r.to_scipy(), m)
        b["scipy"] = lambda: Impl(
            lambda: scipy_interp.BSpline.design_matrix(u, t, p), lambda r: r, m
        )

        def splipy_sparse() -> Impl:
            basis = splipy.BSplineBasis(order=p + 1, knots=t)
            return Impl(lambda: basis.evaluate(u, sparse=True), lambda r: r, m)

        b["splipy"] = splipy_sparse
    else:
        b["knotwork"] = lambda: Impl(lambda: kw.basis(t, p, u), lambda r: r, m)
        b["scipy"] = lambda: Impl(
            lambda: scipy_interp.BSpline.design_matrix(u, t, p).toarray(), lambda r: r, m
        )

        def splipy_dense() -> Impl:
            basis = splipy.BSplineBasis(order=p + 1, knots=t)
            return Impl(lambda: basis.evaluate(u, sparse=False), np.asarray, m)

        b["splipy"] = splipy_dense
    return b


def build_refine(case: Case) -> dict[str, Callable[[], Impl]]:
    r = case.params["r"]
    p, dim = 3, 3
    t, c = make_curve(100, dim, p)
    a, e = t[p], t[-1]
    x = a + (e - a) * (np.arange(r) + 0.5 + 1e-3) / r  # spread, none on an old knot
    check = make_params(a, e, 2000, "sorted", seed=3)
    b: dict[str, Callable[[], Impl]] = {}

    def knotwork_() -> Impl:
        curve = kw.BSpline(t, c, p)
        return Impl(lambda: curve.refine(x), lambda s: s(check), r)

    b["knotwork"] = knotwork_

    def scipy_() -> Impl:
        spl = scipy_interp.BSpline(t, c, p)

        def loop() -> Any:
            s = spl
            for xx in x:
                s = scipy_interp.insert(xx, s)
            return s

        return Impl(loop, lambda s: s(check), r, note="insert() in a loop")

    b["scipy"] = scipy_

    def tinyspline_() -> Impl:
        s0 = ts.BSpline(len(c), dim, p, ts.BSpline.Clamped)
        s0.control_points = c.ravel().tolist()
        s0.knots = t.tolist()
        xl = x.tolist()

        def loop() -> Any:
            s = s0
            for xx in xl:
                s = s.insert_knot(xx, 1)
            return s

        res = lambda s: np.asarray(s.eval_all(check.tolist())).reshape(-1, dim)  # noqa: E731
        return Impl(loop, res, r, note="insert_knot() per knot")

    b["tinyspline"] = tinyspline_

    def splipy_() -> Impl:
        curve = splipy.Curve(splipy.BSplineBasis(order=p + 1, knots=t), c)
        xl = x.tolist()

        def go() -> Any:
            s = curve.clone()
            s.insert_knot(xl)
            return s

        return Impl(go, lambda s: s(check), r, note="insert_knot(list)")

    b["splipy"] = splipy_

    def rhino_() -> Impl:
        xl = x.tolist()

        def loop() -> Any:
            nc = rhino_curve(t, c, p)  # a fresh curve each time (O(n), small next to r)
            for xx in xl:
                nc.Knots.InsertKnot(xx, 1)
            return nc

        def res(nc: Any) -> Any:
            return np.array([(q.X, q.Y, q.Z) for q in (nc.PointAt(v) for v in check.tolist())])

        return Impl(loop, res, r, note="Knots.InsertKnot() per knot")

    b["rhino3dm"] = rhino_

    def geomdl_() -> Impl:
        if r > 200:
            raise NotApplicable("skipped (pure Python: seconds per call)")
        raise NotApplicable("—")

    b["geomdl"] = geomdl_
    return b


def build_fit(case: Case) -> dict[str, Callable[[], Impl]]:
    kind, m = case.params["kind"], case.params["m"]
    rng = np.random.default_rng(13)
    x = np.sort(rng.uniform(0, 10, m))
    x[0], x[-1] = 0.0, 10.0
    x = np.unique(x)
    y = np.stack([np.sin(x), np.cos(1.3 * x), 0.1 * x], axis=1)
    y = y + rng.normal(0, 1e-3, y.shape) * (kind == "lsq")
    check = np.linspace(0, 10, 2000)
    b: dict[str, Callable[[], Impl]] = {}
    n_control = case.params.get("n_control", 100)
    tl = np.concatenate([np.zeros(4), np.linspace(0, 10, n_control - 2)[1:-1], np.full(4, 10.0)])
    count = len(x)

    def knotwork_() -> Impl:
        if kind == "interp":
            if not hasattr(kw.BSpline, "interpolate"):
                raise NotApplicable("not in knotwork yet")
            fn = lambda: kw.BSpline.interpolate(  # noqa: E731
                y, degree=3, parametrization=x, knots="not-a-knot"
            )
        else:
            if not hasattr(kw.BSpline, "fit"):
                raise NotApplicable("not in knotwork yet")
            fn = lambda: kw.BSpline.fit(  # noqa: E731
                y, n_control, degree=3, parametrization=x, knots=tl, fix_ends=False
            )
        return Impl(fn, lambda s: s(check), count)

    b["knotwork"] = knotwork_
    if kind == "interp":
        b["scipy"] = lambda: Impl(
            lambda: scipy_interp.make_interp_spline(x, y, k=3), lambda s: s(check), count
        )
    else:
        b["scipy"] = lambda: Impl(
            lambda: scipy_interp.make_lsq_spline(x, y, tl, k=3), lambda s: s(check), count
        )
    return b


# --------------------------------------------------------------------------- cases


@dataclass
class Config:
    quick: bool
    sizes: tuple[int, int]
    budget: float
    slot: float
    min_samples: int
    max_samples: int
    caps: dict[str, int]
    mem_points: int
    thread_points: int


def make_cases(cfg: Config) -> list[Case]:
    cases: list[Case] = []
    small, large = cfg.sizes
    # Call overhead: one point.
    cases.append(
        Case(
            "eval-d3-3d-sorted-1",
            "B-spline evaluation",
            "call overhead: cubic 3-D, 1 point (ns per call)",
            1,
            "pt",
            None,
            build_eval,
            dict(degree=3, dim=3, order="sorted", m=1, cfg=cfg),
        )
    )
    for p in (1, 3, 5):
        for dim in (2, 3):
            for order in ("sorted", "random"):
                for m in (small, large):
                    cases.append(
                        Case(
                            f"eval-d{p}-{dim}d-{order}-{m}",
                            "B-spline evaluation",
                            f"degree {p}, {dim}-D, {order}",
                            m,
                            "pt",
                            8 * dim + 8,
                            build_eval,
                            dict(degree=p, dim=dim, order=order, m=m, cfg=cfg),
                        )
                    )
    for nu in (1, 2):
        for order in ("sorted", "random"):
            for m in (small, large):
                cases.append(
                    Case(
                        f"deriv{nu}-d3-3d-{order}-{m}",
                        "Derivatives (cubic, 3-D)",
                        f"derivative {nu}, {order}",
                        m,
                        "pt",
                        8 * 3 + 8,
                        build_eval,
                        dict(degree=3, dim=3, order=order, m=m, cfg=cfg, nu=nu),
                    )
                )
    for nu in (1, 2):
        for order in ("sorted", "random"):
            for m in (small, large):
                cases.append(
                    Case(
                        f"orders{nu}-d3-3d-{order}-{m}",
                        "Derivatives (cubic, 3-D)",
                        f"orders 0..{nu} at once, {order}",
                        m,
                        "pt",
                        8 * 3 * (nu + 1) + 8,
                        build_all_orders,
                        dict(order=order, m=m, nu=nu),
                    )
                )
    for p in (3, 10):
        for m in (small, large):
            cases.append(
                Case(
                    f"bezier-d{p}-{m}",
                    "Bezier evaluation (2-D)",
                    f"Bezier degree {p}",
                    m,
                    "pt",
                    8 * 2 + 8,
                    build_bezier,
                    dict(degree=p, m=m, cfg=cfg),
                )
            )
    for m in (small, large):
        cases.append(
            Case(
                f"basis-dense-{m}",
                "Basis matrix (cubic)",
                "dense, 20 functions",
                m,
                "pt",
                8 * 20 + 8,
                build_basis,
                dict(degree=3, n=20, m=m, sparse=False, cfg=cfg),
            )
        )
        cases.append(
            Case(
                f"basis-sparse-{m}",
                "Basis matrix (cubic)",
                "sparse, 100 functions",
                m,
                "pt",
                8 * 4 + 8 + 8,  # values, first index, u
                build_basis,
                dict(degree=3, n=100, m=m, sparse=True, cfg=cfg),
                compare="sparse",
            )
        )
    cases.append(
        Case(
            "refine-1000",
            "Knot refinement (cubic 3-D, 100 control points)",
            "insert 1,000 knots (ns per knot)",
            1000,
            "knot",
            None,
            build_refine,
            dict(r=1000, cfg=cfg),
        )
    )
    fits = [("interp", 100, m) for m in (small, large)] + [("lsq", 100, m) for m in (small, large)]
    fits += [("interp", 100, 100_000), ("lsq", 1000, 100_000)]  # the sizes of the targets
    for kind, n_control, m in dict.fromkeys(fits):  # in order, each once
        label = (
            "interpolation (not-a-knot)"
            if kind == "interp"
            else f"least squares, {n_control} controls"
        )
        cases.append(
            Case(
                f"fit-{kind}{'' if n_control == 100 else n_control}-{m}",
                "Fitting (cubic 3-D)",
                label,
                m,
                "pt",
                None,
                build_fit,
                dict(kind=kind, m=m, cfg=cfg, n_control=n_control),
            )
        )
    return cases


# --------------------------------------------------------------------------- workers


def worker_threads(m: int, budget: float) -> dict[str, Any]:
    """Cubic 3-D, 1e6 sorted (and random) points, in this process's thread setting."""
    import inspect

    t, c = make_curve(100, 3, 3)
    curve = kw.BSpline(t, c, 3)
    out: dict[str, Any] = {"threads_env": os.environ.get("KNOTWORK_NUM_THREADS")}
    has_out = "out" in inspect.signature(curve.__call__).parameters
    for order in ("sorted", "random"):
        u = make_params(t[3], t[-1], m, order)
        impls = {"alloc": Impl(lambda u=u: curve(u), lambda r: r, m)}
        if has_out:
            buf = np.empty((m, 3))
            impls["out"] = Impl(lambda u=u, buf=buf: curve(u, out=buf), lambda r: r, m)
        s = run_round_robin(impls, budget, 0.05, 5, 400)
        for k, v in s.items():
            out[f"{order}-{k}"] = float(np.median(v)) * 1e9 / m
    return out


def _proc_status_kib(field_name: str) -> int | None:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(field_name + ":"):
                return int(line.split()[1])
    except OSError:
        pass
    return None


def worker_memory(lib: str, m: int) -> dict[str, Any]:
    """Peak resident memory of one evaluation of ``m`` points, over what was resident
    before it: ``VmHWM`` after the call minus ``VmRSS`` before (``ru_maxrss`` where
    /proc is missing). The parameters exist, and for ``out=`` the buffer has been
    touched, before the first reading; a small warm-up call does the one-time set-up."""
    import inspect

    t, c = make_curve(100, 3, 3)
    u = np.linspace(t[3], t[-1], m)
    if lib == "scipy":
        spl = scipy_interp.BSpline(t, c, 3)
        call = lambda v, o: spl(v)  # noqa: E731
        buf = None
    else:
        curve = kw.BSpline(t, c, 3)
        buf = None
        if lib == "knotwork out=":
            if "out" not in inspect.signature(curve.__call__).parameters:
                return {"error": "no out= yet"}
            buf = np.empty((m, 3))
            buf.fill(1.0)  # touched: np.zeros would leave calloc's pages unmapped
            call = lambda v, o: curve(v, out=o)  # noqa: E731
        else:
            call = lambda v, o: curve(v)  # noqa: E731
    call(u[:1000], None if buf is None else buf[:1000])
    gc.collect()
    rss0 = _proc_status_kib("VmRSS")
    before = resource.getrusage(resource.RUSAGE_SELF)
    t0 = time.perf_counter()
    r = call(u, buf)
    dt = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_SELF)
    hwm1 = _proc_status_kib("VmHWM")
    if rss0 is not None and hwm1 is not None:
        rise = (hwm1 - rss0) * 1024
    else:
        rise = (after.ru_maxrss - before.ru_maxrss) * 1024
    return {
        "lib": lib,
        "m": m,
        "output_bytes": int(np.asarray(r).nbytes),
        "peak_increase_bytes": int(rise),
        "minor_faults": int(after.ru_minflt - before.ru_minflt),
        "seconds": dt,
    }


def run_worker(args: list[str], env: dict[str, str], timeout: float = 600) -> dict[str, Any]:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", *args]
    full_env = dict(os.environ)
    full_env.update(env)
    try:
        res = subprocess.run(
            cmd, env=full_env, capture_output=True, text=True, timeout=timeout, check=False
        )
    except subprocess.TimeoutExpired:
        return {"error": "timed out"}
    if res.returncode != 0:
        return {"error": (res.stderr.strip().splitlines() or ["failed"])[-1][:120]}
    return json.loads(res.stdout.strip().splitlines()[-1])


# --------------------------------------------------------------------------- machine


def write_bandwidth() -> tuple[float, dict[str, float]]:
    """Single-thread write bandwidth (bytes/s) into 256 MiB already faulted in:
    ``ndarray.fill`` and C ``memset`` (non-temporal stores), 7 runs each. The floor uses
    the fastest run of either (the best this machine did), the median is reported too."""
    import ctypes

    a = np.empty(1 << 25)
    a.fill(0.0)
    runs: dict[str, list[float]] = {"fill": [], "memset": []}
    for i in range(7):
        t0 = time.perf_counter()
        a.fill(float(i))
        runs["fill"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        ctypes.memset(a.ctypes.data, 0, a.nbytes)
        runs["memset"].append(time.perf_counter() - t0)
    detail = {f"{k} median": a.nbytes / float(np.median(v)) for k, v in runs.items()}
    best = a.nbytes / min(min(v) for v in runs.values())
    return best, detail


def machine_info() -> dict[str, Any]:
    info: dict[str, Any] = {}
    try:
        text = Path("/proc/cpuinfo").read_text()
        models = [
            ln.split(":", 1)[1].strip() for ln in text.splitlines() if ln.startswith("model name")
        ]
        info["cpu"] = models[0] if models else platform.processor()
        flags = next((ln for ln in text.splitlines() if ln.startswith("flags")), "")
        simd = [f for f in ("avx2", "fma", "avx512f") if f" {f}" in flags]
        info["simd"] = " ".join(simd) or "none of avx2/fma/avx512f"
    except OSError:
        info["cpu"], info["simd"] = platform.processor(), "?"
    info["cores"] = os.cpu_count()
    try:
        info["usable_cores"] = len(os.sched_getaffinity(0))
    except AttributeError:
        info["usable_cores"] = info["cores"]
    try:
        info["memory"] = next(
            ln.split(":", 1)[1].strip()
            for ln in Path("/proc/meminfo").read_text().splitlines()
            if ln.startswith("MemTotal")
        )
    except (OSError, StopIteration):
        info["memory"] = "?"
    info["python"] = platform.python_version()
    info["platform"] = platform.platform()
    info["versions"] = {
        "knotwork": f"{getattr(kw, '__version__', '?')} ({Path(kw.__file__).parent})",
        "numpy": np.__version__,
        **{
            name: _version(name)
            for name in ("scipy", "bezier", "tinyspline", "splipy", "geomdl", "rhino3dm")
        },
    }
    try:
        from threadpoolctl import threadpool_info

        info["blas"] = [
            f"{d.get('internal_api')} {d.get('version')} kernel {d.get('architecture')}, "
            f"{d.get('num_threads')} threads ({Path(d.get('filepath', '')).name})"
            for d in threadpool_info()
        ] or ["none loaded"]
    except ImportError:
        info["blas"] = ["threadpoolctl not installed"]
    info["env"] = {
        k: os.environ.get(k, "unset")
        for k in (
            "OPENBLAS_CORETYPE",
            "OPENBLAS_L2_SIZE",
            "KNOTWORK_NUM_THREADS",
            "OPENBLAS_NUM_THREADS",
        )
    }
    return info


def loadavg() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "?"


# --------------------------------------------------------------------------- report


def fmt_ns(x: float | None) -> str:
    if x is None:
        return "—"
    if x >= 1e5:
        return f"{x:,.0f}"
    if x >= 100:
        return f"{x:.0f}"
    if x >= 10:
        return f"{x:.1f}"
    return f"{x:.2f}"


def fmt_count(n: int) -> str:
    if n < 1000:
        return str(n)
    e = round(float(np.log10(n))) if n > 0 else 0
    return f"1e{e}" if n == 10**e else f"{n:,}"


def cell_text(case: Case, lib: str) -> str:
    cell = case.cells.get(lib)
    if cell is None:
        return "—"
    if cell.ns is None:
        return cell.text or "—"
    kwc = case.cells.get("knotwork")
    parts = [fmt_ns(cell.ns)]
    if not lib.startswith("knotwork") and kwc is not None and kwc.ns:
        parts.append(f"**{cell.ns / kwc.ns:.1f}x**")
    if cell.capped:
        parts.append(f"[{fmt_count(cell.count)}]")
    if cell.samples == 1:
        parts.append("(1 run)")
    if cell.diff is not None and lib != "knotwork":
        d = f"Δ{cell.diff:.0e}"
        parts.append(d + (" MISMATCH" if cell.diff > MISMATCH else ""))
    return " ".join(parts)


def table(cases: list[Case], libs: list[str], bw: float) -> list[str]:
    lines: list[str] = []
    group = None
    for case in cases:
        if case.group != group:
            group = case.group
            lines += ["", f"### {group}", ""]
            head = ["case", "points", "floor", *libs]
            lines.append("| " + " | ".join(head) + " |")
            lines.append("|" + "|".join(["---"] * len(head)) + "|")
        floor = fmt_ns(case.floor_bytes / bw * 1e9) if case.floor_bytes else "—"
        row = [case.label, fmt_count(case.m), floor] + [cell_text(case, lib) for lib in libs]
        lines.append("| " + " | ".join(row) + " |")
    return lines


def ratio(cases: dict[str, Case], key: str, peer: str) -> float | None:
    c = cases.get(key)
    if c is None:
        return None
    a, b = c.cells.get("knotwork"), c.cells.get(peer)
    if not a or not b or not a.ns or not b.ns:
        return None
    return b.ns / a.ns


def verdict(
    value: float | None, target: float, higher_is_better: bool = True, unit: str = "x"
) -> str:
    if value is None:
        return "not measured"
    ok = value >= target if higher_is_better else value <= target
    if ok:
        sign = ">=" if higher_is_better else "<="
        return f"**met** ({value:.2f}{unit}; target {sign} {target:g}{unit})"
    short = target / value if higher_is_better else value / target
    return (
        f"**missed** by {short:.2f}x ({value:.2f}{unit}; target "
        f"{'>=' if higher_is_better else '<='} {target:g}{unit})"
    )


def _knotwork_ns(cases: dict[str, Case], key: str) -> float | None:
    c = cases.get(key)
    cell = c.cells.get("knotwork") if c else None
    return cell.ns if cell else None


def _floor_bound(cases: dict[str, Case], key: str, bw: float) -> str:
    """What bounds an evaluation row: the bytes it must write at this machine's bandwidth."""
    c, ns = cases.get(key), _knotwork_ns(cases, key)
    if c is None or not c.floor_bytes or ns is None:
        return ""
    floor = c.floor_bytes / bw * 1e9
    return (
        f"memory floor {floor:.2f} ns/pt ({c.floor_bytes:.0f} B/pt at {bw / 1e9:.1f} GB/s); "
        f"knotwork at {ns / floor:.1f}x it"
    )


def _peer_bound(cases: dict[str, Case], key: str, peer: str) -> str:
    """For a ratio row: what the peer itself costs per point (its work, not ours)."""
    c = cases.get(key)
    a, b = (c.cells.get("knotwork"), c.cells.get(peer)) if c else (None, None)
    if not a or not b or a.ns is None or b.ns is None:
        return ""
    return f"knotwork {fmt_ns(a.ns)} ns/{c.unit}, {peer} {fmt_ns(b.ns)} ns/{c.unit}"


def _faster(
    cases: dict[str, Case], key: str, peer: str, times: float, target: str
) -> tuple[str, str, str]:
    """A target row: knotwork at least ``times`` as fast as ``peer`` on case ``key``, with
    the verdict and what the peer itself costs."""
    return target, verdict(ratio(cases, key, peer), times), _peer_bound(cases, key, peer)


def targets(
    cases: dict[str, Case],
    sizes: tuple[int, int],
    threads: dict[str, Any],
    memory: dict[str, Any],
    bw: float,
    call_floor_ns: float,
) -> list[str]:
    """The targets of issue 13, each with its verdict and, where missed, the measured
    bound that stops it (the memory floor, the peer's own cost, the fixed cost of a call)."""
    small, large = sizes
    L = fmt_count(large)
    rows: list[tuple[str, str, str]] = []
    k = f"eval-d3-3d-sorted-{large}"
    rows.append(
        (
            f"cubic 3-D eval, {L} sorted: <= 2.5 ns/pt",
            verdict(_knotwork_ns(cases, k), 2.5, False, " ns"),
            _floor_bound(cases, k, bw),
        )
    )
    rows.append(_faster(cases, k, "scipy", 19, "... and >= 19x scipy"))
    k = f"eval-d3-3d-random-{large}"
    rows.append(_faster(cases, k, "scipy", 12, f"cubic 3-D eval, {L} random: >= 12x scipy"))
    for nu in (1, 2):
        for order in ("sorted", "random"):
            k = f"deriv{nu}-d3-3d-{order}-{large}"
            rows.append(
                _faster(cases, k, "scipy", 12, f"derivative {nu}, {order}, {L}: >= 12x scipy")
            )
    for order in ("sorted", "random"):
        k = f"eval-d5-3d-{order}-{large}"
        rows.append(_faster(cases, k, "scipy", 10, f"degree 5 3-D, {order}, {L}: >= 10x scipy"))
    k = f"eval-d3-3d-sorted-{small}"
    rows.append(
        (
            f"{fmt_count(small)} parameters per call, cubic 3-D, 100 controls: >= 8x scipy",
            verdict(ratio(cases, k, "scipy"), 8),
            _peer_bound(cases, k, "scipy")
            + f"; a call's fixed cost {call_floor_ns:.0f} ns is {call_floor_ns / small:.1f} ns/pt",
        )
    )
    k = "eval-d3-3d-sorted-1"
    one = _knotwork_ns(cases, k)
    rows.append(
        (
            "one parameter per call: <= 0.8 us",
            verdict(None if one is None else one / 1e3, 0.8, False, " us"),
            f"an empty method call on the curve's core and a 3-value array cost "
            f"{call_floor_ns:.0f} ns here",
        )
    )
    k = f"bezier-d3-{large}"
    rows.append(_faster(cases, k, "bezier", 4, f"Bezier cubic 2-D, {L}: >= 4x dhermes/bezier"))
    k = "fit-interp-100000"
    rows.append(_faster(cases, k, "scipy", 3, "interpolation, 1e5 points: >= 3x scipy"))
    k = "fit-lsq1000-100000"
    rows.append(_faster(cases, k, "scipy", 50, "least squares 1e5 -> 1000 controls: >= 50x scipy"))
    k = "refine-1000"
    rows.append(
        _faster(
            cases,
            k,
            "tinyspline",
            50,
            "refinement of 1,000 knots: >= 50x tinyspline per-knot insertion",
        )
    )
    for order in ("sorted", "random"):
        one_t, two_t = threads.get(1, {}), threads.get(2, {})
        for variant in ("alloc", "out"):
            a, b = one_t.get(f"{order}-{variant}"), two_t.get(f"{order}-{variant}")
            if a is None or b is None:
                continue
            name = "returned array" if variant == "alloc" else "out="
            rows.append(
                (
                    f"2 threads >= 1.8x 1 thread ({order}, {name}, {fmt_count(threads['m'])})",
                    verdict(a / b, 1.8),
                    f"1 thread {fmt_ns(a)} ns/pt, 2 threads {fmt_ns(b)} ns/pt; the "
                    f"1-thread floor is {(8 * 3 + 8) / bw * 1e9:.2f} ns/pt",
                )
            )
    mem = memory.get("knotwork", {})
    if "peak_increase_bytes" in mem:
        extra = mem["peak_increase_bytes"] - mem["output_bytes"]
        ok = extra <= 4 << 20
        rows.append(
            (
                f"peak memory of a {fmt_count(mem['m'])}-point evaluation <= output + O(controls)",
                f"**{'met' if ok else 'missed'}**: peak rose "
                f"{mem['peak_increase_bytes'] / 2**20:.1f} MiB "
                f"for a {mem['output_bytes'] / 2**20:.1f} MiB output ({extra / 2**20:+.1f} MiB; "
                f"allowance 4 MiB for allocator and page granularity)",
                "",
            )
        )
    lines = ["| target | result | measured bound |", "|---|---|---|"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return lines


def call_floor() -> float:
    """ns of the least a one-point call must do from Python: one method call on a
    curve's core object and one 3-value result array (the best of 7 runs of 20,000)."""
    core = kw.BSpline.clamped(np.zeros((4, 3)), 3)._core
    fn = lambda: (core.dim, np.empty(3))  # noqa: E731
    import timeit

    return min(timeit.repeat(fn, number=20_000, repeat=7)) / 20_000 * 1e9


def scale_table(quick: bool) -> list[str]:
    """knotwork's ns per point for a cubic 3-D curve (sorted parameters, one thread,
    ``out=`` into a reused array) across parameter counts and control-point counts: a
    flat table is a cost per point that does not grow with either."""
    ms = [10**3, 10**5, 10**6] if quick else [10**3, 10**5, 10**6, 10**7, 10**8]
    ns = [10**2, 10**4] if quick else [10**2, 10**4, 10**6]
    lines = [
        "| control points | " + " | ".join(f"{fmt_count(m)} parameters" for m in ms) + " |",
        "|---" * (len(ms) + 1) + "|",
    ]
    for n in ns:
        t, c = make_curve(n, 3, 3)
        curve = kw.BSpline(t, c, 3)
        row = []
        for m in ms:
            row.append(f"{_best_ns_per_point(curve, np.linspace(t[3], t[-4], m)):.2f}")
        lines.append(f"| {fmt_count(n)} | " + " | ".join(row) + " |")
    return lines


def _best_ns_per_point(curve: kw.BSpline, u: np.ndarray) -> float:
    out = np.empty((len(u), 3))
    curve(u, out=out)  # the per-span forms are built on first use, then kept
    reps = max(1, min(50, 10**7 // len(u)))
    best = min(timed(lambda: curve(u, out=out)) for _ in range(reps))
    return best / len(u) * 1e9


def dask_rows(quick: bool) -> list[str]:
    """bench/dask_scale.py's row: evaluation on a 2-process LocalCluster against one process."""
    try:
        import dask_scale  # bench/ is on sys.path when this script runs
    except ImportError as exc:
        return [f"not measured: {exc}"]
    size = 10**6 if quick else 10**8
    try:
        return dask_scale.rows(
            size=size,
            chunk=2 * 10**6 if not quick else 250_000,
            fit_size=2 * 10**5 if quick else 2 * 10**6,
            workers=2,
        )
    except Exception as exc:  # a benchmark reports; it does not lose the other rows
        return [f"not measured: {type(exc).__name__}: {exc}"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="1e4 and 1e5 points, short repeats")
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "RESULTS.md")
    ap.add_argument("--only", default=None, help="only cases whose key contains this")
    ap.add_argument("--worker", nargs="+", help=argparse.SUPPRESS)
    args = ap.parse_args()

    if args.worker:
        kind = args.worker[0]
        if kind == "threads":
            print(json.dumps(worker_threads(int(args.worker[1]), float(args.worker[2]))))
        elif kind == "memory":
            print(json.dumps(worker_memory(args.worker[1], int(args.worker[2]))))
        return 0

    try:
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
    except ImportError:
        pass

    quick = args.quick
    cfg = Config(
        quick=quick,
        sizes=(10_000, 100_000) if quick else (1_000, 1_000_000),
        budget=0.3 if quick else 2.0,
        slot=0.02 if quick else 0.05,
        min_samples=3 if quick else 5,
        max_samples=300 if quick else 2000,
        caps=CAPS_QUICK if quick else CAPS_FULL,
        mem_points=1_000_000 if quick else 10_000_000,
        thread_points=100_000 if quick else 1_000_000,
    )
    started = datetime.datetime.now(datetime.timezone.utc)
    load_start = loadavg()
    info = machine_info()
    bw, bw_detail = write_bandwidth()
    print(f"write bandwidth {bw / 1e9:.1f} GB/s; load {load_start}", flush=True)

    libs = ["knotwork", "knotwork out=", *PEERS]
    cases = make_cases(cfg)
    if args.only:
        cases = [c for c in cases if args.only in c.key]
    t_all = time.perf_counter()
    for case in cases:
        t0 = time.perf_counter()
        run_case(case, cfg, libs)
        print(
            f"{case.key:28s} {time.perf_counter() - t0:6.1f}s  "
            + "  ".join(f"{lib}={fmt_ns(c.ns)}" for lib, c in case.cells.items() if c.ns),
            flush=True,
        )
    bykey = {c.key: c for c in cases}

    # Threads: 1 and 2, each in its own process (the variable is read once, at import).
    threads: dict[Any, Any] = {"m": cfg.thread_points}
    if not args.only or "thread" in args.only:
        # 1, 2, 1, 2: the best median of each setting, so that a burst of load on the
        # shared machine during one run does not decide the ratio.
        for _ in range(2):
            for n in (1, 2):
                res = run_worker(
                    ["threads", str(cfg.thread_points), str(cfg.budget)],
                    {"KNOTWORK_NUM_THREADS": str(n)},
                )
                print(f"threads={n}: {res}", flush=True)
                prev = threads.get(n)
                if prev is None or "error" in prev:
                    threads[n] = res
                elif "error" not in res:
                    threads[n] = {
                        k: min(v, res[k]) if isinstance(v, float) and k in res else v
                        for k, v in prev.items()
                    }
    # Peak memory, each in a fresh process.
    memory: dict[str, Any] = {}
    if not args.only or "memory" in args.only:
        for lib in ("knotwork", "knotwork out=", "scipy"):
            if lib == "scipy" and not INSTALLED["scipy"]:
                continue
            memory[lib] = run_worker(["memory", lib, str(cfg.mem_points)], {})
            print(f"memory {lib}: {memory[lib]}", flush=True)
    load_end = loadavg()
    elapsed = time.perf_counter() - t_all

    busy = float(load_start.split()[0]) > 0.5 * (info.get("usable_cores") or 1)
    load_note = (
        "the machine was shared, so treat single numbers as noisy; the ratios, measured "
        "interleaved, hold better."
        if busy
        else "a quiet machine."
    )
    out: list[str] = []
    out += [
        "# knotwork against its peers",
        "",
        f"Written by `python bench/peers.py{' --quick' if quick else ''}` on "
        f"{started:%Y-%m-%d %H:%M} UTC ({elapsed / 60:.1f} min). Load average "
        f"(1/5/15 min) {load_start} at the start, {load_end} at the end: "
        f"{load_note}",
        "",
        "## Machine",
        "",
        f"- CPU: {info['cpu']} ({info['simd']}); {info['cores']} cores, "
        f"{info['usable_cores']} usable; "
        f"memory {info['memory']}",
        f"- single-thread write bandwidth into 256 MiB: **{bw / 1e9:.1f} GB/s** (fastest of 7 "
        "`ndarray.fill` and 7 `memset`; medians "
        + ", ".join(f"{k} {v / 1e9:.1f} GB/s" for k, v in bw_detail.items())
        + ")",
        f"- Python {info['python']} on {info['platform']}",
        "- versions: " + ", ".join(f"{k} {v}" for k, v in info["versions"].items()),
        "- BLAS (threadpoolctl): " + "; ".join(info["blas"]),
        "- environment: " + ", ".join(f"{k}={v}" for k, v in info["env"].items()),
        "",
        "## Targets (issue 13)",
        "",
        *targets(bykey, cfg.sizes, threads, memory, bw, call_floor()),
        "",
        "## Cost per point across sizes",
        "",
        *scale_table(quick),
        "",
        "## Past one process (knotwork.dask)",
        "",
        *dask_rows(quick),
        "",
        "## Table",
        "",
        "Each cell: median **ns per point** (per knot for refinement); the **ratio** peer / "
        "knotwork (above 1: knotwork is faster); `[n]`: timed on n evenly strided points "
        "of the case (per-point Python APIs); `Δ`: max abs difference from knotwork's "
        f"result (MISMATCH above {MISMATCH:g}). `floor`: bytes moved per point (output "
        "written + 8 B of parameter read) / the write bandwidth above. One thread. "
        "`knotwork out=`: the same call writing into a reused array (no allocation, no "
        "page faults); the ratios use the plain call. `—`: the library has no such "
        "operation here.",
        *table(cases, libs, bw),
        "",
        "## Threads",
        "",
        "Cubic 3-D evaluation, each setting in its own process (`KNOTWORK_NUM_THREADS`), "
        "run twice alternately (1, 2, 1, 2); the better median of each is shown.",
        "",
        "| parameters | call | 1 thread ns/pt | 2 threads ns/pt | speed-up |",
        "|---|---|---|---|---|",
    ]
    for order in ("sorted", "random"):
        for variant, name in (("alloc", "returned array"), ("out", "out=")):
            a = threads.get(1, {}).get(f"{order}-{variant}")
            b = threads.get(2, {}).get(f"{order}-{variant}")
            if a is not None and b is not None:
                out.append(
                    f"| {order} {fmt_count(cfg.thread_points)} | {name} | {fmt_ns(a)} | "
                    f"{fmt_ns(b)} | {a / b:.2f}x |"
                )
    for n in (1, 2):
        if isinstance(threads.get(n), dict) and "error" in threads[n]:
            out.append(f"| {n} thread(s) | error | {threads[n]['error']} | | |")
    out += [
        "",
        "## Peak memory",
        "",
        f"One evaluation of {fmt_count(cfg.mem_points)} sorted points (cubic 3-D) in a fresh "
        "process: the peak resident size during the call (`VmHWM` after it) minus the "
        "resident size before it, against the output array. `out=` writes into an array "
        "made and touched before the call, so its rise should be about zero. Minor page "
        "faults: 4 KiB pages fault one by one (numpy asks for 2 MiB transparent huge pages "
        "for its own large arrays).",
        "",
        "| library | output MiB | peak rise MiB | minor page faults | seconds |",
        "|---|---|---|---|---|",
    ]
    for lib, r in memory.items():
        if "error" in r:
            out.append(f"| {lib} | {r['error']} | | | |")
        else:
            out.append(
                f"| {lib} | {r['output_bytes'] / 2**20:.1f} | "
                f"{r['peak_increase_bytes'] / 2**20:.1f} | "
                f"{r['minor_faults']:,} | {r['seconds']:.3f} |"
            )
    out += [
        "",
        "## How each library is called",
        "",
        "- knotwork: `BSpline(t, c, p)(u, nu)` (the derivative curve made once and kept, "
        "as scipy's), `.derivatives(u, k)` for orders 0..k at once (against scipy once per "
        "order), `Bezier(c)(u)` (scaled Bernstein form), `basis(t, p, u)`, "
        "`basis_sparse(t, p, u)`, `.refine(x)`, `BSpline.interpolate`, `BSpline.fit`.",
        "- scipy: `BSpline(t, c, p)(u, nu)`, `BSpline.design_matrix` (`.toarray()` for dense), "
        "`scipy.interpolate.insert` once per knot, `make_interp_spline`, `make_lsq_spline`.",
        "- dhermes/bezier: `Curve(nodes, degree).evaluate_multi(u)`.",
        "- tinyspline: `BSpline.eval_all(list)` (the list made outside the timing), "
        "`derive(k)` made outside the timing, `insert_knot(u, 1)` once per knot.",
        "- splipy: `Curve(u)`, `Curve.derivative(u, d=k)`, `BSplineBasis.evaluate(u, sparse=)`, "
        "`insert_knot(list)`.",
        "- geomdl: `Curve(normalize_kv=False).evaluate_list(list)`, `derivatives(u, k)` per point; "
        "its refinement (pure Python, seconds per call) is skipped.",
        "- rhino3dm: `NurbsCurve.PointAt(t)` / `DerivativeAt(t, k)` per point (3-D points, "
        "z = 0 for 2-D), "
        "`Knots.InsertKnot(u, 1)` per knot on a fresh curve.",
        "- tinyspline snaps a parameter within 1e-4 of a knot onto the knot (its "
        "`TS_KNOT_EPSILON`): its MISMATCH flags come from those parameters (about 0.01 % "
        "of them here), not from its arithmetic.",
        "- The B-spline cases use 100 control points on clamped non-uniform knots (interior "
        "spacing 0.5..1.5); Bezier cases are B-splines on Bezier knots for the B-spline peers.",
        "",
    ]
    text = "\n".join(out)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text, encoding="utf-8")
    print(text)
    print(f"\nwrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
