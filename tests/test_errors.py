"""Invalid input through the public API: the exception class and a message that names
the argument, the rule and the values (DESIGN.md, "Conventions"; issue 2, "The Python
package").

Each case asserts the class (a subclass of ``knotwork.CurveError`` and of ``ValueError``)
and matches the whole message with a regex, so that a message which loses its values or
its rule fails here. The expected numbers come from the rule itself, e.g. the notes'
degree 3 exercise on five points needs ``n + k + 1 = 9`` knots (SEED-NOTES.md, errata:
the notes print eight).
"""

from __future__ import annotations

import re
from typing import Any, Callable

import numpy as np
import pytest

import knotwork as kw
import knotwork.fit as kw_fit
from knotwork import (
    ControlPointError,
    CurveError,
    DegreeError,
    DomainError,
    FormatError,
    KnotError,
    ParameterError,
    ShapeError,
)

NAN, INF = float("nan"), float("inf")

# The notes' degree 3 exercise on five points, with the corrected nine knots (errata).
P5 = [[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0], [4.0, 1.0]]
K9 = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0]
CURVE = kw.BSpline(K9, P5, 3)
BEZ = kw.Bezier(P5)
KV = kw.KnotVector(K9)
# The notes' closed periodic cubic on the unit square: knots -3 .. 7, points wrapped.
CLOSED = kw.BSpline.closed([[0, 0], [1, 0], [1, 1], [0, 1]], 3)
# A minimal valid B-spline in the save format.
GOOD = '"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0], [1]]'

# The tail of an out-of-domain message from a call that takes ``extrapolate``: it names
# the way out (a call without one says nothing of it).
EXTRAP = r" \(pass extrapolate=True to evaluate outside\)"


def _u_outside(value: str, start: str, end: str) -> str:
    return rf"^u must lie in the domain \[{start}, {end}\], got u = {value}{EXTRAP}$"


def _u_outside_only(value: str, start: str, end: str) -> str:
    """The message of a call that has no ``extrapolate``."""
    return rf"^u must lie in the domain \[{start}, {end}\], got u = {value}$"


def _knot_count(n: int, p: int, got: int, completed: str = "") -> str:
    # n_control + degree + 1 knots; the notes' n + k + 1 with n + 1 points and k = p + 1.
    # ``completed``: the vector suggested where one end is one knot short of clamped.
    fits = (
        rf"; with both ends repeated degree \+ 1 = {p + 1} times \(clamped\) they would "
        rf"fit: {re.escape(completed)}"
        if completed
        else ""
    )
    return (
        rf"^knots must number n_control \+ degree \+ 1 = {n} \+ {p} \+ 1 = {n + p + 1} "
        rf"\(in the notes' notation n \+ k \+ 1 with n \+ 1 = {n} control points and order "
        rf"k = degree \+ 1 = {p + 1}\), got {got}{fits}$"
    )


# Equation (1.3) of the notes for 5 control points of degree 3: the completed vector.
_EQ_1_3_5_3 = "[0, 0, 0, 0, 1, 2, 2, 2, 2]"


def _mult(limit: int, value: str, index: int, times: int) -> str:
    return (
        rf"^knots may repeat at most degree \+ 1 = {limit} times: knot {value} "
        rf"\(knots\[{index}\]\) appears {times} times$"
    )


def _nonneg(argument: str, got: str) -> str:
    return rf"^{argument} must be a non-negative integer, got {got}$"


