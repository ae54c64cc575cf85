"""The bad-input table (issue 10): hostile calls across the public API, the save format,
the courseware, the studio's endpoints and the command line.

Each row is a call written as text, run on fresh objects (``PRELUDE``), and the error it
must get: its class (exactly), its ``argument`` (which the message must also name), a
``rule`` (a stable name), and the offending value as the message shows it. After the
failure every curve and every ``out=`` buffer of the prelude is unchanged (pickled bytes
and array bytes compared).

Every row runs in a worker process with a time limit (``LIMIT`` seconds): a hang, a
crash of the interpreter (an abort, a segfault) or a Rust panic is a failure of that row,
not of the session. The worker is this file run as a script (``--worker``), so the table
is written once. The command line's rows run ``python -m knotwork.cli`` itself.

Rows whose fix belongs to another engineer's files are marked ``xfail(strict=True)`` with
the owner in the reason until the fix is on main (a strict xfail fails once it passes,
so the mark cannot outlive the bug).

``scripts/reliability.py`` reads ``TABLE`` and ``CLI_TABLE`` to write
``docs/reliability.md``'s table of bad inputs.
"""

# ruff: noqa: E501 (the table is one call per line)
from __future__ import annotations

import json
import os
import select
import subprocess
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

HERE = Path(__file__).resolve()
ROOT = HERE.parent.parent
#: Seconds a row may take (a refusal is immediate; the limit only catches hangs), and
#: the shorter limit of a row that waits for its fix (one that hangs still fails).
LIMIT = 5.0
LIMIT_OWNED = 2.0


@dataclass(frozen=True)
class Row:
    """One hostile call and what it must raise."""

    code: str  # an expression on the prelude's names
    error: str  # the exact class, e.g. "KnotError"
    argument: str | None  # e.argument; the message names it too
    shown: str | None = None  # how the message shows the offending value
    owner: str | None = None  # whose fix it waits for (xfail until then)
    kind: str = "wrong input"  # the list: panic, crash, hang, ...
    # An "answer" row's value: a condition on ``result`` that holds where the answer is
    # right, judged by an independent source (the references below, closed forms).
    expect: str | None = None

    @property
    def id(self) -> str:
        return self.code if len(self.code) <= 70 else self.code[:67] + "..."


PRELUDE = """
import io, os, pickle, tempfile
import numpy as np
import knotwork as kw
from knotwork import fit, io as kio
from knotwork.notes import symbolic, explain
from knotwork.notes.check import check
from fractions import Fraction
from decimal import Decimal
nan, inf = float("nan"), float("inf")
P5 = [[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0], [4.0, 1.0]]
K9 = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0]
c = kw.BSpline(K9, P5, 3)
b = kw.Bezier(P5)
n = kw.NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, 0.5 ** 0.5, 1])
closed = kw.BSpline.closed([[0, 0], [1, 0], [1, 1], [0, 1]], 3)
kv = kw.KnotVector(K9)
buf = np.full((3, 2), 7.0)
buf3 = np.full((4, 3, 2), 7.0)
X = np.linspace(0, 1, 12)
Y = np.column_stack([X, np.sin(3 * X)])
tmp = globals().get("tmp") or tempfile.mkdtemp()
def saved(text, mode="w", name="curve.json"):
    path = os.path.join(tmp, name)
    with open(path, mode) as f:
        f.write(text)
    return path
GOOD = '{"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0, 0], [1, 1]]'
def studio(path, body):
    from fastapi.testclient import TestClient
    from knotwork.studio.server import create_app
    with TestClient(create_app(allowed_hosts=["testserver"])) as client:
        r = client.post(path, json=body)
    if r.status_code >= 500:
        raise RuntimeError(f"studio answered {r.status_code}: {r.text[:200]}")
    data = r.json()
    if r.status_code == 422 and data["type"] != "ValidationError":
        raise getattr(kw, data["type"])(
            data["error"], argument=data["field"], rule=data["rule"], value=data["value"]
        )
    return r.status_code, data
def spec(**change):
    return {"control_points": P5, "degree": 3, **change}
"""

# The words for what each row did before its fix.
PANIC, CRASH, HANG, WRONG, REPAIR, UNTYPED = (
    "panic",
    "crash",
    "hang",
    "wrong result",
    "silent repair",
    "untyped error",
)

