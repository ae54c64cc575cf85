"""Curve-curve intersection against dhermes/bezier's own functional fixtures
(tests/data/bezier: 53 pairs of exact curves with their exact intersection parameters,
standard, tangent, coincident and disjoint), at the default tolerance."""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import knotwork as kw

DATA = Path(__file__).resolve().parent.parent / "data" / "bezier"
CURVES = json.loads((DATA / "curves.json").read_text())
CASES = json.loads((DATA / "curve_intersections.json").read_text())

# Parameter error allowed per kind of contact at tol = 1e-10: a crossing is found to a
# few thousand ulps of the unit interval; a tangency only to about the square root of
# the tolerance's relative size, as everywhere (the gap grows quadratically away from it).
ALLOWED = {"standard": 1e-11, "tangent": 1e-8, "coincident": 1e-15, "no-intersection": 0.0}


def _number(x: int | float | str) -> float:
    if isinstance(x, (int, float)):
        return float(x)
    if x.lstrip("-").startswith("0x"):
        return float.fromhex(x)
    return float(Fraction(x))


def _curve(key: str) -> kw.Bezier:
    rows = CURVES[key]["control_points"]
    return kw.Bezier(np.array([[_number(v) for v in row] for row in rows]).T)


def _params(case: dict, key: str) -> np.ndarray:
    return np.array([_number(x) for x in case[key]])


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c['id']}-{c['type']}")
def test_intersections_match_dhermes_bezier(case):
    a, b = _curve(case["curve1"]), _curve(case["curve2"])
    got = a.intersect(b)
    s, t = _params(case, "curve1_params"), _params(case, "curve2_params")
    if case["type"] == "coincident" and len(got.overlaps):
        # A shared stretch: its two ends, in both curves' parameters.
        assert len(got.overlaps) == 1 and len(got.u) == 0
        np.testing.assert_allclose(got.overlaps[0], np.r_[s, t], atol=ALLOWED["coincident"])
        return
    # Coincident pieces of one algebraic curve that only meet at points report points.
    assert len(got.overlaps) == 0
    assert len(got.u) == len(s), (got.u, s)
    mine, theirs = np.argsort(got.u), np.argsort(s)
    allowed = ALLOWED[case["type"] if case["type"] != "coincident" else "standard"]
    np.testing.assert_allclose(np.asarray(got.u)[mine], s[theirs], atol=allowed)
    np.testing.assert_allclose(np.asarray(got.v)[mine], t[theirs], atol=allowed)


def test_the_fixtures_hold_a_true_overlap():
    # Case 20: curve1([1/4, 1]) == curve24([0, 3/4]); guards the branch above.
    case = next(c for c in CASES if c["id"] == 20)
    got = _curve(case["curve1"]).intersect(_curve(case["curve2"]))
    assert got.overlaps.tolist() == [[0.25, 1.0, 0.0, 0.75]]


@pytest.mark.xfail(
    strict=True,
    reason="known gap: a contact of order three (case 45: tangent with equal curvature) "
    "is reported as 4 points at tol=1e-12, because candidates in different cells are "
    "never merged (geometry/contact.rs); at tol >= 1e-10 it is one point",
)
def test_a_contact_of_order_three_is_one_point_at_a_tight_tolerance():
    case = next(c for c in CASES if c["id"] == 45)
    got = _curve(case["curve1"]).intersect(_curve(case["curve2"]), tol=1e-12)
    assert len(got.u) == 1