# fmt: off
CASES = [
    # --- knots: non-finite, decreasing, too few distinct values, wrong type or rank ---
    pytest.param(lambda: kw.KnotVector([0, NAN, 1]), KnotError,
                 r"^knots must be finite: knots\[1\] = NaN$", id="knots-nan"),
    pytest.param(lambda: kw.KnotVector([0, 1, INF]), KnotError,
                 r"^knots must be finite: knots\[2\] = inf$", id="knots-inf"),
    pytest.param(lambda: kw.BSpline([-INF, 0, 1, 1], [[0], [1]], 1), KnotError,
                 r"^knots must be finite: knots\[0\] = -inf$", id="bspline-knots-neg-inf"),
    # The message of DESIGN.md, word for word.
    pytest.param(lambda: kw.KnotVector([0, 0.1, 0.2, 0.5, 0.3]), KnotError,
                 r"^knots must be non-decreasing: knots\[4\] = 0\.3 < knots\[3\] = 0\.5$",
                 id="knots-decreasing"),
    pytest.param(lambda: kw.BSpline([0, 0, 2, 1, 3, 3], [[0]] * 4, 1), KnotError,
                 r"^knots must be non-decreasing: knots\[3\] = 1 < knots\[2\] = 2$",
                 id="bspline-knots-decreasing"),
    pytest.param(lambda: kw.KnotVector([1, 1, 1]), KnotError,
                 r"^knots must hold at least two distinct values, got 3 knot\(s\) all equal$",
                 id="knots-all-equal"),
    pytest.param(lambda: kw.KnotVector([]), KnotError,
                 r"^knots must hold at least two distinct values, got no knots$",
                 id="knots-empty"),
    pytest.param(lambda: kw.KnotVector([[0, 1], [2, 3]]), ShapeError,
                 r"^knots must be one-dimensional, got an array of shape \(2, 2\)$",
                 id="knots-2d"),
    pytest.param(lambda: kw.KnotVector(["a", "b"]), KnotError,
                 r"^knots must hold real numbers, got dtype <U1$", id="knots-strings"),
    pytest.param(lambda: kw.KnotVector([0, 1j]), KnotError,
                 r"^knots must hold real numbers, got dtype complex128$", id="knots-complex"),
    # --- knot count: the notes' 8-knot erratum needs 9 = n + k + 1 ---
    pytest.param(lambda: kw.BSpline([0, 0, 0, 0, 1, 2, 2, 2], P5, 3), KnotError,
                 _knot_count(5, 3, 8, _EQ_1_3_5_3), id="knot-count-notes-erratum-8"),
    pytest.param(lambda: kw.BSpline([0, 0, 0, 0, 1, 2, 3, 3, 3, 3], P5, 3), KnotError,
                 _knot_count(5, 3, 10), id="knot-count-too-many"),
    # --- degree ---
    pytest.param(lambda: kw.BSpline(K9, P5, -1), DegreeError, _nonneg("degree", "-1"),
                 id="degree-negative"),
    pytest.param(lambda: kw.BSpline(K9, P5, 3.0), DegreeError, _nonneg("degree", r"3\.0"),
                 id="degree-float"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], [[0], [1]], True), DegreeError,
                 _nonneg("degree", "True"), id="degree-bool"),
    pytest.param(lambda: kw.BSpline(K9, P5, "3"), DegreeError, _nonneg("degree", "'3'"),
                 id="degree-string"),
    pytest.param(lambda: kw.BSpline(K9, P5, None), DegreeError, _nonneg("degree", "None"),
                 id="degree-none"),
    pytest.param(lambda: kw.BSpline([0, 0, 0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], 4),
                 DegreeError, r"^degree 4 needs at least 5 control points, got 3$",
                 id="degree-too-high"),
    pytest.param(lambda: kw.BSpline([0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], 3),
                 DegreeError, r"^degree 3 needs at least 4 control points, got 3$",
                 id="degree-equals-n-points"),
    pytest.param(lambda: kw.BSpline.clamped([[0, 0], [1, 1], [2, 0]], 4), DegreeError,
                 r"^degree 4 needs at least 5 control points, got 3$", id="clamped-degree-high"),
    pytest.param(lambda: kw.BSpline.unclamped(P5, 5), DegreeError,
                 r"^degree 5 needs at least 6 control points, got 5$",
                 id="unclamped-degree-high"),
    pytest.param(lambda: kw.BSpline.closed([[0, 0], [1, 1]], 3), DegreeError,
                 r"^degree 3 needs at least 4 control points, got 2$", id="closed-degree-high"),
    pytest.param(lambda: kw.BSpline.closed(P5, -2), DegreeError, _nonneg("degree", "-2"),
                 id="closed-degree-negative"),
    pytest.param(lambda: kw.KnotVector.clamped(3, 4), DegreeError,
                 r"^degree 4 needs at least 5 control points, got 3$",
                 id="knotvector-clamped-degree-high"),
    pytest.param(lambda: kw.KnotVector.clamped(4, False), DegreeError, _nonneg("degree", "False"),
                 id="knotvector-clamped-degree-bool"),
    pytest.param(lambda: kw.KnotVector.clamped(-3, 1), ParameterError,
                 _nonneg("n_control", "-3"), id="knotvector-clamped-n-negative"),
    pytest.param(lambda: kw.KnotVector.clamped(4.5, 1), ParameterError,
                 _nonneg("n_control", r"4\.5"), id="knotvector-clamped-n-float"),
    pytest.param(lambda: kw.basis([0, 0, 1, 1], 3, 0.5), DegreeError,
                 r"^degree 3 needs at least degree \+ 2 = 5 knots, got 4$",
                 id="basis-degree-too-high"),
    pytest.param(lambda: kw.basis(K9, -1, 0.5), DegreeError, _nonneg("degree", "-1"),
                 id="basis-degree-negative"),
    pytest.param(lambda: kw.basis(K9, 2.5, 0.5), DegreeError, _nonneg("degree", r"2\.5"),
                 id="basis-degree-float"),
    pytest.param(lambda: kw.basis_triangle(K9, True, 0.5), DegreeError,
                 _nonneg("degree", "True"), id="triangle-degree-bool"),
    pytest.param(lambda: KV.span(0.5, 9), DegreeError,
                 r"^degree 9 needs at least degree \+ 2 = 11 knots, got 9$",
                 id="span-degree-too-high"),
    # --- multiplicity > degree + 1 at the start, inside, at the end ---
    pytest.param(lambda: kw.BSpline([0, 0, 0, 0, 0, 1, 2, 2, 2, 2], [[0, 0]] * 6, 3), KnotError,
                 _mult(4, "0", 0, 5), id="multiplicity-start"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1, 1, 2, 2], [[0, 0]] * 5, 1), KnotError,
                 _mult(2, "1", 2, 3), id="multiplicity-interior"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 2, 2, 2], [[0, 0]] * 4, 1), KnotError,
                 _mult(2, "2", 3, 3), id="multiplicity-end"),
    # --- empty domain [knots[p], knots[n]] ---
    pytest.param(lambda: kw.BSpline([0, 1, 2, 2, 3, 4], [[0, 0]] * 3, 2), KnotError,
                 r"^knots must give a non-empty domain \[knots\[2\], knots\[3\]\], got \[2, 2\]$",
                 id="empty-domain-knots"),
    pytest.param(lambda: kw.BSpline.clamped(P5, 3, domain=(1, 1)), ParameterError,
                 r"^domain must be \(start, end\) with finite start < end, got \(1, 1\)$",
                 id="domain-empty"),
    pytest.param(lambda: kw.BSpline.unclamped(P5, 3, domain=(1, 0)), ParameterError,
                 r"^domain must be \(start, end\) with finite start < end, got \(1, 0\)$",
                 id="domain-reversed"),
    pytest.param(lambda: kw.BSpline.clamped(P5, 3, domain=(0, NAN)), ParameterError,
                 r"^domain must be \(start, end\) with finite start < end, got \(0, NaN\)$",
                 id="domain-nan"),
    pytest.param(lambda: kw.KnotVector.clamped(5, 3, domain=(-INF, 1)), ParameterError,
                 r"^domain must be \(start, end\) with finite start < end, got \(-inf, 1\)$",
                 id="domain-inf"),
    pytest.param(lambda: kw.KnotVector.unclamped(4, 3, domain=(0, 1, 2)), ShapeError,
                 r"^domain must be a pair \(start, end\), got \(0, 1, 2\)$", id="domain-triple"),
    # --- control points: empty, zero dimension, ragged, rank, dtype, non-finite ---
    pytest.param(lambda: kw.BSpline([0, 1], [], 0), ControlPointError,
                 r"^control_points must hold at least one point, got none$",
                 id="points-empty-list"),
    pytest.param(lambda: kw.BSpline([0, 1], np.zeros((0, 2)), 0), ControlPointError,
                 r"^control_points must hold at least one point, got none$",
                 id="points-empty-array"),
    pytest.param(lambda: kw.Bezier([]), ControlPointError,
                 r"^control_points must hold at least one point, got none$", id="bezier-empty"),
    pytest.param(lambda: kw.BSpline.closed([], 1), ControlPointError,
                 r"^control_points must hold at least one point, got none$", id="closed-empty"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], np.zeros((2, 0)), 1), ControlPointError,
                 r"^control_points must have at least one coordinate per point, got dimension 0$",
                 id="points-dimension-0"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], [[0, 0], [1]], 1), ControlPointError,
                 r"^control_points must be a rectangular array of numbers: rows have different "
                 r"lengths$", id="points-ragged"),
    pytest.param(lambda: kw.Bezier([[0, 0], [1], [2, 2]]), ControlPointError,
                 r"^control_points must be a rectangular array of numbers: rows have different "
                 r"lengths$", id="bezier-ragged"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], np.zeros((2, 2, 2)), 1), ShapeError,
                 r"^control_points must be \(n_points, dim\) or \(n_points,\), got an array of "
                 r"shape \(2, 2, 2\)$", id="points-3d"),
    pytest.param(lambda: kw.Bezier(np.zeros((3, 1, 2))), ShapeError,
                 r"^control_points must be \(n_points, dim\) or \(n_points,\), got an array of "
                 r"shape \(3, 1, 2\)$", id="bezier-points-3d"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], 5.0, 1), ShapeError,
                 r"^control_points must be \(n_points, dim\) or \(n_points,\), got an array of "
                 r"shape \(\)$", id="points-0d"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], [[0, 1j], [1, 1]], 1), ControlPointError,
                 r"^control_points must hold real numbers, got dtype complex128$",
                 id="points-complex"),
    pytest.param(lambda: kw.Bezier([["a", "b"], ["c", "d"]]), ControlPointError,
                 r"^control_points must hold real numbers, got dtype <U1$", id="points-strings"),
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], [[True], [False]], 1), ControlPointError,
                 r"^control_points must hold real numbers, got dtype bool$", id="points-bool"),
    # Flat (row-major) index: [[0, 0], [1, nan]] has its NaN at index 3.
    pytest.param(lambda: kw.BSpline([0, 0, 1, 1], [[0, 0], [1, NAN]], 1), ControlPointError,
                 r"^control_points must be finite: control_points\[3\] = NaN$", id="points-nan"),
    pytest.param(lambda: kw.BSpline.clamped([[0, 0], [-INF, 1]], 1), ControlPointError,
                 r"^control_points must be finite: control_points\[2\] = -inf$",
                 id="points-neg-inf"),
    pytest.param(lambda: kw.Bezier([0, 1, INF]), ControlPointError,
                 r"^control_points must be finite: control_points\[2\] = inf$",
                 id="bezier-points-inf"),
    pytest.param(lambda: kw.BSpline.closed([[0, 0], [NAN, 1], [1, 1]], 1), ControlPointError,
                 r"^control_points must be finite: control_points\[2\] = NaN$",
                 id="closed-points-nan"),
    # --- closed curves that do not wrap ---
    # Period n - p = 4 points for 7 points of degree 3: point 0 must equal point 4.
    pytest.param(lambda: kw.BSpline(CLOSED.knots, [*CLOSED.control_points[:-1], [5, 5]], 3,
                                    periodic=True), KnotError,
                 r"^control_points of a closed curve must wrap: control point 2 must equal "
                 r"control point 6 "
                 r"\(period 4 points for degree 3\), got \[0\.0, 1\.0\] and \[5\.0, 5\.0\]$",
                 id="periodic-points-do-not-wrap"),
    pytest.param(lambda: kw.BSpline(CLOSED.knots + np.r_[0, 0, 0, 0, 0.5, [0] * 6],
                                    CLOSED.control_points, 3, periodic=True), KnotError,
                 r"^knots of a closed curve must wrap: knots\[4\] - knots\[0\] must equal the "
                 r"period "
                 r"knots\[7\] - knots\[3\] = 4, got 4\.5$", id="periodic-knots-do-not-wrap"),
    # --- u: outside the domain on both sides, non-finite, wrong type or rank ---
    pytest.param(lambda: CURVE(-0.5), DomainError, _u_outside(r"-0\.5", "0", "2"),
                 id="u-below-domain"),
    pytest.param(lambda: CURVE([0.5, 2.5]), DomainError, _u_outside(r"2\.5", "0", "2"),
                 id="u-above-domain"),
    pytest.param(lambda: BEZ(1.5), DomainError, _u_outside(r"1\.5", "0", "1"),
                 id="bezier-u-above"),
    pytest.param(lambda: BEZ(-1e-9), DomainError, _u_outside(r"-0\.000000001", "0", "1"),
                 id="bezier-u-just-below"),
    pytest.param(lambda: CURVE.derivatives(-1, 1), DomainError, _u_outside("-1", "0", "2"),
                 id="derivatives-u-below"),
    pytest.param(lambda: CURVE.de_boor(3), DomainError, _u_outside_only("3", "0", "2"),
                 id="de-boor-u-above"),
    pytest.param(lambda: kw.basis(K9, 3, -1), DomainError, _u_outside_only("-1", "0", "2"),
                 id="basis-u-below"),
    pytest.param(lambda: kw.basis_derivatives(K9, 3, [0, 3], 1), DomainError,
                 _u_outside_only("3", "0", "2"), id="basis-derivatives-u-above"),
    pytest.param(lambda: kw.basis_sparse(K9, 3, [0.5, 5]), DomainError,
                 _u_outside_only("5", "0", "2"), id="basis-sparse-u-above"),
    pytest.param(lambda: kw.basis_function(K9, 3, 0, 7), DomainError,
                 _u_outside_only("7", "0", "2"), id="basis-function-u-above"),
    pytest.param(lambda: kw.basis_triangle(K9, 3, -0.25), DomainError,
                 _u_outside_only(r"-0\.25", "0", "2"), id="triangle-u-below"),
    pytest.param(lambda: KV.span(2.5, 3), DomainError, _u_outside_only(r"2\.5", "0", "2"),
                 id="span-u-above"),
    pytest.param(lambda: CURVE.tangent(2.5), DomainError, _u_outside_only(r"2\.5", "0", "2"),
                 id="tangent-u-above"),
    pytest.param(lambda: kw.NURBS.from_bspline(CURVE)(2.5), DomainError,
                 _u_outside(r"2\.5", "0", "2"), id="nurbs-u-above"),
    pytest.param(lambda: CURVE(NAN), ParameterError, r"^u must be finite: u\[0\] = NaN$",
                 id="u-nan"),
    pytest.param(lambda: CURVE([0.5, INF]), ParameterError, r"^u must be finite: u\[1\] = inf$",
                 id="u-inf-in-array"),
    pytest.param(lambda: CURVE(NAN, extrapolate=True), ParameterError,
                 r"^u must be finite: u\[0\] = NaN$", id="u-nan-extrapolate"),
    pytest.param(lambda: CLOSED(-INF), ParameterError, r"^u must be finite: u\[0\] = -inf$",
                 id="closed-u-inf"),
    pytest.param(lambda: kw.basis(K9, 3, [0.5, NAN]), ParameterError,
                 r"^u must be finite: u\[1\] = NaN$", id="basis-u-nan"),
    pytest.param(lambda: KV.span(NAN, 3), ParameterError, r"^u must be finite: u\[0\] = NaN$",
                 id="span-u-nan"),
    pytest.param(lambda: CURVE("a"), ParameterError, r"^u must hold real numbers, got dtype <U1$",
                 id="u-string"),
    pytest.param(lambda: CURVE.de_boor([0.5, 1]), ShapeError,
                 r"^u must be a scalar, got an array of shape \(2,\)$", id="de-boor-u-array"),
    pytest.param(lambda: kw.basis_triangle(K9, 3, [[1.0]]), ShapeError,
                 r"^u must be a scalar, got an array of shape \(1, 1\)$", id="triangle-u-2d"),
    pytest.param(lambda: BEZ.split([0.5]), ShapeError,
                 r"^u must be a scalar, got an array of shape \(1,\)$", id="split-u-array"),
    # --- Bezier split and de Casteljau ---
    pytest.param(lambda: BEZ.split(1.5), DomainError, _u_outside_only(r"1\.5", "0", "1"),
                 id="split-above-1"),
    pytest.param(lambda: BEZ.split(-0.5), DomainError, _u_outside_only(r"-0\.5", "0", "1"),
                 id="split-below-0"),
    pytest.param(lambda: BEZ.split(NAN), ParameterError, r"^u must be finite: u\[0\] = NaN$",
                 id="split-nan"),
    pytest.param(lambda: BEZ.de_casteljau(NAN), ParameterError,
                 r"^u must be finite: u\[0\] = NaN$", id="de-casteljau-nan"),
    # --- orders and indices ---
    pytest.param(lambda: CURVE.derivatives(0.5, -1), ParameterError, _nonneg("nu", "-1"),
                 id="derivatives-order-negative"),
    pytest.param(lambda: CURVE.derivatives(0.5, 1.0), ParameterError, _nonneg("nu", r"1\.0"),
                 id="derivatives-order-float"),
    pytest.param(lambda: CURVE.derivative(True), ParameterError, _nonneg("nu", "True"),
                 id="derivative-order-bool"),
    pytest.param(lambda: BEZ.derivative(-1), ParameterError, _nonneg("nu", "-1"),
                 id="bezier-derivative-order-negative"),
    pytest.param(lambda: CURVE(0.5, -1), ParameterError, _nonneg("nu", "-1"), id="nu-negative"),
    pytest.param(lambda: CURVE(0.5, 1.5), ParameterError, _nonneg("nu", r"1\.5"),
                 id="nu-float"),
    pytest.param(lambda: BEZ(0.5, True), ParameterError, _nonneg("nu", "True"),
                 id="bezier-nu-bool"),
    pytest.param(lambda: kw.NURBS.circle([0, 0], 1)(0.5, -2), ParameterError,
                 _nonneg("nu", "-2"), id="nurbs-nu-negative"),
    pytest.param(lambda: CURVE(2.5, 1), DomainError, _u_outside(r"2\.5", "0", "2"),
                 id="nu-outside"),
    # --- out: the result's shape, float64, C-contiguous and writeable ---
    pytest.param(lambda: CURVE([0.5, 1], out=np.empty((3, 2))), ShapeError,
                 r"^out must have shape \(2, 2\), got \(3, 2\)$", id="out-shape"),
    pytest.param(lambda: CURVE([0.5, 1], out=np.empty((2, 2), np.float32)), ShapeError,
                 r"^out must be a float64 numpy array, got ndarray$", id="out-dtype"),
    pytest.param(lambda: CURVE([0.5, 1], out=[[0, 0], [0, 0]]), ShapeError,
                 r"^out must be a float64 numpy array, got list$", id="out-list"),
    pytest.param(lambda: CURVE([0.5, 1], out=np.empty((2, 2), order="F")), ShapeError,
                 r"^out must be C-contiguous and writeable$", id="out-fortran"),
    pytest.param(lambda: BEZ([0.5, 1], 1, out=np.empty(2)), ShapeError,
                 r"^out must have shape \(2, 2\), got \(2,\)$", id="bezier-out-shape"),
    pytest.param(lambda: CURVE.derivatives([0.5, 1], 2, out=np.empty((2, 2, 2))), ShapeError,
                 r"^out must have shape \(3, 2, 2\), got \(2, 2, 2\)$",
                 id="derivatives-out-shape"),
    pytest.param(lambda: kw.NURBS.circle([0, 0], 1)([0.5, 1], 1, out=np.empty((2, 3))),
                 ShapeError, r"^out must have shape \(2, 2\), got \(2, 3\)$",
                 id="nurbs-out-shape"),
    # --- fitting: counts ---
    pytest.param(lambda: kw.BSpline.fit(P5, n_control=8, degree=3), ParameterError,
                 r"^n_control must not exceed the number of points for a least-squares fit: "
                 r"n_control = 8 > 5 points$", id="fit-too-many-controls"),
    pytest.param(lambda: kw.BSpline.interpolate(P5, 2, end_derivatives=([[0, 1], [1, 0]], None)),
                 ParameterError,
                 r"^end_derivatives may number at most degree - 1 = 1 per end with automatic "
                 r"knots, got 2 at the start and 0 at the end \(pass knots to prescribe up to "
                 r"degree\)$", id="interpolate-too-many-end-derivatives"),
    pytest.param(lambda: kw.basis_derivatives(K9, 3, 0.5, 1.5), ParameterError,
                 _nonneg("nu", r"1\.5"), id="basis-derivatives-order-float"),
    pytest.param(lambda: kw.basis_sparse(K9, 3, 0.5, nu=-2), ParameterError,
                 _nonneg("nu", "-2"), id="basis-sparse-order-negative"),
    # Five cubic basis functions on nine knots: indices 0 .. 4.
    pytest.param(lambda: kw.basis_function(K9, 3, 5, 0.5), ParameterError,
                 r"^index must lie in 0 \.\. 4, got 5$", id="basis-index-too-high"),
    pytest.param(lambda: kw.basis_function(K9, 3, -1, 0.5), ParameterError,
                 _nonneg("index", "-1"), id="basis-index-negative"),
    # --- the JSON save format ---
    pytest.param(lambda: kw.loads("{not json"), FormatError,
                 r"^not valid JSON: Expecting property name enclosed in double quotes: line 1 "
                 r"column 2 \(char 1\)$", id="json-invalid"),
    pytest.param(lambda: kw.loads("{" + GOOD + ', "colour": "red"}'), FormatError,
                 r"^unknown field\(s\) \['colour'\]; allowed: \['control_points', 'degree', "
                 r"'format', 'kind', 'knots', 'name', 'periodic', 'version', 'weights'\]$",
                 id="json-unknown-field"),
    pytest.param(lambda: kw.loads('{"degree": 1, "control_points": [[0], [1]]}'), FormatError,
                 r"^knots is required for a B-spline$", id="json-missing-knots"),
    pytest.param(lambda: kw.loads('{"knots": [0, 0, 1, 1], "control_points": [[0], [1]]}'),
                 FormatError, r"^degree is required for a B-spline$", id="json-missing-degree"),
    pytest.param(lambda: kw.loads('{"degree": 1, "knots": [0, 0, 1, 1]}'), FormatError,
                 r"^control_points is required$", id="json-missing-control-points"),
    pytest.param(lambda: kw.loads('{"degree": 1, "knots": [0, 0, 1, 1], '
                                  '"control_points": [[0], [NaN]]}'), FormatError,
                 r"^control_points must be finite, got nan$", id="json-nan-point"),
    pytest.param(lambda: kw.loads('{"degree": 1, "knots": [0, 0, 1, Infinity], '
                                  '"control_points": [[0], [1]]}'), FormatError,
                 r"^knots must be finite, got inf$", id="json-infinity-knot"),
    pytest.param(lambda: kw.loads('{"degree": true, "knots": [0, 0, 1, 1], '
                                  '"control_points": [[0], [1]]}'), FormatError,
                 r"^degree must be an integer, got True$", id="json-bool-degree"),
    pytest.param(lambda: kw.loads('{"degree": "1", "knots": [0, 0, 1, 1], '
                                  '"control_points": [[0], [1]]}'), FormatError,
                 r"^degree must be an integer, got '1'$", id="json-string-degree"),
    pytest.param(lambda: kw.loads('{"kind": "bezier", "knots": [0, 0, 1, 1], '
                                  '"control_points": [[0], [1]]}'), FormatError,
                 r"^a Bezier curve takes no \['knots'\]: its knots are implied$",
                 id="json-bezier-with-knots"),
    pytest.param(lambda: kw.loads('{"kind": "spline", "control_points": [[0], [1]]}'),
                 FormatError, r"^kind must be 'bspline', 'bezier' or 'nurbs', got 'spline'$",
                 id="json-unknown-kind"),
    pytest.param(lambda: kw.loads('{"kind": "nurbs", "degree": 1, "knots": [0, 0, 1, 1], '
                                  '"control_points": [[0], [1]]}'),
                 FormatError, r"^weights is required for a NURBS curve$",
                 id="json-nurbs-without-weights"),
    pytest.param(lambda: kw.loads('{"degree": 1, "knots": [0, 0, 1, 1], '
                                  '"control_points": [[0], [1]], "weights": [1, 1]}'),
                 FormatError, r"^weights belong to kind 'nurbs', not to a B-spline$",
                 id="json-bspline-with-weights"),
    pytest.param(lambda: kw.loads("[1, 2]"), FormatError,
                 r"^a curve must be a JSON object, got list$", id="json-not-an-object"),
    pytest.param(lambda: kw.loads('{"version": 2, ' + GOOD + "}"), FormatError,
                 r"^version must be 1, got 2$", id="json-version-2"),
    pytest.param(lambda: kw.loads('{"format": "svg", ' + GOOD + "}"), FormatError,
                 r"^format must be 'knotwork', got 'svg'$", id="json-wrong-format"),
    pytest.param(lambda: kw.loads('{"degree": 1, "knots": [0, 0, 1, 1], '
                                  '"control_points": [["a"], [1]]}'), FormatError,
                 r"^control_points must hold numbers, got 'a'$", id="json-string-point"),
    pytest.param(lambda: kw.loads("{" + GOOD + ', "periodic": "yes"}'), FormatError,
                 r"^periodic must be true or false, got 'yes'$", id="json-periodic-string"),
    pytest.param(lambda: kw.from_dict({"degree": 1, "knots": "0011", "control_points": [0, 1]}),
                 FormatError, r"^knots must be a list of numbers$", id="dict-knots-string"),
    pytest.param(lambda: kw.from_dict(None), FormatError,
                 r"^a curve must be a JSON object, got NoneType$", id="dict-none"),
    # The notes' erratum in a file: the core's rule, not a format error.
    pytest.param(lambda: kw.from_dict({"degree": 3, "knots": [0, 0, 0, 0, 1, 2, 2, 2],
                                       "control_points": P5}), KnotError,
                 _knot_count(5, 3, 8, _EQ_1_3_5_3), id="dict-notes-erratum-8-knots"),
    pytest.param(lambda: kw.from_dict({"degree": -1, "knots": [0, 0, 1, 1],
                                       "control_points": [0, 1]}), DegreeError,
                 _nonneg("degree", "-1"), id="dict-degree-negative"),
]
# fmt: on