# fmt: off
TABLE: list[Row] = [
    # ---------------------------------------------------------------- constructors
    Row("kw.BSpline([0, 0, 1, 1], [[0, 0], [1, 1]], -1)", "DegreeError", "degree", "-1"),
    Row("kw.BSpline([0, 0, 1, 1], [[0, 0], [1, 1]], 2**64)", "DegreeError", "degree", None, kind=UNTYPED),
    Row("kw.BSpline([0, 0, 1, 1], [[0, 0], [1, 1]], 1.5)", "DegreeError", "degree", "1.5"),
    Row("kw.BSpline([0, 0, 1, 1], [[0, 0], [1, 1]], True)", "DegreeError", "degree", "True"),
    Row("kw.BSpline([0, 0, 1, 1], [[0, 0], [1, 1]], '1')", "DegreeError", "degree", "'1'"),
    Row("kw.BSpline([0, 0, nan, 1], [[0, 0], [1, 1]], 1)", "KnotError", "knots", "nan"),
    Row("kw.BSpline([0, 0, inf, 1], [[0, 0], [1, 1]], 1)", "KnotError", "knots", "inf"),
    Row("kw.BSpline([0, 1, 0.5, 1], [[0, 0], [1, 1]], 1)", "KnotError", "knots", "0.5"),
    Row("kw.BSpline([0, 0, 1], [[0, 0], [1, 1]], 1)", "KnotError", "knots", "3"),
    Row("kw.BSpline([0, 0, 0, 0, 1], [[0, 0], [1, 1]], 1)", "KnotError", "knots", None),
    Row("kw.BSpline([[0, 0, 1, 1]], [[0, 0], [1, 1]], 1)", "ShapeError", "knots", None),
    Row("kw.BSpline([0, 0, 1, 1], [[0, nan], [1, 1]], 1)", "ControlPointError", "control_points", "nan"),
    Row("kw.BSpline([0, 0, 1, 1], [[0, inf], [1, 1]], 1)", "ControlPointError", "control_points", "inf"),
    Row("kw.BSpline([0, 0, 1, 1], [], 1)", "ControlPointError", "control_points", None),
    Row("kw.BSpline([0, 0, 1, 1], [[0, 0], [1]], 1)", "ControlPointError", "control_points", None),
    Row("kw.BSpline([0, 0, 1, 1], [[[0, 0]], [[1, 1]]], 1)", "ShapeError", "control_points", None),
    Row("kw.BSpline([0, 0, 1, 1], [[0, 1j], [1, 1]], 1)", "ControlPointError", "control_points", "complex"),
    Row("kw.BSpline([0, 0, 1, 1], [['a', 0], [1, 1]], 1)", "ControlPointError", "control_points", None),
    Row("kw.BSpline([0, 0, 1, 1], [[0, 0], [1, 1]], 1, periodic='no')", "ParameterError", "periodic", "'no'", kind=REPAIR),
    Row("kw.BSpline([0, 0, 0, 1, 2, 2, 2], P5[:3], 3)", "DegreeError", "degree", "3"),
    Row("kw.BSpline.clamped(P5, 5)", "DegreeError", "degree", "5"),
    Row("kw.BSpline.clamped(P5, 3, domain=(1, 0))", "ParameterError", "domain", "(1, 0)"),
    Row("kw.BSpline.clamped(P5, 3, domain=(0, nan))", "ParameterError", "domain", "nan"),
    Row("kw.BSpline.unclamped(P5, -2)", "DegreeError", "degree", "-2"),
    Row("kw.BSpline.closed(P5[:2], 3)", "DegreeError", "degree", "3"),
    Row("kw.Bezier([])", "ControlPointError", "control_points", None),
    Row("kw.Bezier([[nan, 0], [1, 1]])", "ControlPointError", "control_points", "nan"),
    Row("kw.Bezier(np.zeros((10**6 + 1, 1)))(0.5)", "DegreeError", "control_points", None, kind=HANG),
    Row("kw.NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], 1, weights=[1, -1])", "WeightError", "weights", "-1"),
    Row("kw.NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], 1, weights=[1, 0])", "WeightError", "weights", "0"),
    Row("kw.NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], 1, weights=[1, nan])", "WeightError", "weights", "nan"),
    Row("kw.NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], 1, weights=[1, inf])", "WeightError", "weights", "inf"),
    Row("kw.NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], 1, weights=[1])", "WeightError", "weights", "got 1"),
    Row("kw.NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], 1, weights=[[1, 1]])", "WeightError", "weights", "(1, 2)"),
    Row("kw.NURBS.circle([0, 0], -1)", "ParameterError", "radius", "-1"),
    Row("kw.NURBS.circle([0, 0], nan)", "ParameterError", "radius", "nan"),
    Row("kw.NURBS.circle([0, nan], 1)", "ParameterError", "center", "nan"),
    Row("kw.NURBS.arc([0, 0], 1, 0, nan)", "ParameterError", "end", "nan"),
    Row("kw.NURBS.arc([0, 0], 1, 1, 1)", "ParameterError", "end", None),
    Row("kw.NURBS.ellipse([0, 0], [1, 0], -1)", "ParameterError", "minor_radius", "-1"),
    # ---------------------------------------------------------------- knot vectors
    Row("kw.KnotVector([0, nan, 1])", "KnotError", "knots", "nan"),
    Row("kw.KnotVector([1, 0])", "KnotError", "knots", "0"),
    Row("kw.KnotVector([])", "KnotError", "knots", None),
    Row("kw.KnotVector('0 1 2')", "KnotError", "knots", None),
    Row("kw.KnotVector.clamped(10**12, 3)", "ParameterError", "n_control", "1000000000000", kind=CRASH),
    Row("kw.KnotVector.unclamped(10**12, 3)", "ParameterError", "n_control", "1000000000000", kind=CRASH),
    Row("kw.KnotVector.closed(10**12, 3)", "ParameterError", "n_control", "1000000000000", kind=CRASH),
    Row("kw.KnotVector.clamped(2**64, 3)", "ParameterError", "n_control", "18446744073709551616", kind=UNTYPED),
    Row("kw.KnotVector.clamped(5, -1)", "DegreeError", "degree", "-1"),
    Row("kw.KnotVector.clamped(2, 3)", "DegreeError", "degree", "3"),
    Row("kv.span(nan, 3)", "ParameterError", "u", "nan"),
    Row("kv.span(5.0, 3)", "DomainError", "u", "5"),
    Row("kv.span(1.0, 9)", "DegreeError", "degree", "9"),
    Row("kv.multiplicity(nan)", "ParameterError", "u", "nan"),
    Row("kv.domain(-1)", "DegreeError", "degree", "-1"),
    Row("kv.n_basis(10**20)", "DegreeError", "degree", None),
    # ---------------------------------------------------------------- basis functions
    Row("kw.basis(K9, 3, nan)", "ParameterError", "u", "nan"),
    Row("kw.basis(K9, 3, 3.0)", "DomainError", "u", "3"),
    Row("kw.basis(K9, 3, [[0.5, 1j]])", "ParameterError", "u", "complex"),
    Row("kw.basis(K9, 9, 0.5)", "DegreeError", "degree", "9"),
    Row("kw.basis([0, nan, 1], 0, 0.5)", "KnotError", "knots", "nan"),
    Row("kw.basis_derivatives(K9, 3, 0.5, -1)", "ParameterError", "nu", "-1"),
    Row("kw.basis_derivatives(K9, 3, 0.5, 10**12)", "ParameterError", "nu", "1000000000000", kind=PANIC),
    Row("kw.basis_derivatives(K9, 3, 0.5, 2**64 - 1)", "ParameterError", "nu", None, kind=PANIC),
    Row("kw.basis_sparse(K9, 2**63, [0.5])", "DegreeError", "degree", None, kind=PANIC),
    Row("kw.basis_sparse([0, 0, 1, 1], 10**10, [0.5])", "DegreeError", "degree", "10000000000", kind=CRASH),
    Row("kw.basis_sparse(K9, 3, [0.5], nu=10**10)", "ParameterError", "nu", "10000000000", kind=CRASH),
    Row("kw.basis_sparse(K9, 3, [0.5, nan])", "ParameterError", "u", "nan"),
    Row("kw.basis_function(K9, 3, 7, 0.5)", "ParameterError", "index", "7"),
    Row("kw.basis_function(K9, 3, -1, 0.5)", "ParameterError", "index", "-1"),
    Row("kw.basis_triangle(K9, 3, nan)", "ParameterError", "u", "nan"),
    Row("kw.basis_triangle(K9, 3, 9.0)", "DomainError", "u", "9"),
    # ---------------------------------------------------------------- evaluation
    Row("c(nan)", "ParameterError", "u", "nan"),
    Row("c(inf)", "ParameterError", "u", "inf"),
    Row("c(2.5)", "DomainError", "u", "2.5"),
    Row("c(-1e-300)", "DomainError", "u", None),
    Row("c([0.5, nan])", "ParameterError", "u", "nan"),
    Row("c([[0.5, 1j]])", "ParameterError", "u", "complex"),
    Row("c(np.array(['0.5']))", "ParameterError", "u", None),
    Row("c(np.array([None], dtype=object))", "ParameterError", "u", None),
    Row("c(0.5, extrapolate='no')", "ParameterError", "extrapolate", "'no'", kind=REPAIR),
    Row("c(0.5, nu=-1)", "ParameterError", "nu", "-1"),
    Row("c(0.5, nu=1.5)", "ParameterError", "nu", "1.5"),
    Row("c(0.5, nu=10**9)", "answer", None, None, kind=HANG),
    Row("c(X[:3], out=buf[:2])", "ShapeError", "out", None),
    Row("c(X[:3], out=buf.astype(np.float32))", "ShapeError", "out", None),
    Row("c(X[:3], out=buf[:, :1])", "ShapeError", "out", None),
    Row("c(np.array([0.5, 3.0, 0.1]), out=buf)", "DomainError", "u", "3"),
    Row("c(np.array([0.5, nan, 0.1]), out=buf)", "ParameterError", "u", "nan"),
    Row("c(np.array([0.5, 0.1, 0.2]), out=np.zeros((3, 2))[::-1])", "ShapeError", "out", None),
    Row("c(1e16, extrapolate=True)", "answer", None, None, kind=WRONG),
    Row("c.derivatives(0.5, -1)", "ParameterError", "nu", "-1"),
    Row("c.derivatives(0.5, 10**12)", "ParameterError", "nu", "1000000000000", kind=PANIC),
    Row("c.derivatives(nan, 2)", "ParameterError", "u", "nan"),
    Row("c.derivatives(X[:3], 3, out=buf3[:3])", "ShapeError", "out", None),
    Row("c.derivatives(np.array([0.5, 9.0, 0.1]), 3, out=buf3[:, :3])", "DomainError", "u", "9"),
    Row("b(nan)", "ParameterError", "u", "nan"),
    Row("b(1.5)", "DomainError", "u", "1.5"),
    Row("b(X[:3], out=buf[:1])", "ShapeError", "out", None),
    Row("b(np.array([0.5, 2.0, 0.1]), out=buf)", "DomainError", "u", "2"),
    Row("b.de_casteljau(nan)", "ParameterError", "u", "nan"),
    Row("b.de_casteljau(2.0)", "DomainError", "u", "2"),
    Row("n(nan)", "ParameterError", "u", "nan"),
    Row("n(1.5)", "DomainError", "u", "1.5"),
    Row("n(np.array([0.5, 2.0, 0.1]), out=buf)", "DomainError", "u", "2"),
    Row("n.derivatives(0.5, -3)", "ParameterError", "nu", "-3"),
    Row("closed(nan)", "ParameterError", "u", "nan"),
    Row("c.de_boor(nan)", "ParameterError", "u", "nan"),
    Row("c.de_boor(3.0)", "DomainError", "u", "3"),
    # ---------------------------------------------------------------- editing
    Row("c.insert_knot(nan)", "ParameterError", "u", "nan"),
    Row("c.insert_knot(5.0)", "DomainError", "u", "5"),
    Row("c.insert_knot(1.0, -1)", "ParameterError", "times", "-1"),
    Row("c.insert_knot(1.0, 9)", "KnotError", "times", "9"),
    Row("c.insert_knot(1.0, 2**64 - 1)", "KnotError", "times", None, kind=HANG),
    Row("c.refine([0.5, nan])", "KnotError", "new_knots", "nan"),
    Row("c.refine([1.5, 0.5])", "KnotError", "new_knots", "0.5"),
    Row("c.refine([[0.5, 0.6]])", "ShapeError", "new_knots", None, kind=REPAIR),
    Row("c.refine([7.0])", "DomainError", "new_knots", "7"),
    Row("c.refine(np.broadcast_to(0.5, (10**12,)))", "KnotError", "new_knots", None, kind=CRASH),
    Row("c.elevate(-1)", "ParameterError", "times", "-1"),
    Row("c.elevate(1.5)", "ParameterError", "times", "1.5"),
    Row("c.elevate(10**9)", "DegreeError", "times", "1000000000", kind=HANG),
    Row("b.elevate(10**9)", "DegreeError", "times", "1000000000", kind=HANG),
    Row("n.elevate(10**5)", "DegreeError", "times", "100000", kind=HANG),
    Row("c.derivative(-1)", "ParameterError", "nu", "-1"),
    Row("c.derivative(10**12)", "answer", None, None, kind=HANG),
    Row("b.derivative(-2)", "ParameterError", "nu", "-2"),
    # The hodograph's n (p_1 - p_0) = (-2 MAX, 2 MAX) is beyond float64: no finite curve is the derivative (it had inf control points).
    Row("kw.Bezier([[1.7976931348623157e308, -1.7976931348623157e308], [-1.7976931348623157e308, 1.7976931348623157e308]]).derivative()", "ControlPointError", "control_points", "-inf", kind=WRONG),
    Row("c.split(nan)", "DomainError", "u", "nan"),
    Row("c.split(0.0)", "DomainError", "u", "0"),
    Row("b.split(nan)", "ParameterError", "u", "nan"),
    Row("c.subcurve(1.5, 0.5)", "DomainError", "(u0, u1)", "(1.5, 0.5)"),
    Row("c.subcurve(0.0, nan)", "DomainError", "(u0, u1)", "nan"),
    Row("c.reparametrize(1.0, 1.0)", "ParameterError", "domain", "(1, 1)"),
    Row("c.reparametrize(0.0, inf)", "ParameterError", "domain", "inf"),
    Row("c.transform([[1, 0, 0], [0, 1, 0]])", "ShapeError", "matrix", None),
    Row("c.transform([[nan, 0], [0, 1]])", "ParameterError", "matrix", "nan"),
    Row("c.transform([[1e308, 0], [0, 1e308]])", "ControlPointError", "matrix", None, kind=WRONG),
    Row("c.transform(np.eye(2), offset=[1, 2, 3])", "ShapeError", "offset", None),
    Row("c.remove_knot(1.0, tol=nan)", "ParameterError", "tol", "nan"),
    Row("c.remove_knot(nan)", "ParameterError", "u", "nan"),
    Row("c.reduce(tol=nan)", "ParameterError", "tol", "nan", kind=WRONG),
    Row("c.reduce(tol=-1)", "ParameterError", "tol", "-1"),
    Row("b.reduce(tol=nan)", "ParameterError", "tol", "nan", kind=WRONG),
    Row("c.simplify(nan)", "ParameterError", "tol", "nan"),
    Row("c.join(c, tol=nan)", "ParameterError", "tol", "nan", kind=WRONG),
    Row("c.join(c.transform(np.eye(2), offset=[9, 9]))", "ControlPointError", "other", "9.43"),
    Row("kw.BSpline.from_beziers([b, b], tol=nan)", "ParameterError", "tol", "nan", kind=WRONG),
    Row("kw.BSpline.from_beziers([])", "ControlPointError", "curves", None),
    # Reversed on its domain [0, 1], the knots 1e-300 and 2e-300 both round to 1: refused (the curve is the argument).
    Row("kw.NURBS([-1, 0, 1e-300, 2e-300, 1, 2], np.zeros((4, 2)), 1, weights=np.ones(4)).reversed()", "KnotError", "curve", "1e-300 and 2e-300", kind=PANIC),
    # ---------------------------------------------------------------- geometry
    Row("c.length(tol=nan)", "ParameterError", "tol", "nan"),
    Row("c.length(tol=-1)", "ParameterError", "tol", "-1"),
    # Below rounding, length reports the accuracy it reached (its docstring): an error estimate of at least an ulp of the length that covers the true error.
    Row("c.length(tol=1e-300, full_output=True)", "answer", None, None, kind=WRONG, expect="abs(result[0] - arc_length(c)) <= result[1] and result[1] >= 2**-53 * result[0]"),
    Row("c.length(0.0, nan)", "ParameterError", "u1", "nan"),
    Row("c.length(0.0, 9.0)", "DomainError", "u1", "9"),
    Row("c.flatten(nan)", "ParameterError", "tol", "nan"),
    Row("c.flatten(0)", "ParameterError", "tol", "0"),
    Row("c.flatten(1e-20)", "ParameterError", "tol", "1e-20", kind=HANG),
    Row("c.sample_equal_length(-1)", "ParameterError", "n", "-1"),
    Row("c.sample_equal_length(10**12)", "ParameterError", "n", "1000000000000", kind=CRASH),
    Row("c.sample_equal_length(2**64 - 1)", "ParameterError", "n", None, kind=PANIC),
    Row("c.param_at_length([nan])", "ParameterError", "s", "nan"),
    Row("c.param_at_length([1e9])", "DomainError", "s", None),
    Row("c.closest_point([[nan, 0]])", "ParameterError", "points", "nan"),
    Row("c.closest_point([[0, 0, 0]])", "ShapeError", "points", "(1, 3)"),
    Row("c.closest_point([[0, 0]], tol=-1)", "ParameterError", "tol", "-1"),
    Row("c.curvature(nan)", "ParameterError", "u", "nan"),
    Row("c.tangent(3.0)", "DomainError", "u", "3"),
    Row("c.span_hull(nan)", "ParameterError", "u", "nan"),
    Row("c.intersect_line([0, 0], [0, 0])", "ParameterError", "direction", None),
    Row("c.intersect_line([nan, 0], [1, 0])", "ParameterError", "point", "nan"),
    Row("c.intersect_plane([0, 0], [0, 0])", "ShapeError", "point", "(2,)"),
    Row("c.intersect(b, tol=nan)", "ParameterError", "tol", "nan"),
    Row("c.intersect(kw.Bezier([[0, 0, 0], [1, 1, 1]]))", "ShapeError", "other", None),
    # A curve on the line y = 1e300: its length is the total variation of x(u) (scipy's roots of x'), 1e300 times that of the unit curve.
    Row("kw.BSpline.clamped([[1e300 * (-1) ** i, 1e300] for i in range(8)], 3).length()", "answer", None, None, kind=HANG, expect="abs(result / (1e300 * total_variation([0] * 4 + [1, 2, 3, 4] + [5] * 4, [(-1) ** i for i in range(8)])) - 1) < 1e-12"),
    # ---------------------------------------------------------------- fuzz findings (tests/test_fuzz_api.py): an answer without NaN, or a CurveError
    Row("kw.BSpline.clamped([[0, 0], [1, 1]], 1)(1e300, extrapolate=True)", "answer", None, None, kind=WRONG),
    # Bernstein on [0, h], h = 1e-200: N^(k)(0) = k! C(3, k) / h^k (-1)^(k-j) C(k, j); the second derivatives 6 / h^2 overflow to inf with their signs.
    Row("kw.basis_derivatives([0, 0, 0, 0, 1e-200, 1e-200, 1e-200, 1e-200], 3, 0.0, 2)", "answer", None, None, kind=WRONG, expect="np.array_equal(result, [[1, 0, 0, 0], [-3 / 1e-200, 3 / 1e-200, 0, 0], [inf, -inf, inf, 0]])"),
    Row("kw.Bezier([[0.0, 0.0]]).closest_point([[0.0, 1e300]], tol=1.0)", "answer", None, None, kind=WRONG),
    Row("kw.BSpline([0.0, 1.0], [[0.0, 0.0, 0.0]], 0, periodic=True).simplify(1.0)", "answer", None, None, kind=HANG),
    Row("kw.BSpline(list(range(13)), [[0.5, -5e-324], [-3.15, 7.5e-119], [5e-324, 0.5], [4.96, -9.24], [-3.28, 2.31], [0.447, -1e300], [1.13, 6.9e-306], [1.1e-90, 6.71]], 4).sample_equal_length(10)", "answer", None, None, kind=HANG),
    # ---------------------------------------------------------------- fitting
    Row("kw.BSpline.interpolate([[0, 0]], 3)", "DegreeError", "points", "1"),
    Row("kw.BSpline.interpolate([[0, 0], [nan, 1], [2, 0], [3, 1]], 3)", "ParameterError", "points", "nan"),
    Row("kw.BSpline.interpolate(Y, 3, parametrization='bogus')", "ParameterError", "parametrization", "'bogus'"),
    Row("kw.BSpline.interpolate(Y, 3, closed='no')", "ParameterError", "closed", "'no'", kind=REPAIR),
    Row("kw.BSpline.interpolate(Y, -3)", "DegreeError", "degree", "-3"),
    Row("kw.BSpline.fit(Y, 2, 3)", "DegreeError", "degree", "2"),
    Row("kw.BSpline.fit(Y, 10**9, 3)", "ParameterError", "n_control", "1000000000"),
    Row("kw.BSpline.fit(Y, 2**64, 3)", "ParameterError", "n_control", None, kind=UNTYPED),
    Row("kw.BSpline.fit(Y, 6, 3, weights=[-1] * 12)", "WeightError", "weights", "-1"),
    Row("kw.BSpline.smooth(Y, 6, lam=-1)", "ParameterError", "lam", "-1"),
    Row("kw.BSpline.smooth(Y, 6, lam=nan)", "ParameterError", "lam", "nan"),
    Row("kw.BSpline.smooth(Y, n_control=10**9)", "ParameterError", "n_control", "1000000000", kind=CRASH),
    # Chord parameters 0 and ten times 1 (1e299 + k over 1e299 + 10 rounds to 1): the least squares ends are (1e299, 0) and the mean (0, 5.5), and the penalty's minimiser between them the line, its control points at the Greville abscissae 0, 1/6, 1/2, 5/6, 1.
    Row("kw.BSpline.smooth(np.column_stack([[1e299] + [0.0] * 10, np.arange(11.0)]), 5)", "answer", None, None, kind=PANIC, expect="np.allclose(result.control_points / [1e299, 1], [[1 - g, 5.5 * g] for g in (0, 1 / 6, 1 / 2, 5 / 6, 1)], rtol=0, atol=1e-12)"),
    Row("kw.BSpline.fit_tolerance(Y, nan)", "ParameterError", "tol", "nan"),
    Row("kw.BSpline.fit_tolerance(Y, -1.0)", "ParameterError", "tol", "-1"),
    Row("kw.Bezier.fit(Y, 40)", "DegreeError", "points", "40"),
    Row("fit.interpolate(Y, 3, knots='bogus')", "ParameterError", "knots", "'bogus'"),
    # ---------------------------------------------------------------- threads
    Row("kw.set_num_threads(-1)", "ParameterError", "n", "-1"),
    Row("kw.set_num_threads(10**12)", "ParameterError", "n", "1000000000000", kind=HANG),
    # ---------------------------------------------------------------- the save format
    Row("kw.loads('')", "FormatError", "text", None),
    Row("kw.loads('{')", "FormatError", "text", None),
    Row("kw.loads(GOOD)", "FormatError", "text", None),
    Row("kw.loads(GOOD + '}' + '}')", "FormatError", "text", None),
    Row("kw.loads('[' * 100000 + ']' * 100000)", "FormatError", "text", None, kind=UNTYPED),
    Row("kw.loads(GOOD + ', \"name\": ' + '[' * 5000 + ']' * 5000 + '}')", "FormatError", "text", None, kind=UNTYPED),
    Row("kw.loads(GOOD + ', \"degree\": 2}')", "FormatError", "text", "degree"),
    Row("kw.loads(b'{}')", "FormatError", "text", "bytes"),
    Row("kw.loads(None)", "FormatError", "text", "NoneType"),
    Row("kw.loads('[]')", "FormatError", "text", "list"),
    Row("kw.loads('{\"degree\": 1}')", "FormatError", "control_points", None),
    Row("kw.loads(GOOD[:-1] + ', [NaN, 1]]}')", "FormatError", "control_points", "nan"),
    Row("kw.loads(GOOD.replace('[0, 0, 1, 1]', '[0, 0, Infinity, 1]') + '}')", "FormatError", "knots", "inf"),
    Row("kw.loads(GOOD.replace('[[0, 0]', '[[1' + '0' * 400 + ', 0]') + '}')", "FormatError", "control_points", "bits"),
    Row("kw.loads(GOOD.replace('[[0, 0]', '[[1' + '0' * 5000) + '}')", "FormatError", "text", None, kind=UNTYPED),
    Row("kw.loads(GOOD.replace('[[0, 0]', '[[[[0]]]') + '}')", "FormatError", "control_points", None),
    Row("kw.loads(GOOD.replace('[[0, 0]', '[[true, 0]') + '}')", "FormatError", "control_points", "True"),
    Row("kw.loads(GOOD.replace('1,', '1.5,', 1) + '}')", "FormatError", "degree", "1.5"),
    Row("kw.loads(GOOD + ', \"colour\": 1}')", "FormatError", "colour", "colour"),
    Row("kw.loads(GOOD + ', \"version\": 2}')", "FormatError", "version", "2"),
    # ---------------------------------------------------------------- None
    Row("kw.loads(GOOD + ', \"format\": \"dxf\"}')", "FormatError", "format", "dxf"),
    Row("kw.loads(GOOD + ', \"kind\": \"torus\"}')", "FormatError", "kind", "torus"),
    Row("kw.loads(GOOD + ', \"periodic\": \"no\"}')", "FormatError", "periodic", "'no'"),
    # ---------------------------------------------------------------- the save format
    Row("kw.loads(GOOD + ', \"weights\": [1, 1]}')", "FormatError", "weights", None),
    # ---------------------------------------------------------------- None
    Row("kw.loads(GOOD + ', \"kind\": \"nurbs\", \"weights\": [1, -1]}')", "WeightError", "weights", "-1"),
    Row("kw.loads(GOOD + ', \"kind\": \"bezier\"}')", "FormatError", "degree", None),
    # ---------------------------------------------------------------- the save format
    Row("kw.loads(GOOD.replace('[0, 0, 1, 1]', '[0, 1, 0, 1]') + '}')", "KnotError", "knots", "0"),
    Row("kw.loads(GOOD.replace('\"degree\": 1', '\"degree\": 10000000000000000000000') + '}')", "DegreeError", "degree", None, kind=UNTYPED),
    Row("kw.load(saved(GOOD))", "FormatError", "text", "curve.json"),
    # ---------------------------------------------------------------- None
    Row("kw.load(saved(b'\\xff\\xfe{}', 'wb'))", "FormatError", "path", "0xff", kind=UNTYPED),
    # ---------------------------------------------------------------- the save format
    Row("kw.load(saved((GOOD + '}').encode('utf-16'), 'wb'))", "FormatError", "path", None, kind=UNTYPED),
    Row("kw.load(saved('[' * 100000, 'w'))", "FormatError", "text", None, kind=UNTYPED),
    Row("kw.load(tmp)", "IsADirectoryError", None, "tmp", kind=UNTYPED),
    Row("kw.load(os.path.join(tmp, 'missing.json'))", "FileNotFoundError", None, "missing.json"),
    Row("kw.from_dict([])", "FormatError", "text", "list"),
    Row("kw.from_dict({'control_points': [[0, 0]], 'kind': 'bezier', 'knots': [0, 1]})", "FormatError", "knots", "knots"),
    # ---------------------------------------------------------------- the courseware
    Row("symbolic.uniform_matrix(10**6)", "DegreeError", "degree", "1000000", kind=HANG),
    Row("symbolic.uniform_matrix(-1)", "DegreeError", "degree", "-1"),
    Row("symbolic.bezier_matrix(2000)", "DegreeError", "degree", "2000", kind=HANG),
    Row("symbolic.bezier_pieces(10**6)", "DegreeError", "degree", "1000000", kind=HANG),
    Row("symbolic.knot_vector('clamped', 10**7, 3)", "KnotError", "knots", "10000004", kind=HANG),
    Row("symbolic.knot_vector('open', 5, 3)", "KnotError", "kind", "open"),
    Row("symbolic.basis_pieces([0, 0.1, 1], 1)", "KnotError", "knots[1]", "0.1"),
    Row("symbolic.basis_pieces(['1e-999999999', 1], 0)", "KnotError", "knots[0]", "1e-999999999", kind=HANG),
    Row("symbolic.basis_pieces([Decimal('1e-99999999'), 1], 0)", "KnotError", "knots[0]", "e-99999999", kind=HANG),
    Row("symbolic.basis_pieces(range(10**12), 3)", "KnotError", "knots", "1000000000000", kind=HANG),
    Row("symbolic.curve_pieces(list(range(60)), 20)", "KnotError", "knots", None, kind=HANG),
    Row("symbolic.curve_pieces([0] * 13 + ['1e-300'] + ['1e300'] * 13, 12).to_text()", "KnotError", "knots", "1e-300", kind=UNTYPED),
    Row("symbolic.check_knots([0, 1, 0.5], 1)", "KnotError", "knots", None),
    Row("symbolic.check_knots([0, nan, 1], 1)", "KnotError", "knots[1]", "nan"),
    Row("symbolic.check_knots([0, 0, 0, 1], 1)", "KnotError", "knots", None),
    Row("symbolic.check_knots([Fraction(1, 10**5000), 1], 0)", "KnotError", "knots", None, kind=UNTYPED),
    Row("explain.knots('clamped', 10**7, 3)", "KnotError", "knots", "10000004", kind=HANG),
    Row("explain.knots('clamped', 5, 3, notation='k')", "CurveError", "notation", "'k'"),
    Row("explain.de_casteljau([[0, 0]] * 10**6, 0.5)", "ControlPointError", "points", None, kind=HANG),
    Row("explain.de_casteljau([[0, 0], [1, 1]], 2)", "DomainError", "u", "2"),
    Row("explain.basis([0, 0, 1, 1], 1, notation='x')", "CurveError", "notation", "'x'"),
    Row("check(c, position_rtol=nan)", "ParameterError", "position_rtol", "nan", kind=WRONG),
    Row("check(c, position_rtol=-1)", "ParameterError", "position_rtol", "-1", kind=WRONG),
    Row("check(c, derivative_rtol=inf)", "ParameterError", "derivative_rtol", "inf"),
    Row("check(c, basis_atol='0')", "ParameterError", "basis_atol", "'0'"),
    Row("check(c, samples_per_span='5')", "ParameterError", "samples_per_span", "'5'", kind=REPAIR),
    Row("check(c, samples_per_span=2.7)", "ParameterError", "samples_per_span", "2.7", kind=REPAIR),
    Row("check(c, samples_per_span=10**12)", "ParameterError", "samples_per_span", "1000000000000", kind=HANG),
    # ---------------------------------------------------------------- the studio
    Row("studio('/api/curve', spec(degree=9))", "DegreeError", "degree", "9"),
    Row("studio('/api/curve', spec(knot_type='custom', knots=[0, 1]))", "KnotError", "knots", None),
    Row("studio('/api/curve', spec(knot_type='custom', knots=[0, 0, 0, 0, 1, 0.5, 2, 2, 2]))", "KnotError", "knots", "0.5"),
    Row("studio('/api/curve', spec(knot_type='custom'))", "KnotError", "knots", None),
    Row("studio('/api/curve', spec(selected=5))", "ControlPointError", "selected", "5"),
    Row("studio('/api/curve', spec(weights=[1, 1, -1, 1, 1]))", "WeightError", "weights", "-1"),
    Row("studio('/api/curve', spec(weights=[1, 1]))", "WeightError", "weights", "got 2"),
    Row("studio('/api/curve', {'kind': 'bezier', 'control_points': [[0, 0]] * 70})", "DegreeError", "degree", "70"),
    # Coordinates near 1.7e308 (a 500 in the issue) now evaluate, finitely and exactly to
    # the kernels' bound (tests/test_kernels.py::test_coordinates_near_the_largest_floats),
    # so the studio answers 200 with the curve: no row here.
    # Knots 1e-200 apart (a 500 in the issue) now evaluate too (test_kernels.py::
    # test_knots_1e200_apart): the studio answers 200 with the curve.
    Row("studio('/api/symbolic', spec(control_points=[[i, i % 2] for i in range(14)], degree=12, knot_type='custom', knots=[0] * 13 + [1e-300] + [1e300] * 13))", "KnotError", "knots", "1e-300", kind=UNTYPED),
    Row("studio('/api/load', {'text': GOOD + ', \"name\": ' + '[' * 5000 + ']' * 5000 + '}'})", "FormatError", "text", None, kind=UNTYPED),
    Row("studio('/api/load', {'text': GOOD + ', \"degree\": 3}'})", "FormatError", "text", "degree"),
    Row("studio('/api/load', {'text': 'not json'})", "FormatError", "text", None),
    Row("studio('/api/save', spec(weights=[0] * 5))", "WeightError", "weights", "0"),
    Row("studio('/api/edit', {'op': 'elevate', 'curve': spec(degree=5)})", "DegreeError", "degree", "5"),
    Row("studio('/api/edit', {'op': 'insert_knot', 'curve': spec(selected=9)})", "ControlPointError", "selected", "9"),
]
# fmt: on

