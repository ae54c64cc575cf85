"""Bad input to the surfaces: a typed error naming the argument (the direction's own
name: ``knots_u``, ``degree_v``, ``u``, ``v``), the rule and the value; the surface a
failed call was made on is unchanged."""

from __future__ import annotations

import numpy as np
import pytest

import knotwork as kw

NET = np.arange(4 * 3 * 3, dtype=float).reshape(4, 3, 3)
KU, KV = [0, 0, 0, 0.5, 1, 1, 1], [0, 0, 0, 1, 1, 1]


def surface() -> kw.NURBSSurface:
    return kw.NURBSSurface(KU, KV, NET, 2, 2, weights=np.ones((4, 3)))


@pytest.mark.parametrize(
    ("call", "error", "argument", "rule", "value"),
    [
        (
            lambda: kw.BSplineSurface(KU, KV, NET[:3], 2, 2),
            kw.KnotError,
            "knots_u",
            "knot_count",
            7,
        ),
        (
            lambda: kw.BSplineSurface(KU, KV[1:], NET, 2, 2),
            kw.KnotError,
            "knots_v",
            "knot_count",
            5,
        ),
        (
            lambda: kw.BSplineSurface(KU, [0, 0, 2, 1, 1, 1], NET, 2, 2),
            kw.KnotError,
            "knots_v",
            "non_decreasing",
            1.0,
        ),
        (
            lambda: kw.BSplineSurface(KU, KV, NET, 2, 3),
            kw.DegreeError,
            "degree_v",
            "enough_control_points",
            3,
        ),
        (
            lambda: kw.BSplineSurface(KU, KV, NET, -1, 2),
            kw.DegreeError,
            "degree_u",
            "non_negative_integer",
            -1,
        ),
        (lambda: kw.BSplineSurface(KU, KV, NET[0], 2, 2), kw.KnotError, "knots_u", "knot_count", 7),
        (
            lambda: kw.BSplineSurface(KU, KV, NET[None], 2, 2),
            kw.ShapeError,
            "control_net",
            "shape",
            (1, 4, 3, 3),
        ),
        (
            lambda: kw.BSplineSurface(KU, KV, np.where(NET == 5, np.nan, NET), 2, 2),
            kw.ControlPointError,
            "control_net",
            "finite",
            None,
        ),
        (
            lambda: kw.NURBSSurface(KU, KV, NET, 2, 2, weights=np.ones((3, 4))),
            kw.ShapeError,
            "weights",
            "shape",
            (3, 4),
        ),
        (
            lambda: kw.NURBSSurface(KU, KV, NET, 2, 2, weights=-np.ones((4, 3))),
            kw.WeightError,
            "weights",
            "positive",
            -1.0,
        ),
        (
            lambda: kw.BSplineSurface(KU, KV, NET, 2, 2, periodic_u=True),
            kw.KnotError,
            "control_net",
            "periodic",
            None,
        ),
        (
            lambda: kw.BSplineSurface.uniform(NET, 2, 2, u="open"),
            kw.ShapeError,
            "u",
            "kind",
            "'open'",
        ),
        (lambda: surface()(1.5, 0.5), kw.DomainError, "u", "in_domain", 1.5),
        (lambda: surface()(0.5, [0.2, -0.1]), kw.DomainError, "v", "in_domain", -0.1),
        (lambda: surface()(0.5, np.nan), kw.ParameterError, "v", "finite", None),
        (lambda: surface().points([[0.5, 0.5], [0.5, 7.0]]), kw.DomainError, "v", "in_domain", 7.0),
        (lambda: surface().points([0.5, 0.5, 0.5]), kw.ShapeError, "uv", "shape", (3,)),
        (
            lambda: surface()([0.1, 0.2], [0.1, 0.2, 0.3], grid=False),
            kw.ShapeError,
            "v",
            "broadcast",
            (3,),
        ),
        (lambda: surface().derivatives(0.5, 0.5, 65), kw.ParameterError, "nu", "size_limit", 65),
        (lambda: surface()(0.5, 0.5, -1), kw.ParameterError, "du", "non_negative_integer", -1),
        (
            lambda: kw.BSplineSurface.clamped(NET[:, :, :2], 1, 1).normals(0.5, 0.5),
            kw.ShapeError,
            "surface",
            "dimension",
            2,
        ),
    ],
)
def test_hostile_rows(call, error, argument, rule, value) -> None:  # type: ignore[no-untyped-def]
    s = surface()
    before = (s(0.3, 0.6), s.control_net.copy(), s.weights.copy())
    with pytest.raises(error) as info:
        call()
    e = info.value
    assert e.argument == argument, str(e)
    if rule is not None:
        assert e.rule == rule, str(e)
    if value is not None:
        assert e.value == value, str(e)
    assert argument in str(e)
    assert np.array_equal(s(0.3, 0.6), before[0]) and np.array_equal(s.control_net, before[1])
    assert np.array_equal(s.weights, before[2])


def test_a_pole_has_no_normal_and_says_where() -> None:
    net = np.array([[[0, 0, 0], [0, 0, 0]], [[1, 0, 0], [1, 1, 0]]], dtype=float)
    s = kw.BezierSurface(net)  # the edge u = 0 collapses to a point
    with pytest.raises(kw.ParameterError) as info:
        s.normals([0.5, 0.0], [0.25, 0.5])
    assert info.value.rule == "regular" and info.value.value == (0.0, 0.25)


def test_sizes_that_cannot_fit_fail_at_once() -> None:
    s = surface()
    huge = np.broadcast_to(0.5, (1 << 16,))
    with pytest.raises(kw.ParameterError) as info:
        s.derivatives(huge, huge, 3)
    assert info.value.rule == "size_limit"