# Sample parameters on and between the knots of CURVE, with its values before any call.
U = np.linspace(0.0, 2.0, 9)
BEFORE = {
    "curve": CURVE(U).copy(),
    "curve_points": CURVE.control_points.copy(),
    "curve_knots": CURVE.knots.copy(),
    "bezier": BEZ(U / 2).copy(),
    "closed": CLOSED(U).copy(),
    "kv": KV.values.copy(),
}


def _assert_unchanged() -> None:
    """The shared objects evaluate and look exactly as before (bitwise)."""
    np.testing.assert_array_equal(CURVE(U), BEFORE["curve"])
    np.testing.assert_array_equal(CURVE.control_points, BEFORE["curve_points"])
    np.testing.assert_array_equal(CURVE.knots, BEFORE["curve_knots"])
    np.testing.assert_array_equal(BEZ(U / 2), BEFORE["bezier"])
    np.testing.assert_array_equal(CLOSED(U), BEFORE["closed"])
    np.testing.assert_array_equal(KV.values, BEFORE["kv"])


def test_there_are_at_least_40_distinct_cases() -> None:
    ids = [case.id for case in CASES]
    assert len(ids) == len(set(ids))
    assert len(ids) >= 40


@pytest.mark.parametrize(("call", "error", "message"), CASES)
def test_bad_input_raises_its_class_with_a_clear_message(
    call: Callable[[], Any], error: type[CurveError], message: str
) -> None:
    with pytest.raises(error) as info:
        call()
    # The exact class, not just a subclass of it (DomainError is a ParameterError).
    assert type(info.value) is error
    assert isinstance(info.value, CurveError)
    assert isinstance(info.value, ValueError)
    text = str(info.value)
    assert re.search(message, text), f"{text!r} does not match {message!r}"
    assert "panic" not in text.lower()
    # The message's argument and rule are also data on the exception (the studio marks
    # the field at fault from them alone).
    if error is not FormatError:  # a file's fields are not arguments
        assert isinstance(info.value.argument, str), "no .argument"
        assert info.value.argument in text
        assert isinstance(info.value.rule, str) and info.value.rule, "no .rule"
    # A failed call leaves the objects it was called on as they were.
    _assert_unchanged()