# ``knotwork`` on the command line: (arguments, the text the error must show, owner, kind);
# a row whose text starts with CLI_ANSWER must succeed and print the rest.
CLI_ANSWER = "answer: "
CLI_TABLE: list[tuple[tuple[str, ...], str, str | None, str]] = [
    (("eval", "{good}", "--u", "nan"), "nan", None, "wrong input"),
    (("eval", "{good}", "--u", "5"), "5", None, "wrong input"),
    (("eval", "{good}", "--u", "0.5", "--derivative", "-1"), "-1", None, "wrong input"),
    # Past the degree every derivative is zero: the answer, printed (see CLI_ANSWER).
    (
        ("eval", "{good}", "--u", "0.5", "--derivative", "1000000000000"),
        CLI_ANSWER + "0.0 0.0",
        None,
        HANG,
    ),
    (("eval", "{missing}", "--u", "0.5"), "missing.json", None, "wrong input"),
    (("eval", "{binary}", "--u", "0.5"), "binary.json", None, UNTYPED),
    (("eval", "{deep}", "--u", "0.5"), "deep.json", None, UNTYPED),
    (("eval", "{folder}", "--u", "0.5"), "{folder}", None, UNTYPED),
    (("info", "{bad}"), "knots", None, "wrong input"),
    (
        ("explain", "knots", "--kind", "clamped", "--points", "10000000", "--degree", "3"),
        "10000004",
        None,
        HANG,
    ),
    (
        ("explain", "knots", "--kind", "open", "--points", "5", "--degree", "3"),
        "open",
        None,
        "wrong input",
    ),
    (("explain", "basis", "--degree", "1", "--knots", "0", "nan", "1"), "nan", None, "wrong input"),
    (("explain", "basis", "--degree", "60", "--points", "900"), "knots", None, HANG),
    (("explain", "de-casteljau", "--points", "0,0 1,x", "--u", "0.5"), "'x'", None, "wrong input"),
    (("explain", "de-casteljau", "--points", "0,0 1,1", "--u", "2"), "2", None, "wrong input"),
]


