"""Writes docs/reliability.md: what knotwork promises, and how each promise is tested.

    bash scripts/dev.sh python scripts/reliability.py            # everything (minutes)
    bash scripts/dev.sh python scripts/reliability.py --quick    # no benchmark, short fuzz

Each source of the page is one function below; a source that is not in this checkout
(a script another part of the project has not landed) is reported as missing, never
made up. The sources:

- the bad-input table, ``TABLE`` and ``CLI_TABLE`` of tests/test_hostile.py (its counts
  are deterministic: tests/test_hostile.py checks that the committed page shows them);
- the studio's attacks, the test ids of tests/studio/test_attacks.py;
- the Python fuzz, ``run_fuzz()`` of tests/test_fuzz_api.py (hypothesis);
- the Rust fuzz, the JSON summary of ``cargo run --profile release -p knotwork --example fuzz``
  (``--rust-profile dev-release`` where an LTO build is too slow);
- the kernels, ``scripts/kernel_report.py --json`` (paths forced, references, worst error);
- the growth exponents, ``bench/growth.py --json``.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path
from types import ModuleType
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "reliability.md"

PROMISES = [
    (
        "One parameter, one answer",
        "a point's result does not depend on the batch it is in, its order, the thread "
        "count, the kernel chosen or `out=`",
        "tests/test_kernels.py and crates/knotwork/tests/kernels.rs force every kernel "
        "path and compare `curve(u)[i]` with `curve(u[i])` bit for bit",
    ),
    (
        "Typed errors",
        "bad input raises a `knotwork.CurveError` subclass (a `ValueError`) whose "
        "`argument`, `rule` and `value` say what is wrong, and whose message names them",
        "tests/test_errors.py pins each message; tests/test_hostile.py (the table below) "
        "checks class, argument, rule and value on hostile calls",
    ),
    (
        "No panic, abort, hang or NaN",
        "no input reaches a Rust panic or an interpreter crash, sizes that cannot fit "
        "fail at once, and an accepted call never returns NaN",
        "tests/test_hostile.py runs every row in a worker process under a time limit; "
        "tests/test_fuzz_api.py and the Rust fuzz harness (below) generate hostile input",
    ),
    (
        "A failed call changes nothing",
        "after an error every curve and every `out=` buffer is as it was",
        "tests/test_hostile.py compares pickled curves and buffer bytes around each row",
    ),
    (
        "Accuracy bounds",
        "each kernel's error against the exact value stays within its documented bound "
        "(in terms of `sum |N_i P_i|` and the unit roundoff)",
        "tests/test_kernels.py against the exact-rational references of tests/naive.py; "
        "the worst errors seen are below",
    ),
    (
        "Linear cost",
        "operations documented as linear in the control points are linear",
        "bench/growth.py fits the exponent of each between 1e3 and 1e6 control points "
        "(a benchmark, never a timed test)",
    ),
    (
        "The studio never answers 5xx",
        "every failure of the library is a 4xx with the error's field, rule and value; "
        "only local hosts, nothing outside `static/`, no foreign origin, 1 MB bodies",
        "tests/studio/test_attacks.py (the attacks below) and tests/studio/test_api.py",
    ),
]


def _module(path: Path, name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


# --------------------------------------------------------------------------------------
# Sources
# --------------------------------------------------------------------------------------


def hostile_table() -> dict[str, Any]:
    """The bad-input table's rows, counted by class, by the issue's kinds, by owner."""
    t = _module(ROOT / "tests" / "test_hostile.py", "_hostile_table")
    rows = t.TABLE
    classes = Counter(
        "a NaN-free answer or a CurveError" if r.error == "answer" else r.error for r in rows
    )
    kinds = Counter(r.kind for r in rows) + Counter(kind for *_, kind in t.CLI_TABLE)
    areas = Counter(_area(r.code) for r in rows)
    areas["command line"] = len(t.CLI_TABLE)
    open_rows = [(r.code, r.owner, r.kind) for r in rows if r.owner]
    open_rows += [(" ".join(("knotwork", *a)), o, k) for a, _, o, k in t.CLI_TABLE if o]
    return {
        "rows": len(rows) + len(t.CLI_TABLE),
        "api_rows": len(rows),
        "cli_rows": len(t.CLI_TABLE),
        "classes": dict(classes.most_common()),
        "kinds": dict(kinds.most_common()),
        "areas": dict(areas.most_common()),
        "open": open_rows,
        "limit": t.LIMIT,
    }


def _area(code: str) -> str:
    for prefix, area in (
        ("studio(", "studio endpoints"),
        ("symbolic.", "courseware"),
        ("explain.", "courseware"),
        ("check(", "courseware"),
        ("kw.load", "save format"),
        ("kw.from_dict", "save format"),
        ("kw.basis", "basis functions"),
        ("kw.KnotVector", "knot vectors"),
        ("kv.", "knot vectors"),
        ("kw.BSpline.interpolate", "fitting"),
        ("kw.BSpline.fit", "fitting"),
        ("kw.BSpline.smooth", "fitting"),
        ("kw.Bezier.fit", "fitting"),
        ("fit.", "fitting"),
    ):
        if code.startswith(prefix):
            return area
    if code.startswith(("kw.BSpline(", "kw.Bezier(", "kw.NURBS", "kw.BSpline.")):
        return "constructors"
    return "curve methods"


def studio_attacks() -> dict[str, Any] | None:
    """The studio attack tests, by test function (pytest's collection, no run)."""
    proc = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", "tests/studio/test_attacks.py"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    ids = [line for line in proc.stdout.splitlines() if "::" in line]
    if not ids:
        return None
    by_test = Counter(line.split("::")[1].split("[")[0] for line in ids)
    return {"cases": len(ids), "tests": dict(by_test)}


def python_fuzz(examples: int | None) -> dict[str, Any]:
    """tests/test_fuzz_api.py's run: calls per entry point and findings."""
    if examples is not None:
        os.environ["FUZZ_EXAMPLES"] = str(examples)
    f = _module(ROOT / "tests" / "test_fuzz_api.py", "_fuzz_api")
    summary: dict[str, Any] = f.run_fuzz()
    summary["known"] = f.KNOWN
    return summary


def rust_fuzz(seconds: int, profile: str = "release") -> dict[str, Any] | None:
    """The core harness's JSON summary (crates/knotwork/examples/fuzz.rs), if it exists,
    built with the cargo ``profile`` (``dev-release`` where an LTO build is too slow)."""
    if not (ROOT / "crates" / "knotwork" / "examples" / "fuzz.rs").exists():
        return None
    cmd = ["cargo", "run", "--quiet", "--profile", profile, "-p", "knotwork"]
    cmd += ["--example", "fuzz", "--", "--seconds", str(seconds), "--seed", "1"]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=1800)
    text = proc.stdout
    if "{" not in text:
        return {"error": proc.stderr[-500:]}
    summary: dict[str, Any] = json.loads(text[text.index("{") : text.rindex("}") + 1])
    summary["profile"] = profile
    return summary