def test_error_classes_form_one_hierarchy() -> None:
    for cls in (
        ControlPointError,
        DegreeError,
        DomainError,
        FormatError,
        KnotError,
        ParameterError,
        ShapeError,
        kw.WeightError,
    ):
        assert issubclass(cls, CurveError)
        assert issubclass(cls, ValueError)
    # Out of the domain is a kind of bad parameter.
    assert issubclass(DomainError, ParameterError)


def test_a_failed_call_leaves_the_curve_as_it_was() -> None:
    curve = kw.BSpline.clamped(P5, 3)
    before = curve(U).copy()
    derivs = curve.derivatives(U, 3).copy()
    for bad in (-1.0, 2.5, NAN, INF):
        with pytest.raises(ParameterError):
            curve(bad)
        with pytest.raises(ParameterError):
            curve.derivatives([0.5, bad], 2)
        with pytest.raises(ParameterError):
            curve.de_boor(bad)
    with pytest.raises(ParameterError):
        curve.derivatives(0.5, -1)
    np.testing.assert_array_equal(curve(U), before)
    np.testing.assert_array_equal(curve.derivatives(U, 3), derivs)
    assert curve == kw.BSpline.clamped(P5, 3)


def test_a_failed_bezier_call_leaves_the_curve_as_it_was() -> None:
    curve = kw.Bezier(P5)
    u = np.linspace(0, 1, 11)
    before = curve(u).copy()
    for bad in (-0.5, 1.5, NAN):
        with pytest.raises(ParameterError):
            curve.split(bad)
        with pytest.raises(ParameterError):
            curve(bad)
    np.testing.assert_array_equal(curve(u), before)
    np.testing.assert_array_equal(curve.control_points, np.array(P5))