def _marks(owner: str | None) -> list[Any]:
    if owner is None:
        return []
    return [pytest.mark.xfail(strict=True, reason=f"its fix is {owner}'s (issue 10)")]


# --------------------------------------------------------------------------------------
# The worker: runs one row on fresh objects, reports what happened as JSON
# --------------------------------------------------------------------------------------


def _snapshot(names: dict[str, Any]) -> dict[str, bytes]:
    import pickle

    import numpy as np

    out = {}
    for key, value in names.items():
        if isinstance(value, np.ndarray):
            out[key] = value.tobytes() + str(value.shape).encode()
        elif type(value).__module__.startswith("knotwork"):
            try:
                out[key] = pickle.dumps(value)
            except Exception:  # a module or a function: nothing to compare
                continue
    return out


def arc_length(curve: Any) -> float:
    """The arc length by scipy's adaptive quadrature of ``|C'|`` on each knot span."""
    import numpy as np
    from scipy.integrate import quad
    from scipy.interpolate import BSpline

    knots = np.asarray(curve.knots, dtype=float)
    speed = BSpline(knots, np.asarray(curve.control_points), curve.degree).derivative()
    ends = np.unique(knots[curve.degree : len(knots) - curve.degree])
    pieces = [
        quad(lambda u: float(np.linalg.norm(speed(u))), a, b, epsabs=1e-16, epsrel=1e-16)[0]
        for a, b in zip(ends[:-1], ends[1:])
    ]
    return float(sum(pieces))