def kernel_report() -> dict[str, Any] | None:
    """scripts/kernel_report.py --json (paths forced, references, worst errors)."""
    script = ROOT / "scripts" / "kernel_report.py"
    if not script.exists():
        return None
    proc = subprocess.run(
        [sys.executable, str(script), "--json"], capture_output=True, text=True, timeout=1800
    )
    if proc.returncode != 0:
        return {"error": proc.stderr[-500:]}
    report: dict[str, Any] = json.loads(proc.stdout)
    return report


def growth(quick: bool) -> dict[str, Any] | None:
    """bench/growth.py --json: the fitted exponent of each linear operation."""
    script = ROOT / "bench" / "growth.py"
    if not script.exists():
        return None
    cmd = [sys.executable, str(script), "--json"]
    if quick:
        cmd += ["--sizes", "1e3,1e4,1e5"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=3600)
    if proc.returncode != 0:
        return {"error": proc.stderr[-500:]}
    report: dict[str, Any] = json.loads(proc.stdout)
    return report


# --------------------------------------------------------------------------------------
# The page
# --------------------------------------------------------------------------------------


def _missing(what: str, source: str) -> str:
    return f"_{what}: not in this checkout yet ({source}); rerun this script once it is._\n"


def promises_section() -> str:
    lines = ["## What knotwork promises, and how each promise is tested", ""]
    lines += ["| promise | what it means | how it is tested |", "|---|---|---|"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in PROMISES]
    return "\n".join(lines) + "\n"