@pytest.mark.parametrize(
    "call",
    [
        pytest.param(lambda c, b, o: c([0.5, 2.5], out=o), id="bspline"),
        pytest.param(lambda c, b, o: c([0.5, NAN], 1, out=o), id="bspline-nu"),
        pytest.param(lambda c, b, o: b([0.5, 1.5], out=o), id="bezier"),
        pytest.param(lambda c, b, o: b([0.5, 1.5], 2, out=o), id="bezier-nu"),
        pytest.param(lambda c, b, o: c.derivatives([0.5, 3.0], 0, out=o[None]), id="derivatives"),
    ],
)
def test_a_failed_call_leaves_out_as_it_was(call: Callable[..., Any]) -> None:
    # The parameters are checked before anything is written.
    out = np.full((2, 2), 7.0)
    with pytest.raises(ParameterError):
        call(CURVE, BEZ, out)
    np.testing.assert_array_equal(out, 7.0)


def test_a_rejected_input_array_is_not_modified() -> None:
    # Validation rejects, never repairs: the caller's unsorted knots stay unsorted.
    knots = np.array([0.0, 0.0, 0.5, 0.3, 1.0, 1.0])
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, NAN]])
    with pytest.raises(KnotError):
        kw.BSpline(knots, [*points[:3].tolist(), [3.0, 1.0]], 1)
    np.testing.assert_array_equal(knots, [0.0, 0.0, 0.5, 0.3, 1.0, 1.0])
    with pytest.raises(ControlPointError, match=r"control_points\[7\] = NaN"):
        kw.BSpline([0, 0, 1, 2, 3, 3], points, 1)
    assert np.isnan(points[3, 1])