def total_variation(knots: list[float], values: list[float], degree: int = 3) -> float:
    """``integral |x'(u)| du`` of a scalar spline: the sum of ``|x|``'s changes between the
    roots of ``x'`` (scipy's ``PPoly.roots``)."""
    import numpy as np
    from scipy.interpolate import BSpline, PPoly

    x = BSpline(np.asarray(knots, dtype=float), np.asarray(values, dtype=float), degree)
    a, b = knots[degree], knots[len(knots) - degree - 1]
    roots = PPoly.from_spline(x.derivative()).roots(extrapolate=False)
    stops = np.unique(np.concatenate([[a, b], roots[(roots > a) & (roots < b)]]))
    return float(np.abs(np.diff(x(stops))).sum())


def _run_one(code: str, tmp: str, expect: str | None = None) -> dict[str, Any]:
    names: dict[str, Any] = {"tmp": tmp}
    exec(PRELUDE, names)
    before = _snapshot(names)
    try:
        result = eval(code, names)
    except BaseException as exc:  # what a user's program would see
        after = _snapshot(names)
        mro = [cls.__name__ for cls in type(exc).__mro__]
        value = getattr(exc, "value", None)
        return {
            "outcome": "raised",
            "type": type(exc).__name__,
            "mro": mro,
            "argument": getattr(exc, "argument", None),
            "rule": getattr(exc, "rule", None),
            "value": repr(value)[:200],
            "message": str(exc)[:2000],
            "unchanged": before == after,
        }
    unchanged = before == _snapshot(names)
    expected: bool | str = True
    if expect is not None:
        refs = {"arc_length": arc_length, "total_variation": total_variation}
        try:
            expected = bool(eval(expect, {**names, **refs, "result": result}))
        except Exception as exc:  # an answer of the wrong shape: reported, as False
            expected = False
            code = f"{code} -> {exc!r}"
    return {
        "outcome": "returned",
        "nan": _has_nan(result),
        "unchanged": unchanged,
        "expected": expected,
        "code": code,
    }


