"""Bad input to the conversions: a typed error naming the argument, the rule and the
value, and nothing changed, neither the peer's object nor knotwork's curve."""

from __future__ import annotations

import copy
from typing import Any, Callable

import numpy as np
import pytest

import knotwork as kw

si = pytest.importorskip("scipy.interpolate")
r3 = pytest.importorskip("rhino3dm")
GNURBS = pytest.importorskip("geomdl.NURBS")
gp = pytest.importorskip("OCP.gp")


def _rhino(points: list[tuple[float, ...]], knots: list[float], rational: bool = False) -> Any:
    rc = r3.NurbsCurve(3, rational, len(knots) - len(points) + 2, len(points))
    for i, q in enumerate(points):
        rc.Points[i] = r3.Point4d(*q)
    for i, k in enumerate(knots):
        rc.Knots[i] = k
    return rc


def _rhino_state(rc: Any) -> list[Any]:
    return [str(rc.Points[i]) for i in range(len(rc.Points))] + [
        rc.Knots[i] for i in range(len(rc.Knots))
    ]


def _geomdl_nurbs(ctrlptsw: list[list[float]]) -> Any:
    g = GNURBS.Curve()
    g.degree = 1
    g.ctrlptsw = ctrlptsw
    g.knotvector = [0, 0, 1, 1]
    return g


def _occt_with_pole(point: tuple[float, float, float]) -> Any:
    g = kw.BSpline.clamped([[0, 0, 0], [1, 1, 0], [2, 0, 0]], 2).to_occt()
    g.SetPole(2, gp.gp_Pnt(*point))
    return g


def _occt_state(g: Any) -> list[Any]:
    return [(g.Pole(i).X(), g.Pole(i).Y(), g.Pole(i).Z()) for i in range(1, g.NbPoles() + 1)]


NAN = float("nan")
# (name, make the input, its state, the call, error, argument, rule, value); value None:
# not compared (a NaN is checked with isnan); states with a NaN are compared as text
ROWS: list[
    tuple[str, Callable[[], Any], Callable[[Any], Any], Callable[[Any], Any], type, str, str, Any]
] = [
    (
        "scipy NaN coefficient",
        lambda: si.BSpline([0, 0, 1, 1], [0.0, NAN], 1),
        lambda s: str((s.t.tolist(), s.c.tolist())),
        kw.BSpline.from_scipy,
        kw.ControlPointError,
        "control_points",
        "finite",
        NAN,
    ),
    (
        "scipy 3-d coefficients",
        lambda: si.BSpline([0, 0, 1, 1], np.zeros((2, 2, 2)), 1),
        lambda s: s.c.tolist(),
        kw.BSpline.from_scipy,
        kw.ShapeError,
        "c",
        "peer_shape",
        (2, 2, 2),
    ),
    (
        "tck fractional degree",
        lambda: ([0, 0, 1, 1], [0.0, 1.0], 1.5),
        copy.deepcopy,
        kw.BSpline.from_tck,
        kw.DegreeError,
        "k",
        "non_negative_integer",
        1.5,
    ),
    (
        "tck too few knots",
        lambda: ([0, 1], [0.0, 1.0], 3),
        copy.deepcopy,
        kw.BSpline.from_tck,
        kw.KnotError,
        "t",
        "knot_count",
        2,
    ),
    (
        "tck ragged splprep c",
        lambda: ([0, 0, 1, 1], [[0.0, 1.0], [1.0]], 1),
        copy.deepcopy,
        kw.BSpline.from_tck,
        kw.ShapeError,
        "c",
        "peer_shape",
        (1,),
    ),
    (
        "tck not a triple",
        lambda: ([0, 0, 1, 1], [0.0, 1.0]),
        copy.deepcopy,
        kw.BSpline.from_tck,
        kw.ShapeError,
        "tck",
        "triple",
        None,
    ),
    (
        "BPoly NaN",
        lambda: si.BPoly([[0.0], [NAN]], [0, 1]),
        lambda b: str(b.c.tolist()),
        kw.BSpline.from_bpoly,
        kw.ControlPointError,
        "control_points",
        "finite",
        NAN,
    ),
    (
        "rhino NaN point",
        lambda: _rhino([(0, 0, 0, 1), (NAN, 0, 0, 1)], [0.0, 1.0]),
        _rhino_state,
        kw.BSpline.from_rhino,
        kw.ControlPointError,
        "control_points",
        "finite",
        NAN,
    ),
    (
        "rhino negative weight",
        lambda: _rhino([(0, 0, 0, 1), (1, 1, 1, -1)], [0.0, 1.0], True),
        _rhino_state,
        kw.NURBS.from_rhino,
        kw.WeightError,
        "weights",
        "positive",
        -1.0,
    ),
    (
        "rhino infinite knot",
        lambda: _rhino([(0, 0, 0, 1), (1, 0, 0, 1)], [0.0, np.inf]),
        _rhino_state,
        kw.BSpline.from_rhino,
        kw.KnotError,
        "knots",
        "finite",
        np.inf,
    ),
    (
        "geomdl zero weight",
        lambda: _geomdl_nurbs([[0, 0, 1], [1, 1, 0]]),
        lambda g: copy.deepcopy(g.ctrlptsw),
        kw.NURBS.from_geomdl,
        kw.WeightError,
        "weights",
        "positive",
        0.0,
    ),
    (
        "geomdl NaN point",
        lambda: _geomdl_nurbs([[0, 0, 1], [NAN, 1, 1]]),
        lambda g: str(g.ctrlptsw),
        kw.NURBS.from_geomdl,
        kw.ControlPointError,
        "control_points",
        "finite",
        NAN,
    ),
    (
        "OCCT NaN pole",
        lambda: _occt_with_pole((NAN, 0, 0)),
        lambda g: str(_occt_state(g)),
        kw.BSpline.from_occt,
        kw.ControlPointError,
        "control_points",
        "finite",
        NAN,
    ),
]