def hostile_section(t: dict[str, Any]) -> str:
    """The deterministic part of the page (tests/test_hostile.py checks it is current)."""
    lines = [
        "## Bad inputs tried (tests/test_hostile.py)",
        "",
        f"{t['rows']} hostile calls: {t['api_rows']} through the Python API, the save "
        f"format, the courseware and the studio's endpoints, and {t['cli_rows']} on the "
        "command line. Each runs in a worker process with a time limit of "
        f"{t['limit']:g} s and must raise exactly its class, with `argument`, `rule` and "
        "`value` set and named in the message, leaving every curve and `out=` buffer as "
        "it was (a command: exit status 2, `knotwork: error: ...`, no traceback).",
        "",
        "| error class | rows |",
        "|---|---:|",
    ]
    lines += [f"| `{k}` | {v} |" for k, v in t["classes"].items()]
    lines += ["", "| where | rows |", "|---|---:|"]
    lines += [f"| {k} | {v} |" for k, v in t["areas"].items()]
    lines += ["", "What the row did before its fix (issue 10's lists):", ""]
    lines += ["| before | rows |", "|---|---:|"]
    lines += [f"| {k} | {v} |" for k, v in t["kinds"].items()]
    lines += [
        "",
        f"Open: {len(t['open'])} rows wait for a fix in another engineer's files "
        "(strict xfails: each fails the suite once it passes, so the mark goes with the bug).",
        "",
    ]
    if t["open"]:
        lines += ["| call | owner | before |", "|---|---|---|"]
        lines += [f"| `{c.replace('|', '/')}` | {o} | {k} |" for c, o, k in t["open"]]
    return "\n".join(lines) + "\n"


def studio_section(s: dict[str, Any] | None) -> str:
    if s is None:
        return "## The studio attacked\n\n" + _missing("attacks", "tests/studio/test_attacks.py")
    lines = [
        "## The studio attacked (tests/studio/test_attacks.py)",
        "",
        f"{s['cases']} attack cases, in these tests:",
        "",
        "| test | cases |",
        "|---|---:|",
    ]
    lines += [f"| `{k}` | {v} |" for k, v in s["tests"].items()]
    return "\n".join(lines) + "\n"


def fuzz_section(py: dict[str, Any] | None, rust: dict[str, Any] | None) -> str:
    lines = ["## Fuzzing", ""]
    if py is None:
        lines.append(_missing("Python fuzz", "tests/test_fuzz_api.py"))
    else:
        lines += [
            f"**Python API, hypothesis** (tests/test_fuzz_api.py, profile {py.get('profile')}, "
            f"{py.get('examples_per_entry')} examples per entry point): "
            f"{py.get('executions')} calls on {len(py.get('entry_points', {}))} entry points in "
            f"{py.get('seconds')} s, {len(py['findings'])} findings.",
            "",
        ]
        if py["findings"]:
            lines += ["| entry point | finding | owner | input |", "|---|---|---|---|"]
            for f in py["findings"]:
                name = f["entry"].split(" ")[0]
                owner = py.get("known", {}).get(name, ("new", ""))[0]
                what = f["kind"].split(":")[0]
                shown = f.get("input") or f["message"].split(": ", 1)[-1]  # (a hang's status)
                shown = " ".join(shown.split())[:160].replace("|", "/")
                lines.append(f"| `{name}` | {what} | {owner} | `{shown}` |")
            lines.append("")
    if rust is None:
        lines.append(_missing("Rust fuzz harness", "crates/knotwork/examples/fuzz.rs"))
    elif "error" in rust:
        lines.append(f"_Rust fuzz harness: it did not run: {rust['error']}_\n")
    else:
        lines += [
            f"**Core, Rust harness** (seed {rust.get('seed')}, cargo profile "
            f"{rust.get('profile', 'release')}): {rust.get('executions')} "
            f"calls in {rust.get('seconds')} s, {rust.get('findings')} findings.",
            "",
            "| entry point | calls | findings |",
            "|---|---:|---:|",
        ]
        for name, c in rust.get("entry_points", {}).items():
            lines.append(f"| `{name}` | {c['executions']} | {c['findings']} |")
        for f in rust.get("reproduce", [])[:20]:
            lines.append(f"\n- {f['entry']} ({f['kind']}): `{f['command']}`")
        lines.append("")
    return "\n".join(lines) + "\n"