def test_load_names_the_file(tmp_path: Any) -> None:
    path = tmp_path / "erratum.json"
    path.write_text('{"degree": 3, "knots": [0, 0, 0, 0, 1, 2, 2, 2], "control_points": '
                    "[[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]]}")  # fmt: skip
    with pytest.raises(KnotError) as info:
        kw.load(path)
    text = str(info.value)
    assert text.startswith(f"{path}: ")
    assert re.search(_knot_count(5, 3, 8, _EQ_1_3_5_3)[1:], text)
    bad = tmp_path / "bad.json"
    bad.write_text('{"degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0], [1]], "x": 1}')
    with pytest.raises(FormatError, match=rf"^{re.escape(str(bad))}: unknown field\(s\) \['x'\]"):
        kw.load(bad)


def test_load_missing_file_is_an_os_error(tmp_path: Any) -> None:
    with pytest.raises(FileNotFoundError):
        kw.load(tmp_path / "missing.json")


@pytest.mark.parametrize("u", [2.0, -1.0], ids=["above-1", "below-0"])
def test_de_casteljau_outside_0_1_is_a_domain_error(u: float) -> None:
    value = f"{u:g}".replace(".", r"\.")
    with pytest.raises(DomainError, match=_u_outside(value, "0", "1")):
        BEZ.de_casteljau(u)


@pytest.mark.parametrize("u", [NAN, INF], ids=["nan", "inf"])
def test_multiplicity_of_non_finite_u_is_a_parameter_error(u: float) -> None:
    with pytest.raises(ParameterError, match=r"^u must be finite"):
        KV.multiplicity(u)


# --- Issue 10: bad input that reached Rust panics, aborts, hangs or untyped errors ---
# Each case names the defect it pins. The limits are the core's stated ones
# (knotwork._core.MAX_VALUES, MAX_DEGREE): a request above them fails at once.
MAXV, MAXD, USIZE = kw._core.MAX_VALUES, kw._core.MAX_DEGREE, 2**64 - 1
NURBS5 = kw.NURBS.from_bspline(CURVE)
DATA = np.column_stack([np.linspace(0, 1, 20), np.sin(np.linspace(0, 3, 20))])


def _too_large(argument: str, value: int, what: str, needed: int | None, limit: int) -> str:
    would = f"more than {USIZE}" if needed is None else str(needed)
    return (
        rf"^{argument} = {value} is too large: {what} would be {would}, above the limit of "
        rf"{limit}$"
    )


def _times(value: int, degree: int) -> str:
    return _too_large("times", value, "the degree", degree + value, MAXD)


def _at_most(argument: str, limit: int, value: int) -> str:
    return rf"^{argument} must be at most {limit}, got {value}$"


def _flag(argument: str) -> str:
    return rf"^{argument} must be True or False, got 'no'$"


# extrapolate also takes "periodic" (scipy's periodic extrapolation).
_EXTRAPOLATE = r"^extrapolate must be False, True or 'periodic', got 'no'$"