def _has_nan(value: Any) -> bool:
    """Whether an answer holds a NaN: an array, a float, a tuple of them, a curve."""
    import numpy as np

    if isinstance(value, (tuple, list)):
        return any(_has_nan(v) for v in value)
    if hasattr(value, "control_points"):
        return _has_nan(value.control_points)
    try:
        return bool(np.isnan(np.asarray(value, dtype=np.float64)).any())
    except (TypeError, ValueError):
        return False


def _worker() -> None:
    import tempfile

    folder = tempfile.TemporaryDirectory()
    _run_one("studio('/api/curve', spec())", folder.name)  # imports all, before the clock
    sys.stdout.write("ready\n")
    sys.stdout.flush()
    for line in sys.stdin:
        code, expect = json.loads(line)
        result = _run_one(code, folder.name, expect)
        sys.stdout.write(json.dumps(result) + "\n")
        sys.stdout.flush()


class _Worker:
    """One worker process; a row that overruns ``LIMIT`` (or kills it) gets a new one."""

    def __init__(self) -> None:
        self.proc: subprocess.Popen[str] | None = None

    def _start(self) -> subprocess.Popen[str]:
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
        proc = subprocess.Popen(
            [sys.executable, str(HERE), "--worker"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        assert proc.stdout is not None
        assert proc.stdout.readline() == "ready\n", proc.communicate()[1][-2000:]
        return proc

    def run(self, code: str, limit: float = LIMIT, expect: str | None = None) -> dict[str, Any]:
        if self.proc is None or self.proc.poll() is not None:
            self.proc = self._start()
        proc = self.proc
        assert proc.stdin is not None and proc.stdout is not None
        proc.stdin.write(json.dumps([code, expect]) + "\n")
        proc.stdin.flush()
        ready, _, _ = select.select([proc.stdout], [], [], limit)
        if not ready:
            self.close()
            return {"outcome": "hang", "limit": limit}
        line = proc.stdout.readline()
        if not line:  # the interpreter died: an abort, a segfault, an out-of-memory kill
            _, stderr = proc.communicate()
            self.proc = None
            return {"outcome": "crash", "status": proc.returncode, "stderr": stderr[-2000:]}
        result: dict[str, Any] = json.loads(line)
        return result

    def close(self) -> None:
        if self.proc is not None:
            self.proc.kill()
            self.proc.communicate()  # waits, and closes its pipes
            self.proc = None


@pytest.fixture(scope="module")
def worker() -> Any:
    w = _Worker()
    yield w
    w.close()


# --------------------------------------------------------------------------------------
# The tests
# --------------------------------------------------------------------------------------


def test_the_table_is_large_and_distinct() -> None:
    codes = [row.code for row in TABLE] + [" ".join(args) for args, *_ in CLI_TABLE]
    assert len(codes) == len(set(codes)), [c for c, k in Counter(codes).items() if k > 1]
    assert len(codes) >= 150
    # every public function and class of knotwork is in it
    import knotwork as kw

    public = {n for n in kw.__all__ if not n.endswith("Error") and n[0].islower()}
    public |= {"BSpline", "Bezier", "NURBS", "KnotVector"}
    untried = {n for n in public if not any(n in row.code for row in TABLE)}
    assert untried <= {"get_num_threads", "to_dict", "dumps", "save"}, untried


@pytest.mark.parametrize("row", [pytest.param(r, id=r.id, marks=_marks(r.owner)) for r in TABLE])
def test_hostile_call(worker: _Worker, row: Row) -> None:
    result = worker.run(row.code, LIMIT_OWNED if row.owner else LIMIT, row.expect)
    if row.error == "answer":  # a fuzz finding: a NaN-free answer, or a CurveError
        if row.expect is not None:
            assert result["outcome"] == "returned", result
        if result["outcome"] == "returned":
            assert not result["nan"], result
            assert result["expected"], (row.expect, result)
            return
    assert result["outcome"] == "raised", result
    assert result["type"] == row.error, result
    if row.error not in ("IsADirectoryError", "FileNotFoundError"):
        assert "CurveError" in result["mro"] and "ValueError" in result["mro"], result
        assert isinstance(result["rule"], str) and result["rule"], result
    message = result["message"]
    if row.argument is not None:
        assert result["argument"] == row.argument, result
        # (loads and from_dict take one argument, the text: their messages say what in it)
        if row.argument != "text":
            assert row.argument.split("[")[0] in message, result
    if row.shown is not None:
        assert row.shown.lower() in message.lower(), result
    assert result["unchanged"], "the failed call changed an object or an out= buffer"


def test_check_takes_a_nurbs() -> None:
    """The issue's untyped error: ``check(NURBS)`` raised TypeError; it should measure."""
    import knotwork as kw
    from knotwork.notes.check import check

    curve = kw.NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, 0.5**0.5, 1])
    assert check(curve).passed