def _unavailable(head: str, report: dict[str, Any] | None, what: str, source: str) -> str | None:
    """The section's text when its source is missing or failed, else None."""
    if report is None:
        return head + _missing(what, source)
    if "error" in report:
        return head + f"_{source.split()[0]} failed: {report['error']}_\n"
    return None


def kernels_section(k: dict[str, Any] | None) -> str:
    head = "## Kernel paths forced, references compared\n\n"
    gone = _unavailable(head, k, "kernel report", "scripts/kernel_report.py --json")
    if gone is not None or k is None:
        return gone or head
    return head + "```json\n" + json.dumps(k, indent=1)[:6000] + "\n```\n"


def growth_section(g: dict[str, Any] | None) -> str:
    head = "## Growth exponents (bench/growth.py)\n\n"
    gone = _unavailable(head, g, "growth benchmark", "bench/growth.py")
    if gone is not None or g is None:
        return gone or head
    ops = g["operations"]
    sizes = next(iter(ops.values()))["sizes"] if ops else []
    lines = [
        "`time ~ n^k` fitted on clamped cubics of n control points (1 is linear); "
        f"Python {g.get('python')} on {g.get('machine')}.",
        "",
        "| operation | " + " | ".join(f"n = {n:.0e}" for n in sizes) + " | k |",
        "|---|" + "---:|" * (len(sizes) + 1),
    ]
    for name, r in ops.items():
        k = r["exponent"]
        cells = " | ".join(f"{t:.3g} s" for t in r["seconds"])
        lines.append(f"| `{name}` | {cells} | {'-' if k is None else f'{k:.2f}'} |")
    return head + "\n".join(lines) + "\n"


def render(sections: list[str], flags: str = "") -> str:
    machine = f"{platform.machine()}, {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}"
    head = (
        "# Reliability\n\n"
        "Written by `scripts/reliability.py` (run it as `bash scripts/dev.sh python "
        "scripts/reliability.py`); do not edit by hand. The bad-input counts are checked "
        "to be current by tests/test_hostile.py; the fuzz, kernel and growth numbers are "
        f"those of the last run ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
        f"`{('scripts/reliability.py ' + flags).strip()}`, on {machine}).\n"
    )
    return head + "\n" + "\n".join(sections)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a short fuzz, growth to 1e5 only")
    ap.add_argument("--rust-seconds", type=int, default=60, help="the Rust fuzz's budget")
    ap.add_argument("--rust-profile", default="release", help="cargo profile of the fuzz")
    ap.add_argument("--out", default=str(DOC), help="where to write (default docs/...)")
    args = ap.parse_args(argv)
    sections = [
        promises_section(),
        hostile_section(hostile_table()),
        studio_section(studio_attacks()),
        fuzz_section(
            python_fuzz(20 if args.quick else None),
            rust_fuzz(10 if args.quick else args.rust_seconds, args.rust_profile),
        ),
        kernels_section(kernel_report()),
        growth_section(growth(args.quick)),
    ]
    flags = " ".join(argv if argv is not None else sys.argv[1:])
    Path(args.out).write_text(render(sections, flags))
    print(args.out)


if __name__ == "__main__":
    main()
