"""The named curves of the tour's figures, which the studio opens as ``?preset=NAME``.

Each preset's knots are checked against the notes' rules computed here (equation (1.3)
for clamped, ``u_i = i`` for periodic), and its request against the studio's own model.
"""

from __future__ import annotations

import doctest

import pytest

from knotwork.errors import ParameterError
from knotwork.notes import presets
from knotwork.notes.presets import PRESETS


def eq_1_3(n_points: int, degree: int) -> list[float]:
    k, n = degree + 1, n_points - 1
    return [0 if i < k else i - k + 1 if i <= n else n - k + 2 for i in range(n + k + 1)]


def test_every_preset_builds_the_curve_its_spec_describes() -> None:
    for name, p in PRESETS.items():
        assert p.name == name
        curve = p.curve()
        spec = p.spec
        n = len(spec["control_points"])
        if spec["kind"] == "bezier":
            assert curve.degree == n - 1
            continue
        degree = spec["degree"]
        kind = spec.get("knot_type", "clamped")
        if kind == "clamped":
            assert curve.knots.tolist() == eq_1_3(n, degree), name
        elif kind == "unclamped":
            assert curve.knots.tolist() == list(range(n + degree + 1)), name
        elif kind == "custom":
            assert curve.knots.tolist() == spec["knots"], name
        else:
            assert curve.periodic and curve.n_control == n + degree, name


def test_every_exercise_has_a_preset_on_its_knots() -> None:
    for knots, degree in (
        ([0, 0, 0, 1, 1, 1], 2),
        ([0, 0, 1, 2, 3, 3], 1),
        ([0, 0, 0, 0, 1, 2, 2, 2, 2], 3),
        ([0, 0, 1, 2, 3, 4, 4], 1),
    ):
        n_points = len(knots) - degree - 1
        p = PRESETS[f"ex-degree{degree}-{n_points}points"]
        assert p.curve().knots.tolist() == knots and p.curve().degree == degree


def test_every_spec_is_a_studio_request() -> None:
    models = pytest.importorskip("knotwork.studio.models")
    for p in PRESETS.values():
        models.CurveSpec.model_validate(dict(p.spec), strict=True)


def test_every_link_names_a_preset_of_the_studio() -> None:
    studio = pytest.importorskip("knotwork.studio.presets")
    names = {p["name"] for p in studio.PRESETS}
    for p in PRESETS.values():
        assert p.studio in names, (p.name, p.studio)
        live = studio.preset(p.studio)["curve"]
        # The studio shows the same construction: the same kind and degree of curve.
        assert live.get("kind", "bspline") == p.spec["kind"], p.name
        if p.spec["kind"] == "bspline" and p.name not in ("degrees",):
            assert live["degree"] == p.spec["degree"], p.name


def test_urls_and_names() -> None:
    assert PRESETS["hull"].url("http://localhost:9/") == "http://localhost:9/#preset=convex-hull"
    with pytest.raises(ParameterError) as info:
        presets.preset("nope")
    assert (info.value.argument, info.value.rule, info.value.value) == ("preset", "one_of", "nope")


def test_doctests() -> None:
    result = doctest.testmod(presets)
    assert result.failed == 0 and result.attempted > 0