@pytest.fixture(scope="module")
def files(tmp_path_factory: Any) -> dict[str, str]:
    folder = tmp_path_factory.mktemp("cli")
    good = folder / "good.json"
    good.write_text('{"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0, 0], [1, 1]]}')
    bad = folder / "bad.json"
    bad.write_text('{"degree": 1, "knots": [0, 1, 0, 1], "control_points": [[0, 0], [1, 1]]}')
    binary = folder / "binary.json"
    binary.write_bytes(b"\xff\xfe\x00{")
    deep = folder / "deep.json"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    return {
        "good": str(good),
        "bad": str(bad),
        "binary": str(binary),
        "deep": str(deep),
        "missing": str(folder / "missing.json"),
        "folder": str(folder),
    }


@pytest.mark.parametrize(
    ("args", "shown", "owner"),
    [
        pytest.param(args, shown, owner, id=" ".join(args), marks=_marks(owner))
        for args, shown, owner, _ in CLI_TABLE
    ],
)
def test_hostile_command_line(
    files: dict[str, str], args: tuple[str, ...], shown: str, owner: str | None
) -> None:
    argv = [a.format(**files) for a in args]
    answer = shown.removeprefix(CLI_ANSWER) if shown.startswith(CLI_ANSWER) else None
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "knotwork.cli", *argv],
            capture_output=True,
            text=True,
            timeout=LIMIT + (0 if owner else 10),  # (the interpreter's start included)
            env=env,
        )
    except subprocess.TimeoutExpired:
        pytest.fail("no answer in time")
    if answer is not None:
        assert (proc.returncode, proc.stdout.strip()) == (0, answer), proc.stderr[-2000:]
        return
    assert proc.returncode == 2, (proc.returncode, proc.stderr[-2000:])
    assert proc.stderr.startswith("knotwork: error: ") or "error:" in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert shown.format(**files).lower() in proc.stderr.lower(), proc.stderr


def test_reliability_page_shows_this_table() -> None:
    """docs/reliability.md is current in its deterministic part: this table's counts
    (rerun ``bash scripts/dev.sh python scripts/reliability.py`` after changing it)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "_reliability", ROOT / "scripts" / "reliability.py"
    )
    assert spec is not None and spec.loader is not None
    reliability = importlib.util.module_from_spec(spec)
    sys.modules["_reliability"] = reliability
    spec.loader.exec_module(reliability)
    page = (ROOT / "docs" / "reliability.md").read_text()
    assert reliability.hostile_section(reliability.hostile_table()) in page
    assert reliability.promises_section() in page


if __name__ == "__main__" and sys.argv[1:] == ["--worker"]:
    _worker()
