"""Smoothing with automatic knots against FITPACK (scipy's ``splrep`` / ``splprep``).

The same algorithm (Dierckx, ch. 5) in knotwork's code: on noisy test signals each
``s`` must be reached (``|rss - s| <= 0.001 s``, FITPACK's own acceptance), the
residual recomputed here from the curve's values, on exactly the knots FITPACK places
for the same ``s`` (so never more), with FITPACK's spline to 1e-12. The interpolant
(``s = 0``) is FITPACK's interpolant, and a large ``s`` gives the least-squares
polynomial of ``numpy.polynomial``.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import splev, splprep, splrep

import knotwork as kw
import knotwork.fit
from knotwork.errors import DegreeError, KnotError, ParameterError

SIGMA = 0.05


def _signal(name: str, m: int = 200) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng([16, len(name), m])
    x = np.sort(rng.uniform(0, 1, m))
    x[0], x[-1] = 0.0, 1.0
    clean = {
        "sine": np.sin(6 * x),
        "step": np.tanh(20 * (x - 0.5)),
        "decay": np.exp(-5 * x) * np.cos(15 * x),
        "runge": 1 / (1 + 25 * (2 * x - 1) ** 2),
    }[name]
    return x, clean + rng.normal(scale=SIGMA, size=m)


SIGNALS = ["sine", "step", "decay", "runge"]


@pytest.mark.parametrize("name", SIGNALS)
@pytest.mark.parametrize("factor", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("k", [1, 2, 3, 5])
def test_reaches_s_with_no_more_knots_than_fitpack(name, factor, k):  # type: ignore[no-untyped-def]
    x, y = _signal(name)
    s = factor * len(x) * SIGMA**2
    fit = kw.fit.smooth_to_residual(y, s, k, parametrization=x, full_output=True)
    rss = float(np.sum((fit.curve(x) - y) ** 2))
    assert abs(fit.rss - rss) <= 1e-9 * s
    if fit.reached == "residual":
        assert abs(rss - s) <= 0.001 * s
    else:  # the least-squares polynomial already does
        assert (fit.reached, len(fit.curve.knots)) == ("polynomial", 2 * k + 2)
        assert rss <= s
    # FITPACK's knots, one for one, and its spline.
    tck = splrep(x, y, k=k, s=s)
    np.testing.assert_array_equal(fit.curve.knots, tck[0])
    z = np.linspace(0, 1, 1001)
    np.testing.assert_allclose(fit.curve(z), splev(z, tck), rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", SIGNALS)
def test_weights_are_fitpacks_squared(name):  # type: ignore[no-untyped-def]
    x, y = _signal(name, 150)
    w = np.linspace(0.5, 2.0, len(x))
    s = 0.8 * np.sum(w) * SIGMA**2
    fit = kw.fit.smooth_to_residual(y, s, 3, parametrization=x, weights=w, full_output=True)
    rss = float(np.sum(w * (fit.curve(x) - y) ** 2))
    assert abs(rss - s) <= 0.001 * s
    t, _, _ = splrep(x, y, w=np.sqrt(w), k=3, s=s)
    np.testing.assert_array_equal(fit.curve.knots, t)


def test_curves_like_splprep():
    rng = np.random.default_rng(1616)
    u = np.linspace(0, 1, 120)
    pts = np.c_[np.cos(5 * u), np.sin(5 * u), u] + rng.normal(scale=0.02, size=(120, 3))
    s = 120 * 3 * 0.02**2
    fit = kw.fit.smooth_to_residual(pts, s, 3, parametrization=u, full_output=True)
    rss = float(np.sum((fit.curve(u) - pts) ** 2))
    assert abs(rss - s) <= 0.001 * s
    (t, c, _), _ = splprep(pts.T, u=u, k=3, s=s)
    np.testing.assert_array_equal(fit.curve.knots, t)
    z = np.linspace(0, 1, 501)
    # The same p iteration on three coordinates rounds differently from parcur's: p
    # agrees to about 1e-9, the curves to below 1e-10.
    np.testing.assert_allclose(fit.curve(z), np.array(splev(z, (t, c, 3))).T, rtol=0, atol=1e-10)


@pytest.mark.parametrize("k", [1, 2, 3, 4, 5])
def test_zero_s_is_fitpacks_interpolant(k):  # type: ignore[no-untyped-def]
    x, y = _signal("sine", 40)
    fit = kw.fit.smooth_to_residual(y, 0.0, k, parametrization=x, full_output=True)
    assert fit.reached == "interpolant"
    tck = splrep(x, y, k=k, s=0)
    np.testing.assert_allclose(fit.curve.knots, tck[0], rtol=0, atol=1e-15)
    z = np.linspace(0, 1, 500)
    np.testing.assert_allclose(fit.curve(z), splev(z, tck), rtol=0, atol=1e-9)
    np.testing.assert_allclose(fit.curve(x), y, rtol=0, atol=1e-10)


@pytest.mark.parametrize("k", [1, 2, 3])
def test_large_s_is_the_least_squares_polynomial(k):  # type: ignore[no-untyped-def]
    x, y = _signal("step", 80)
    fit = kw.fit.smooth_to_residual(y, 1e6, k, parametrization=x, full_output=True)
    assert fit.reached == "polynomial"
    assert len(fit.curve.knots) == 2 * k + 2
    poly = np.polynomial.polynomial.Polynomial.fit(x, y, k)
    np.testing.assert_allclose(fit.curve(x), poly(x), rtol=0, atol=1e-10)
    assert abs(fit.rss - np.sum((poly(x) - y) ** 2)) <= 1e-9 * fit.rss


def test_never_nan_on_constant_data():
    x = np.linspace(0, 1, 30)
    fit = kw.fit.smooth_to_residual(np.full(30, 2.5), 1e-3, 3, parametrization=x, full_output=True)
    assert fit.reached == "polynomial"
    assert np.all(np.isfinite(fit.curve.control_points))
    np.testing.assert_allclose(fit.curve(x), 2.5, rtol=0, atol=1e-13)


# --- bad input: typed errors naming argument, rule and value -------------------------


@pytest.mark.parametrize(
    ("kwargs", "error", "argument", "rule"),
    [
        ({"s": -1.0}, ParameterError, "s", None),
        ({"s": float("nan")}, ParameterError, "s", "finite"),
        ({"s": 0.1, "degree": 0}, DegreeError, "degree", None),
        ({"s": 0.1, "max_knots": 5}, ParameterError, "max_knots", None),
        ({"s": 1e-12, "max_knots": 12}, ParameterError, "s", "reachable"),
    ],
)
def test_bad_input(kwargs, error, argument, rule):  # type: ignore[no-untyped-def]
    x, y = _signal("sine", 60)
    before = y.copy()
    with pytest.raises(error) as err:
        kw.fit.smooth_to_residual(y, parametrization=x, **kwargs)
    assert err.value.argument == argument
    if rule is not None:
        assert err.value.rule == rule
    np.testing.assert_array_equal(y, before)


def test_repeated_parameters_are_reported_not_nan():
    # Interpolation needs a knot between the copies of u = 0.5: no basis function can
    # take both values, so the least-squares system is singular there and says so.
    x = np.array([0.0, 0.25, 0.5, 0.5, 0.75, 1.0])
    y = np.array([0.0, 1.0, 0.0, 2.0, 1.0, 0.0])
    with pytest.raises(KnotError):
        kw.fit.smooth_to_residual(y, 0.0, 1, parametrization=x)
