"""What the three curve classes share (knotwork.curves.base.Curve), checked on each.

References: the hodograph's control points ``n (p_{i+1} - p_i)`` (the notes, Bezier
derivative), and the constructor arguments themselves for pickling and equality.
"""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import knotwork as kw
from knotwork.curves import BezierReduction, Curve, Reduction

CUBIC = [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]]
CURVES = [
    kw.Bezier(CUBIC),
    kw.BSpline.clamped(CUBIC, 2),
    kw.NURBS([0, 0, 0, 0.5, 1, 1, 1], CUBIC, 2, weights=[1, 2, 0.5, 1]),
]


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: type(c).__name__)
def test_every_class_is_a_curve_with_value_semantics(curve: Curve) -> None:
    assert isinstance(curve, Curve)
    again = pickle.loads(pickle.dumps(curve))
    assert again == curve and hash(again) == hash(curve) and type(again) is type(curve)
    assert repr(curve).startswith(f"<{type(curve).__name__} degree=")
    assert curve._repr_svg_().startswith("<svg")
    moved = curve.transform(np.eye(2), [1.0, 0.0])
    assert moved != curve
    assert (curve == "a curve") is False


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: type(c).__name__)
def test_call_with_nu_is_the_last_order_of_derivatives(curve: Curve) -> None:
    u = np.linspace(0, 1, 7)
    all_orders = curve.derivatives(u, 2)
    np.testing.assert_array_equal(all_orders[0], curve(u))
    np.testing.assert_allclose(curve(u, 2), all_orders[2], rtol=1e-13, atol=1e-12)
    out = np.empty((7, 2))
    assert curve(u, 1, out=out) is out


def test_bezier_derivatives_are_the_hodographs() -> None:
    # P'(u) = 3 sum B_{2,i}(u) (p_{i+1} - p_i); at u = 0 and 1 the end differences.
    d = kw.Bezier(CUBIC).derivatives([0.0, 1.0], 1)[1]
    np.testing.assert_array_equal(d, [[3.0, 6.0], [3.0, -9.0]])


def test_equal_curves_of_different_classes_are_not_equal() -> None:
    bezier = kw.Bezier(CUBIC)
    assert bezier.to_bspline() != bezier
    assert isinstance(bezier.to_bspline(), kw.BSpline)


def test_full_output_results_are_named() -> None:
    c = kw.BSpline.clamped(CUBIC, 2)
    removal = c.insert_knot(0.25).remove_knot(0.25, full_output=True)
    assert isinstance(removal, Reduction) and removal.removed == 1
    assert removal.curve == c and removal.bound <= 1e-12
    reduced = kw.Bezier([[0, 0], [1, 2], [2, 0]]).elevate().reduce(tol=1e-12, full_output=True)
    assert isinstance(reduced, BezierReduction) and reduced.curve.degree == 2


def test_the_fitting_methods_are_the_module_functions() -> None:
    import knotwork.fit as fit

    assert kw.BSpline.interpolate is fit.interpolate and kw.BSpline.fit is fit.fit
    assert kw.BSpline.fit_tolerance is fit.fit_tolerance and kw.BSpline.smooth is fit.smooth
    assert kw.Bezier.fit is fit.fit_bezier


def test_a_user_subclass_does_not_replace_the_class_conversions_make() -> None:
    class BSpline(kw.BSpline):  # the same name, another module
        pass

    assert type(kw.Bezier(CUBIC).to_bspline()) is kw.BSpline
    assert type(BSpline.clamped(CUBIC, 2)) is BSpline