# (call, class, .argument, .rule, .value, message)
# fmt: off
DEFECTS = [
    # Rust panics ("PyObject pointer is null", "index out of bounds", "capacity overflow").
    pytest.param(lambda: kw.basis_derivatives(K9, 3, 0.5, 10**12), ParameterError, "nu",
                 "size_limit", 10**12,
                 _too_large("nu", 10**12, "the number of values", (10**12 + 1) * 5, MAXV),
                 id="panic-basis-derivatives-order-1e12"),
    pytest.param(lambda: CURVE.derivatives(0.5, 10**12), ParameterError, "nu", "size_limit",
                 10**12,
                 _too_large("nu", 10**12, "the number of values", (10**12 + 1) * 2, MAXV),
                 id="panic-derivatives-order-1e12"),
    pytest.param(lambda: CURVE.derivatives(0.5, USIZE), ParameterError, "nu", "size_limit",
                 USIZE, _too_large("nu", USIZE, "the number of values", None, MAXV),
                 id="panic-derivatives-order-2-64"),
    pytest.param(lambda: kw.basis_derivatives(K9, 3, [0.5, 1.0], USIZE), ParameterError, "nu",
                 "size_limit", USIZE,
                 _too_large("nu", USIZE, "the number of values", None, MAXV),
                 id="panic-basis-derivatives-order-2-64"),
    pytest.param(lambda: kw.basis_sparse(K9, 2**63, [0.5]), DegreeError, "degree", "size_limit",
                 2**63, _at_most("degree", MAXD, 2**63), id="panic-basis-sparse-degree-2-63"),
    pytest.param(lambda: CURVE.sample_equal_length(USIZE), ParameterError, "n", "size_limit",
                 USIZE, _too_large("n", USIZE, "the number of parameters", None, MAXV),
                 id="panic-sample-equal-length-2-64"),
    # Interpreter crashes (aborts on allocation).
    pytest.param(lambda: kw.KnotVector.clamped(10**12, 3), ParameterError, "n_control",
                 "size_limit", 10**12,
                 _too_large("n_control", 10**12, "the number of knots", 10**12 + 4, MAXV),
                 id="abort-knotvector-clamped-1e12"),
    pytest.param(lambda: kw.KnotVector.unclamped(10**12, 3), ParameterError, "n_control",
                 "size_limit", 10**12,
                 _too_large("n_control", 10**12, "the number of knots", 10**12 + 4, MAXV),
                 id="abort-knotvector-unclamped-1e12"),
    pytest.param(lambda: kw.KnotVector.closed(10**12, 3), ParameterError, "n_control",
                 "size_limit", 10**12,
                 _too_large("n_control", 10**12, "the number of knots", 10**12 + 7, MAXV),
                 id="abort-knotvector-closed-1e12"),
    pytest.param(lambda: kw.basis_sparse([0, 0, 1, 1], 10**10, [0.5]), DegreeError, "degree",
                 "size_limit", 10**10, _at_most("degree", MAXD, 10**10),
                 id="abort-basis-sparse-degree-1e10"),
    pytest.param(lambda: kw.basis_sparse(K9, 3, [0.5], nu=10**10), ParameterError, "nu",
                 "size_limit", 10**10,
                 _too_large("nu", 10**10, "the number of values", (10**10 + 1) * 4, MAXV),
                 id="abort-basis-sparse-order-1e10"),
    # A cubic with two coordinates: a banded system of n (2p + 2 + dim) = 10 n values.
    pytest.param(lambda: kw_fit.smooth(DATA, n_control=10**9), ParameterError, "n_control",
                 "size_limit", 10**9,
                 _too_large("n_control", 10**9, "the number of values", 10 * 10**9, MAXV),
                 id="abort-smooth-n-control-1e9"),
    pytest.param(lambda: CURVE.sample_equal_length(10**12), ParameterError, "n", "size_limit",
                 10**12, _too_large("n", 10**12, "the number of parameters", 10**12, MAXV),
                 id="abort-sample-equal-length-1e12"),
    # Hangs: degree elevation by 1e5 and 1e9 on every class, a Bezier of degree 1e6.
    pytest.param(lambda: CURVE.elevate(10**5), DegreeError, "times", "size_limit", 10**5,
                 _times(10**5, 3), id="hang-bspline-elevate-1e5"),
    pytest.param(lambda: CURVE.elevate(10**9), DegreeError, "times", "size_limit", 10**9,
                 _times(10**9, 3), id="hang-bspline-elevate-1e9"),
    pytest.param(lambda: CLOSED.elevate(10**9), DegreeError, "times", "size_limit", 10**9,
                 _times(10**9, 3), id="hang-closed-elevate-1e9"),
    pytest.param(lambda: BEZ.elevate(10**5), DegreeError, "times", "size_limit", 10**5,
                 _times(10**5, 4), id="hang-bezier-elevate-1e5"),
    pytest.param(lambda: BEZ.elevate(10**9), DegreeError, "times", "size_limit", 10**9,
                 _times(10**9, 4), id="hang-bezier-elevate-1e9"),
    pytest.param(lambda: NURBS5.elevate(10**5), DegreeError, "times", "size_limit", 10**5,
                 _times(10**5, 3), id="hang-nurbs-elevate-1e5"),
    pytest.param(lambda: NURBS5.elevate(10**9), DegreeError, "times", "size_limit", 10**9,
                 _times(10**9, 3), id="hang-nurbs-elevate-1e9"),
    pytest.param(lambda: kw.Bezier(np.zeros((10**6 + 1, 1))), DegreeError, "control_points",
                 "size_limit", 10**6 + 1,
                 _too_large("control_points", 10**6 + 1, "the degree", 10**6, MAXD),
                 id="hang-bezier-degree-1e6"),
    pytest.param(lambda: CURVE.insert_knot(1.0, USIZE), KnotError, "times", "multiplicity", USIZE,
                 r"^times must keep the multiplicity of u = 1 at most degree = 3: it is 1, so at "
                 rf"most 2 more insertion\(s\), got times = {USIZE}$", id="hang-insert-knot-2-64"),
    # The n-th derivative of a rational curve is not zero: all orders up to 1e9 cannot fit.
    pytest.param(lambda: NURBS5(0.5, nu=10**9), ParameterError, "nu", "size_limit", 10**9,
                 _too_large("nu", 10**9, "the number of values", (10**9 + 1) * 2, MAXV),
                 id="abort-nurbs-nu-1e9"),
    # OverflowError for integers above 2**64 (degree, times, n_control).
    pytest.param(lambda: kw.BSpline.clamped(P5, 2**70), DegreeError, "degree", "size_limit",
                 2**70, _at_most("degree", MAXD, 2**70), id="overflow-degree-2-70"),
    pytest.param(lambda: CURVE.elevate(2**70), ParameterError, "times", "size_limit", 2**70,
                 _at_most("times", USIZE, 2**70), id="overflow-elevate-times-2-70"),
    pytest.param(lambda: CURVE.insert_knot(1.0, 2**64), ParameterError, "times", "size_limit",
                 2**64, _at_most("times", USIZE, 2**64), id="overflow-insert-times-2-64"),
    pytest.param(lambda: kw.KnotVector.clamped(2**64, 3), ParameterError, "n_control",
                 "size_limit", 2**64, _at_most("n_control", USIZE, 2**64),
                 id="overflow-knotvector-n-control-2-64"),
    pytest.param(lambda: kw_fit.smooth(DATA, n_control=2**70), ParameterError, "n_control",
                 "size_limit", 2**70, _at_most("n_control", USIZE, 2**70),
                 id="overflow-smooth-n-control-2-70"),
    # Silent repairs: a truthy string is not True, a float or a string is not a count.
    pytest.param(lambda: kw.BSpline(CLOSED.knots, CLOSED.control_points, 3, periodic="no"),
                 ParameterError, "periodic", "bool", "no", _flag("periodic"),
                 id="repair-periodic-no"),
    pytest.param(lambda: kw_fit.interpolate(P5, 3, closed="no"), ParameterError, "closed", "bool",
                 "no", _flag("closed"), id="repair-closed-no"),
    pytest.param(lambda: CURVE(2.5, extrapolate="no"), ParameterError, "extrapolate", "one_of",
                 "no", _EXTRAPOLATE, id="repair-extrapolate-no"),
    pytest.param(lambda: BEZ([0.5, 1.5], extrapolate="no"), ParameterError, "extrapolate", "one_of",
                 "no", _EXTRAPOLATE, id="repair-bezier-extrapolate-no"),
    pytest.param(lambda: NURBS5.derivatives(0.5, 1, extrapolate="no"), ParameterError,
                 "extrapolate", "one_of", "no", _EXTRAPOLATE,
                 id="repair-nurbs-derivatives-extrapolate-no"),
    pytest.param(lambda: kw.check(CURVE, samples_per_span="5"), ParameterError,
                 "samples_per_span", "type", "'5'",
                 r"^samples_per_span must be an integer, got str '5'$",
                 id="repair-check-samples-string"),
    pytest.param(lambda: kw.check(CURVE, samples_per_span=2.7), ParameterError,
                 "samples_per_span", "type", "2.7",
                 r"^samples_per_span must be an integer, got float 2\.7$",
                 id="repair-check-samples-float"),
    # One rule, one class: new knots are knots whether NaN or unsorted (issue 11).
    pytest.param(lambda: CURVE.refine([0.5, NAN]), KnotError, "new_knots", "finite", NAN,
                 r"^new_knots must be finite: new_knots\[1\] = NaN$",
                 id="refine-nan-is-a-knot-error"),
    pytest.param(lambda: CURVE.refine([1.5, 0.5]), KnotError, "new_knots", "non_decreasing", 0.5,
                 r"^new_knots must be non-decreasing: new_knots\[1\] = 0\.5 < "
                 r"new_knots\[0\] = 1\.5$",
                 id="refine-unsorted-is-a-knot-error"),
]
# fmt: on


@pytest.mark.parametrize(("call", "error", "argument", "rule", "value", "message"), DEFECTS)
def test_issue_10_bad_sizes_and_flags_fail_at_once_with_their_attributes(
    call: Callable[[], Any],
    error: type[CurveError],
    argument: str,
    rule: str,
    value: Any,
    message: str,
) -> None:
    with pytest.raises(error) as info:
        call()
    assert type(info.value) is error
    text = str(info.value)
    assert re.search(message, text), f"{text!r} does not match {message!r}"
    assert (info.value.argument, info.value.rule) == (argument, rule)
    got = info.value.value
    assert got == value or (got != got and value != value), f"value {got!r} != {value!r}"
    _assert_unchanged()


def test_derivatives_above_the_degree_are_the_zero_curve_at_once() -> None:
    # Past degree + 1 differentiations a polynomial curve is zero (no loop per order:
    # derivative(10**12) and curve(u, nu=10**9) hung before).
    for curve in (CURVE, BEZ, CLOSED):
        zero = curve.derivative(curve.degree + 1)
        assert curve.derivative(10**12) == zero
        assert curve.derivative(USIZE) == zero
        np.testing.assert_array_equal(zero.control_points, 0.0)
        np.testing.assert_array_equal(curve(U / 2, nu=10**9), np.zeros((len(U), 2)))
    _assert_unchanged()


def test_the_attributes_survive_pickling() -> None:
    import pickle

    with pytest.raises(KnotError) as info:
        kw.KnotVector([0, 0.1, 0.2, 0.5, 0.3])
    copy = pickle.loads(pickle.dumps(info.value))
    assert type(copy) is KnotError
    assert (copy.argument, copy.rule, copy.value) == ("knots", "non_decreasing", 0.3)
    assert str(copy) == str(info.value)