@pytest.mark.parametrize("row", ROWS, ids=[row[0] for row in ROWS])
def test_bad_peer_input(row: tuple[Any, ...]) -> None:
    _, make, state, call, error, argument, rule, value = row
    obj = make()
    before = state(obj)
    with pytest.raises(error) as info:
        call(obj)
    assert (info.value.argument, info.value.rule) == (argument, rule)
    if isinstance(value, float) and np.isnan(value):
        assert np.isnan(info.value.value)
    elif value is not None:
        assert info.value.value == value
    assert state(obj) == before


CURVE = kw.BSpline.clamped([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], 3)
OUT_ROWS: list[tuple[str, Callable[[], Any], type, str, str, Any]] = [
    (
        "scipy extrapolate='x'",
        lambda: CURVE.to_scipy(extrapolate="x"),
        kw.ParameterError,
        "extrapolate",
        "one_of",
        "'x'",
    ),
    (
        "scipy periodic open",
        lambda: CURVE.to_scipy(extrapolate="periodic"),
        kw.ParameterError,
        "extrapolate",
        "periodic_curve",
        "periodic",
    ),
    (
        "rhino dimension 1",
        lambda: CURVE.to_rhino(dimension=1),
        kw.ShapeError,
        "dimension",
        "peer_dimension",
        1,
    ),
    (
        "OCCT dimension 4",
        lambda: CURVE.to_occt(dimension=4),
        kw.ShapeError,
        "dimension",
        "peer_dimension",
        4,
    ),
    (
        "geomdl dimension 1",
        lambda: kw.BSpline.clamped([0.0, 1.0, 2.0], 2).to_geomdl(),
        kw.ShapeError,
        "dimension",
        "peer_dimension",
        1,
    ),
    (
        "OCCT degree 26",
        lambda: kw.Bezier(np.ones((27, 3))).to_occt(),
        kw.DegreeError,
        "degree",
        "peer_degree",
        26,
    ),
]


@pytest.mark.parametrize("row", OUT_ROWS, ids=[row[0] for row in OUT_ROWS])
def test_bad_conversion_out(row: tuple[Any, ...]) -> None:
    _, call, error, argument, rule, value = row
    before = CURVE.to_tck()
    with pytest.raises(error) as info:
        call()
    assert (info.value.argument, info.value.rule, info.value.value) == (argument, rule, value)
    after = CURVE.to_tck()
    assert np.array_equal(before[0], after[0]) and all(
        np.array_equal(a, b) for a, b in zip(before[1], after[1])
    )
