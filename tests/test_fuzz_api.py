"""The Python API fuzzed with hypothesis, on the generators of the core's fuzz harness.

``crates/knotwork/examples/fuzz.rs`` describes its generators at its top; these mirror
them: floats 85 % ordinary (uniform in [-10, 10]) and 15 % hostile (NaN, +-inf, +-1e300,
1e-300, 5e-324, 0, -0, the largest float, the smallest normal one, 1e154); tolerances
75 % ``10^U(-12, 0)`` and 25 % hostile (0, -1, NaN, inf, 1e-300, 1e-20, 1e300, 5e-324);
sizes 85 % small (0-12) and 15 % huge (1e5, 1e6, 1e9, 2^32, 2^62, 2^64 - 1); knots of
the notes' three kinds or random sorted values with repeats, 15 % on a hostile scale
(spacing 1e-200, magnitudes 1e300, ends 1e-300 apart); Bezier curves of degree 0-8,
B-splines of degree 0-6 (clamped, unclamped, closed, random knots) and NURBS (weights
15 % hostile), in dimension 1-3, control points 15 % scaled by 1e300 or 1e-300.

Each entry point must give a result or a ``knotwork.CurveError``: never another
exception, a crash, a hang, or an accepted call whose result holds a NaN.

The run happens in a child process (this file with ``--run``) under a time limit, so
that a hang or an abort is reported, with the call that caused it, instead of stopping
the test session. It prints a JSON summary (calls per entry point, findings) that
``scripts/reliability.py`` reads. Default profile: a fixed set of examples, about a
minute on this machine; ``HYPOTHESIS_PROFILE=explore`` draws new ones, and
``FUZZ_EXAMPLES=N`` sets the examples per entry point.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve()
#: Seconds without a new example before a child counts as hung.
CALL_LIMIT = 5.0
#: Examples per entry point in the default profile.
EXAMPLES = int(os.environ.get("FUZZ_EXAMPLES", "80"))

#: Findings whose fix another engineer owns, by entry point: (owner, what it is). A
#: finding listed here does not fail the test; one that is gone must be removed.
KNOWN: dict[str, tuple[str, str]] = {}


#: The entry points, in the order they run (``_entries`` builds them in the child).
_ENTRY_NAMES = [
    "construct", "evaluate", "evaluate_many", "extrapolate", "derivatives", "nu",
    "insert_knot", "refine", "elevate", "split", "reversed", "length", "flatten",
    "closest_point", "bounding_box", "to_beziers", "curvature", "reduce", "simplify",
    "sample_equal_length", "transform", "save_load", "basis", "interpolate", "smooth",
]  # fmt: skip


def _strategies() -> dict[str, Any]:
    """The generators (built on first use: hypothesis and knotwork load in the child)."""
    import numpy as np
    from hypothesis import strategies as st

    import knotwork as kw

    hostile_floats = [
        math.nan,
        math.inf,
        -math.inf,
        1e300,
        -1e300,
        1e-300,
        5e-324,
        0.0,
        -0.0,
        sys.float_info.max,
        sys.float_info.min,
        1e154,
    ]
    hostile_tols = [0.0, -1.0, math.nan, math.inf, 1e-300, 1e-20, 1e300, 5e-324]
    huge_sizes = [0, 1, 10**5, 10**6, 10**9, 2**32, 2**62, 2**64 - 1]

    def mostly(p: int, usual: Any, rare: Any) -> Any:
        """``usual`` p % of the time, else ``rare``."""
        return st.integers(0, 99).flatmap(lambda k: usual if k < p else rare)

    floats = mostly(85, st.floats(-10, 10), st.sampled_from(hostile_floats))
    tols = mostly(75, st.floats(-12, 0).map(lambda e: 10.0**e), st.sampled_from(hostile_tols))
    sizes = mostly(85, st.integers(0, 12), st.sampled_from(huge_sizes))

    @st.composite
    def knots(draw: Any, degree: int, n_control: int) -> list[float]:
        m = n_control + degree + 1
        kind = draw(st.sampled_from(["clamped", "unclamped", "random"]))
        if kind == "clamped":
            values = kw.KnotVector.clamped(n_control, degree).values.tolist()
        elif kind == "unclamped":
            values = kw.KnotVector.unclamped(n_control, degree).values.tolist()
        else:
            steps = draw(
                st.lists(st.sampled_from([0.0, 0.0, 0.5, 1.0, 2.0]), min_size=m - 1, max_size=m - 1)
            )
            values = [0.0]
            for s in steps:
                values.append(values[-1] + s)
        scale = draw(mostly(85, st.just(None), st.sampled_from(["tiny", "huge", "apart"])))
        if scale == "tiny":
            values = [v * 1e-200 for v in values]
        elif scale == "huge":
            values = [v * 1e300 for v in values]
        elif scale == "apart":
            lo, hi = values[0], values[-1]
            values = [1e-300 * (v - lo) / (hi - lo) if hi > lo else v for v in values]
        return values

    @st.composite
    def points(draw: Any, n: int, dim: int) -> Any:
        raw = draw(st.lists(floats, min_size=n * dim, max_size=n * dim))
        array = np.array(raw, dtype=np.float64).reshape(n, dim)
        scale = draw(mostly(85, st.just(1.0), st.sampled_from([1e300, 1e-300])))
        with np.errstate(all="ignore"):
            return array * scale

    @st.composite
    def curves(draw: Any) -> Any:
        dim = draw(st.sampled_from([2, 2, 2, 1, 3]))
        kind = draw(st.sampled_from(["bezier", "clamped", "unclamped", "closed", "knots", "nurbs"]))
        if kind == "bezier":
            degree = draw(st.integers(0, 8))
            return kw.Bezier(draw(points(degree + 1, dim)))
        degree = draw(st.integers(0, 6))
        n = draw(st.integers(degree + 1, degree + 6))
        cps = draw(points(n, dim))
        if kind == "clamped":
            return kw.BSpline.clamped(cps, degree)
        if kind == "unclamped":
            return kw.BSpline.unclamped(cps, degree)
        if kind == "closed":
            return kw.BSpline.closed(cps, degree)
        kv = draw(knots(degree, n))
        if kind == "knots":
            return kw.BSpline(kv, cps, degree)
        weights = draw(
            st.lists(
                mostly(85, st.floats(0.1, 10), st.sampled_from([1e-300, 1e300])),
                min_size=n,
                max_size=n,
            )
        )
        return kw.NURBS(kv, cps, degree, weights=weights)

    def parameter(curve: Any) -> Any:
        a, b = curve.domain
        inside = st.floats(0, 1).map(lambda t: a + t * (b - a) if t < 1 else b)
        return mostly(70, inside, floats)

    return {
        "floats": floats,
        "tols": tols,
        "sizes": sizes,
        "knots": knots,
        "points": points,
        "curves": curves,
        "parameter": parameter,
        "st": st,
    }


# --------------------------------------------------------------------------------------
# Entry points: each draws its arguments and calls one public function
# --------------------------------------------------------------------------------------


def _entries() -> dict[str, Callable[[Any, dict[str, Any]], Any]]:
    import numpy as np

    import knotwork as kw

    def on_curve(call: Callable[[Any, Any, dict[str, Any]], Any]) -> Callable[..., Any]:
        def run(draw: Any, g: dict[str, Any]) -> Any:
            curve = _attempt(lambda: draw(g["curves"]()))
            if curve is None:
                return None
            return call(curve, draw, g)

        return run

    def u(curve: Any, draw: Any, g: dict[str, Any]) -> float:
        value: float = draw(g["parameter"](curve))
        return value

    return {
        "construct": lambda draw, g: draw(g["curves"]()),
        "evaluate": on_curve(lambda c, d, g: c(u(c, d, g))),
        "evaluate_many": on_curve(
            lambda c, d, g: c(np.array([u(c, d, g) for _ in range(d(g["st"].integers(1, 9)))]))
        ),
        "extrapolate": on_curve(lambda c, d, g: c(d(g["floats"]), extrapolate=True)),
        "derivatives": on_curve(lambda c, d, g: c.derivatives(u(c, d, g), d(g["sizes"]))),
        "nu": on_curve(lambda c, d, g: c(u(c, d, g), d(g["sizes"]))),
        "insert_knot": on_curve(
            lambda c, d, g: (
                c.insert_knot(u(c, d, g), d(g["sizes"])) if hasattr(c, "insert_knot") else None
            )
        ),
        "refine": on_curve(
            lambda c, d, g: (
                c.refine(sorted(u(c, d, g) for _ in range(3))) if hasattr(c, "refine") else None
            )
        ),
        "elevate": on_curve(lambda c, d, g: c.elevate(d(g["sizes"]))),
        "split": on_curve(lambda c, d, g: c.split(u(c, d, g))),
        "reversed": on_curve(lambda c, d, g: c.reversed()),
        "length": on_curve(lambda c, d, g: c.length(tol=d(g["tols"]))),
        "flatten": on_curve(lambda c, d, g: c.flatten(d(g["tols"]))),
        "closest_point": on_curve(
            lambda c, d, g: c.closest_point(
                [[d(g["floats"]) for _ in range(c.dim)]], tol=d(g["tols"])
            )
        ),
        "bounding_box": on_curve(lambda c, d, g: c.bounding_box()),
        "to_beziers": on_curve(
            lambda c, d, g: c.to_beziers() if hasattr(c, "to_beziers") else None
        ),
        "curvature": on_curve(lambda c, d, g: c.curvature(u(c, d, g))),
        "reduce": on_curve(lambda c, d, g: c.reduce(tol=d(g["tols"]))),
        "simplify": on_curve(
            lambda c, d, g: c.simplify(d(g["tols"])) if hasattr(c, "simplify") else None
        ),
        "sample_equal_length": on_curve(lambda c, d, g: c.sample_equal_length(d(g["sizes"]))),
        "transform": on_curve(
            lambda c, d, g: c.transform(
                np.array([[d(g["floats"]) for _ in range(c.dim)] for _ in range(c.dim)])
            )
        ),
        "save_load": on_curve(lambda c, d, g: kw.loads(kw.dumps(c))),
        "basis": lambda d, g: _basis(d, g),
        "interpolate": lambda d, g: kw.BSpline.interpolate(
            d(g["points"](d(g["st"].integers(2, 8)), 2)), d(g["st"].integers(0, 5))
        ),
        "smooth": lambda d, g: kw.BSpline.smooth(
            d(g["points"](12, 2)), d(g["sizes"]), lam=d(g["tols"])
        ),
    }


def _basis(draw: Any, g: dict[str, Any]) -> Any:
    import knotwork as kw

    degree = draw(g["st"].integers(0, 6))
    n = draw(g["st"].integers(degree + 1, degree + 6))
    values = draw(g["knots"](degree, n))
    kv = _attempt(lambda: kw.KnotVector(values))
    if kv is None:
        return None
    a, b = values[degree], values[n]
    t = draw(g["st"].floats(0, 1))
    u = draw(g["st"].sampled_from([a + t * (b - a), draw(g["floats"])]))
    kw.basis(values, degree, u)
    return kw.basis_derivatives(values, degree, u, draw(g["sizes"]))


def _attempt(make: Callable[[], Any]) -> Any:
    """``make()``, or None where knotwork refuses (a CurveError is a right answer)."""
    import knotwork as kw

    try:
        return make()
    except kw.CurveError:
        return None


def _describe(value: Any) -> str:
    """A drawn value as text that rebuilds it (a curve with its numbers)."""
    if hasattr(value, "control_points"):
        parts = [f"control_points={value.control_points.tolist()!r}"]
        for name in ("knots", "weights"):
            if hasattr(value, name):
                parts.append(f"{name}={getattr(value, name).tolist()!r}")
        parts.append(f"degree={value.degree}")
        if getattr(value, "periodic", False):
            parts.append("periodic=True")
        return f"{type(value).__name__}({', '.join(parts)})"
    return repr(value)[:300]


def _nan_in(value: Any, depth: int = 0) -> bool:
    """Whether a result holds a NaN anywhere (arrays, tuples, curves' numbers)."""
    import numpy as np

    if depth > 4 or value is None or isinstance(value, (str, bool)):
        return False
    if isinstance(value, float):
        return math.isnan(value)
    if isinstance(value, np.ndarray):
        return value.dtype.kind == "f" and bool(np.isnan(value).any())
    if isinstance(value, (list, tuple)):
        return any(_nan_in(v, depth + 1) for v in value)
    for name in ("control_points", "knots", "weights"):
        if hasattr(value, name) and _nan_in(np.asarray(getattr(value, name)), depth + 1):
            return True
    return False


# --------------------------------------------------------------------------------------
# The child: runs every entry point under hypothesis, writes the summary
# --------------------------------------------------------------------------------------


def _property(
    name: str,
    entry: Callable[[Any, dict[str, Any]], Any],
    g: dict[str, Any],
    counts: dict[str, int],
    status_path: str,
    explore: bool,
    last: list[list[str]],
) -> Callable[[], None]:
    """The hypothesis test of one entry point: a result without NaN, or a CurveError."""
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    import knotwork as kw

    @settings(
        max_examples=EXAMPLES,
        derandomize=not explore,
        deadline=None,
        database=None,
        suppress_health_check=list(HealthCheck),
        report_multiple_bugs=False,
    )
    @given(st.data())
    def one(data: Any) -> None:
        counts["executions"] += 1
        with open(status_path, "w") as f:  # where a hang or an abort happened
            f.write(f"{name} #{counts['executions']}")
        drawn: list[str] = []
        last[:] = [drawn]

        def draw(strategy: Any) -> Any:
            value = data.draw(strategy)
            drawn.append(_describe(value))
            with open(status_path, "w") as f:  # the call's inputs so far, for a hang
                f.write(f"{name} #{counts['executions']}: " + "; ".join(drawn))
            return value

        try:
            result = entry(draw, g)
        except kw.CurveError:
            counts["refused"] += 1
            return
        assert not _nan_in(result), f"accepted, with NaN in the result: {result!r}"[:500]

    runner: Callable[[], None] = one
    return runner


def _run(status_path: str, out_path: str) -> None:
    """Runs the entry points named in FUZZ_ENTRIES (default: all), one JSON line each."""
    g = _strategies()
    wanted = [e for e in os.environ.get("FUZZ_ENTRIES", "").split(",") if e]
    explore = os.environ.get("HYPOTHESIS_PROFILE") == "explore"
    for name, entry in _entries().items():
        if wanted and name not in wanted:
            continue
        counts = {"executions": 0, "refused": 0}
        last: list[list[str]] = [[]]
        one = _property(name, entry, g, counts, status_path, explore, last)
        finding = None
        start = time.perf_counter()
        try:
            one()
        except BaseException as exc:  # the shrunk failure (a Rust panic is a BaseException)
            if isinstance(exc, KeyboardInterrupt):
                raise
            text = "".join(traceback.format_exception_only(type(exc), exc))
            finding = {
                "entry": name,
                "kind": type(exc).__name__,
                "message": text[-800:],
                "input": "; ".join(last[0])[:3000],  # the last (shrunk) example's draws
            }
        line = {"entry": name, **counts, "seconds": round(time.perf_counter() - start, 2)}
        with open(out_path, "a") as f:
            f.write(json.dumps({"counts": line, "finding": finding}) + "\n")


def run_fuzz(call_limit: float = CALL_LIMIT) -> dict[str, Any]:
    """Runs the fuzz in child processes: one that hangs (no new example for
    ``call_limit`` seconds) or dies is a finding, and a new child goes on with the
    entry points left."""
    explore = os.environ.get("HYPOTHESIS_PROFILE") == "explore"
    left = list(_ENTRY_NAMES)
    entries: dict[str, dict[str, Any]] = {}
    findings: list[dict[str, Any]] = []
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        status = os.path.join(folder, "status")
        while left:
            out = os.path.join(folder, f"out{len(left)}.jsonl")
            env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
            env["FUZZ_ENTRIES"] = ",".join(left)
            env.setdefault("PYTHONHASHSEED", "0")  # the same examples on every run
            Path(status).write_text("")
            proc = subprocess.Popen(
                [sys.executable, str(HERE), "--run", status, out],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE,
                text=True,
                env=env,
            )
            failure = _watch(proc, status, call_limit)
            done = (
                [json.loads(x) for x in Path(out).read_text().splitlines()]
                if os.path.exists(out)
                else []
            )
            for item in done:
                name = item["counts"].pop("entry")
                entries[name] = item["counts"]
                left.remove(name)
                if item["finding"]:
                    findings.append(item["finding"])
            if failure is not None:
                where = Path(status).read_text()
                name = where.split(" ", 1)[0] if where else left[0]
                findings.append({"entry": name, "kind": failure, "message": where[:3000]})
                entries[name] = {"executions": 0, "refused": 0}
                if name in left:
                    left.remove(name)
    return {
        "profile": "explore" if explore else "reproducible",
        "examples_per_entry": EXAMPLES,
        "seconds": round(time.perf_counter() - start, 1),
        "executions": sum(c["executions"] for c in entries.values()),
        "entry_points": entries,
        "findings": findings,
    }


def _watch(proc: subprocess.Popen[str], status: str, call_limit: float) -> str | None:
    """Waits for the child: None when it ends well, else "hang" or "crash (status)"."""
    while proc.poll() is None:
        time.sleep(0.2)
        if time.time() - os.path.getmtime(status) > call_limit:
            proc.kill()
            proc.communicate()
            return "hang"
    _, stderr = proc.communicate()
    return None if proc.returncode == 0 else f"crash ({proc.returncode}): {stderr[-300:]}"


def test_fuzz_the_python_api() -> None:
    summary = run_fuzz()
    assert set(summary["entry_points"]) == set(_ENTRY_NAMES)
    findings = summary["findings"]
    new = [f for f in findings if f["entry"].split(" ")[0] not in KNOWN]
    assert not new, json.dumps(new, indent=1)[:6000]
    # (a known finding not seen this run may be fixed, or not drawn: scripts/reliability.py
    # lists both, and the hostile table's strict xfails hold each fix)
    entries = summary["entry_points"]
    assert len(entries) >= 25
    # every entry point ran, and was answered (not only refused) some of the time
    for name, counts in entries.items():
        if name not in KNOWN:  # (a finding stops its entry point's run)
            assert counts["executions"] >= min(EXAMPLES, 10), (name, counts)
    assert summary["executions"] >= 25 * min(EXAMPLES, 10)


def test_overflow_is_signed_inf_on_every_kernel() -> None:
    """The fuzz's NaN findings (a line extrapolated to ``u = 1e300``, basis derivatives on
    knots 1e-200 apart, Bezier curves far out): a value beyond float64 is ``±inf`` with
    the exact value's sign on every kernel path, the same bits in a batch as alone
    (docs/accuracy.md, "Overflow"). The closed form: control points ``(-1)^i`` on the
    knots of one span ``[0, h]`` make ``P(u) = (1 - 2u/h)^p``, exactly evaluable in
    Python's integers and fractions."""
    from fractions import Fraction

    import numpy as np

    import knotwork as kw
    from knotwork import _core

    def exact(p: int, h: float, k: int, u: float) -> float:
        if k > p:
            return 0.0
        falling = math.prod(range(p - k + 1, p + 1))
        value = falling * Fraction(-2) ** k / Fraction(h) ** k
        value *= (1 - 2 * Fraction(u) / Fraction(h)) ** (p - k)
        try:
            return float(value)
        except OverflowError:
            return math.inf if value > 0 else -math.inf

    us = np.array([1e154, -1e154, 1e300, -1e300, -1e100, 0.25, 7.5])
    for kernel in ("auto", "power", "bernstein", "deboor"):
        for portable in (False, True):
            _core._force_kernel(kernel, portable)
            try:
                for p in (1, 2, 3, 5):
                    pts = [[(-1.0) ** i, 2 * (-1.0) ** i] for i in range(p + 1)]
                    for curve in (
                        kw.BSpline([0.0] * (p + 1) + [1.0] * (p + 1), pts, p),
                        kw.Bezier(pts),
                    ):
                        got = curve.derivatives(us, 2, extrapolate=True)
                        for k in range(3):
                            for i, u in enumerate(us):
                                want = exact(p, 1.0, k, float(u))
                                for c, scale in enumerate((1, 2)):
                                    g = got[k, i, c]
                                    assert not math.isnan(g), (kernel, p, k, u)
                                    if math.isinf(want * scale):
                                        assert g == want * scale, (kernel, p, k, u, g)
                                    else:
                                        assert math.isclose(g, want * scale, rel_tol=1e-11), (
                                            kernel,
                                            p,
                                            k,
                                            u,
                                            g,
                                        )
                            alone = np.array(
                                [curve.derivatives(u, 2, extrapolate=True) for u in us]
                            )
                            assert np.array_equal(alone.transpose(1, 0, 2), got), (kernel, p)
                h = 1e-200
                knots = [0.0] * 4 + [h] * 4
                got = kw.basis_derivatives(knots, 3, 0.0, 3)
                assert np.array_equal(got[2], [math.inf, -math.inf, math.inf, 0.0])
                curve = kw.BSpline(knots, [[1.0], [-1.0], [1.0], [-1.0]], 3)
                d = curve.derivatives([0.0, 0.5 * h, h], 3)
                assert np.array_equal(d[2, :, 0], [math.inf, 0.0, -math.inf]), kernel
                assert np.array_equal(d[3, :, 0], [-math.inf] * 3), kernel
            finally:
                _core._force_kernel("auto", False)


if __name__ == "__main__" and sys.argv[1:2] == ["--run"]:
    _run(sys.argv[2], sys.argv[3])
elif __name__ == "__main__":  # a person's run: python tests/test_fuzz_api.py
    print(json.dumps(run_fuzz(), indent=1))