def test_the_calls_that_hung_or_aborted_answer_in_a_child_process() -> None:
    # The same calls as above in a fresh interpreter with a time limit, so that an abort
    # or a hang (which cannot be interrupted inside Rust) fails this test instead of
    # killing or stalling the test run.
    import subprocess
    import sys

    script = "\n".join(
        [
            "import numpy as np, knotwork as kw",
            "b = kw.BSpline.clamped([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]], 3)",
            "calls = [lambda: b.elevate(10**9), lambda: b.derivative(10**12),",
            "    lambda: b(0.5, nu=10**9), lambda: b.insert_knot(1.0, 2**64 - 1),",
            "    lambda: kw.Bezier(np.zeros((10**6 + 1, 1))),",
            "    lambda: b.sample_equal_length(10**12),",
            "    lambda: kw.KnotVector.clamped(10**12, 3), lambda: b.derivatives(0.5, 10**12)]",
            "for call in calls:",
            "    try:",
            "        call()",
            "    except kw.CurveError:",
            "        pass",
            "print('done')",
        ]
    )
    run = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120, check=False
    )
    assert (run.returncode, run.stdout.strip()) == (0, "done"), run.stderr[-2000:]


# --- Issue 10: every array numpy accepts is accepted, copied where the core needs it ---
def _unaligned(a: np.ndarray) -> np.ndarray:
    """``a`` as a C-contiguous float64 array one byte off 8-byte alignment."""
    raw = bytearray(a.size * 8 + 1)
    x = np.frombuffer(raw, dtype=np.float64, count=a.size, offset=1).reshape(a.shape)
    x[...] = a
    assert x.flags.c_contiguous and not x.flags.aligned
    return x


def _readonly(a: np.ndarray) -> np.ndarray:
    b = a.copy()
    b.flags.writeable = False
    return b


# Each variant holds the same values as the plain float64 array it is made from.
LAYOUTS: list[Any] = [
    pytest.param(_unaligned, id="unaligned"),
    pytest.param(lambda a: np.repeat(a, 2, axis=0)[::2], id="strided"),
    pytest.param(_readonly, id="read-only"),
    pytest.param(lambda a: a.astype(">f8"), id="big-endian"),
    pytest.param(lambda a: np.asfortranarray(a), id="fortran"),
    pytest.param(lambda a: a.tolist(), id="list"),
    pytest.param(
        lambda a: a.astype(np.float32) if np.all(a == a.astype(np.float32)) else a, id="float32"
    ),
    pytest.param(lambda a: a.astype(np.int64) if np.all(a == np.round(a)) else a, id="integer"),
]
UQ = np.array([0.0, 0.25, 0.5, 1.0, 1.5, 2.0])  # exact in float32 and on the knots


@pytest.mark.parametrize("layout", LAYOUTS)
def test_every_numpy_layout_of_u_gives_the_same_bits(layout: Callable[[Any], Any]) -> None:
    nurbs = kw.NURBS.from_bspline(CURVE)
    for call in (CURVE, nurbs, lambda u: BEZ(np.asarray(u) / 2), lambda u: kw.basis(K9, 3, u)):
        np.testing.assert_array_equal(call(layout(UQ)), call(UQ))
    np.testing.assert_array_equal(CURVE.derivatives(layout(UQ), 2), CURVE.derivatives(UQ, 2))
    grid = UQ.reshape(2, 3)
    np.testing.assert_array_equal(CURVE(layout(grid)), CURVE(grid))


@pytest.mark.parametrize("layout", LAYOUTS)
def test_every_numpy_layout_of_points_knots_and_weights_is_accepted(
    layout: Callable[[Any], Any],
) -> None:
    points, knots, weights = np.array(P5, float), np.array(K9, float), np.full(5, 2.0)
    assert kw.BSpline(layout(knots), layout(points), 3) == CURVE
    assert kw.Bezier(layout(points)) == BEZ
    assert kw.KnotVector(layout(knots)) == KV
    rational = kw.NURBS(layout(knots), layout(points), layout(weights), 3)
    assert rational == kw.NURBS(K9, P5, weights, 3)


def test_zero_d_and_scalar_parameters_keep_their_shape() -> None:
    for u in (np.array(0.5), np.float64(0.5), np.float32(0.5), 0.5, 1, np.int64(1)):
        value = CURVE(u)
        assert value.shape == (2,)
        np.testing.assert_array_equal(value, CURVE(float(u)))


# fmt: off
WRONG_ARRAYS = [
    pytest.param(lambda: CURVE(np.array([0.5, None], dtype=object)), ParameterError, "u",
                 "real_numbers", None, r"^u must hold real numbers: u\[1\] = None is not one$",
                 id="u-object-none"),
    pytest.param(lambda: CURVE([[0.5, "a"]]), ParameterError, "u", "real_numbers", "<U32",
                 r"^u must hold real numbers, got dtype <U32$", id="u-string-in-list"),
    pytest.param(lambda: CURVE(np.array([0.5, 1j])), ParameterError, "u", "real_numbers",
                 "complex128", r"^u must hold real numbers, got dtype complex128$",
                 id="u-complex-array"),
    pytest.param(lambda: kw.Bezier(np.array([[0, 0], [1, {}]], dtype=object)), ControlPointError,
                 "control_points", "real_numbers", {},
                 r"^control_points must hold real numbers: control_points\[3\] = \{\} is not one$",
                 id="points-object-dict"),
    pytest.param(lambda: CURVE(_unaligned(np.array([0.5, NAN]))), ParameterError, "u",
                 "finite", NAN, r"^u must be finite: u\[1\] = NaN$", id="u-unaligned-nan"),
    pytest.param(lambda: kw.BSpline(K9, np.zeros((5, 2, 1)), 3), ShapeError, "control_points",
                 "shape", (5, 2, 1),
                 r"^control_points must be \(n_points, dim\) or \(n_points,\), got an array of "
                 r"shape \(5, 2, 1\)$", id="points-wrong-rank"),
]
# fmt: on


@pytest.mark.parametrize(("call", "error", "argument", "rule", "value", "message"), WRONG_ARRAYS)
def test_what_is_truly_wrong_with_an_array_is_named(
    call: Callable[[], Any],
    error: type[CurveError],
    argument: str,
    rule: str,
    value: Any,
    message: str,
) -> None:
    test_issue_10_bad_sizes_and_flags_fail_at_once_with_their_attributes(
        call, error, argument, rule, value, message
    )


@pytest.mark.parametrize(
    "call",
    [
        pytest.param(lambda c, n, o: c([0.5, 1.0], extrapolate="no", out=o), id="flag"),
        pytest.param(lambda c, n, o: n([0.5, 2.5], out=o), id="nurbs-domain"),
        pytest.param(lambda c, n, o: n.derivatives([0.5, 1.0], 10**9, out=o[None]), id="size"),
        pytest.param(lambda c, n, o: c(_unaligned(np.array([0.5, NAN])), out=o), id="unaligned"),
    ],
)
def test_a_failed_call_of_any_kind_leaves_out_as_it_was(call: Callable[..., Any]) -> None:
    out = np.full((2, 2), 7.0)
    nurbs = kw.NURBS.from_bspline(CURVE)
    with pytest.raises(CurveError):
        call(CURVE, nurbs, out)
    np.testing.assert_array_equal(out, 7.0)
    assert nurbs == kw.NURBS.from_bspline(CURVE)
