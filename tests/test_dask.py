"""knotwork.dask on a distributed.LocalCluster with worker processes.

The distributed results are held to the in-memory calls bit for bit (one parameter, one
answer: a chunk is a batch like any other) and to independent references: closed forms
and scipy's evaluator. Sizes stay small here; ``bench/dask_scale.py`` runs 1e8.
"""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import knotwork as kw
from knotwork import fit as kwfit
from knotwork.errors import ControlPointError, ParameterError, ShapeError

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")
kwd = pytest.importorskip("knotwork.dask")


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def _curves():
    rng = np.random.default_rng(20261222)
    b = kw.BSpline.clamped(rng.random((40, 3)), 3)
    return [
        kw.Bezier(rng.random((6, 2))),
        b,
        kw.NURBS(b.knots, b.control_points, rng.random(40) + 0.5, 3),
        kw.BSpline.clamped(rng.random(12), 2),  # scalar-valued
    ]


@pytest.mark.parametrize("curve", _curves(), ids=lambda c: type(c).__name__ + str(c.dim))
@pytest.mark.parametrize("nu", [0, 1, 3])
def test_evaluate_equals_the_in_memory_call_bit_for_bit(client, curve, nu):
    u = np.random.default_rng(nu).uniform(*curve.domain, 10_001)
    lazy = kwd.evaluate(curve, da.from_array(u, chunks=1_234), nu)
    got = client.compute(lazy).result()
    np.testing.assert_array_equal(got, curve(u, nu))


def test_evaluate_matches_scipy_and_a_closed_form_over_many_chunks(client):
    scipy = pytest.importorskip("scipy.interpolate")
    curve = _curves()[1]
    u = da.random.default_rng(3).uniform(*curve.domain, 200_000, chunks=20_000)
    theirs = scipy.BSpline(np.array(curve.knots), np.array(curve.control_points), 3)
    got, params = client.compute([kwd.evaluate(curve, u), u], sync=True)
    diff = np.abs(got - theirs(np.array(params)))  # scipy needs a writeable array
    assert diff.max() < 1e-14
    # x(u) = u^3 as a Bezier cubic: a reduction over 2e6 parameters, gathered as one number.
    cube = kw.Bezier([0.0, 0.0, 0.0, 1.0])
    v = da.linspace(0.0, 1.0, 2_000_001, chunks=250_000)
    worst = client.compute(abs(kwd.evaluate(cube, v) - v**3).max()).result()
    assert worst < 4e-16


def test_derivatives_equal_the_in_memory_call(client):
    for curve in _curves():
        u = np.linspace(*curve.domain, 997)
        got = client.compute(kwd.derivatives(curve, da.from_array(u, chunks=100), 3)).result()
        np.testing.assert_array_equal(got, curve.derivatives(u, 3))


def test_a_parameter_outside_the_domain_raises_the_typed_error_from_the_worker(client):
    curve = _curves()[1]
    end = curve.domain[1]
    lazy = kwd.evaluate(curve, da.from_array(np.array([0.5, end + 0.5]), chunks=1))
    with pytest.raises(kw.DomainError) as info:
        client.compute(lazy).result()
    assert info.value.argument == "u"
    outside = np.array([0.25, end + 0.25])
    wrapped = kwd.evaluate(curve, da.from_array(outside), extrapolate=True)
    np.testing.assert_array_equal(
        client.compute(wrapped).result(), curve(outside, extrapolate=True)
    )


def test_closest_points_equal_the_in_memory_call_and_a_closed_form(client):
    curve = _curves()[1]
    q = np.random.default_rng(5).random((600, 3))
    r = kwd.closest_point(curve, da.from_array(q, chunks=(77, 3)))
    u, point, distance = client.compute([r.u, r.point, r.distance], sync=True)
    ref = curve.closest_point(q)
    np.testing.assert_array_equal(u, ref.u)
    np.testing.assert_array_equal(point, ref.point)
    np.testing.assert_array_equal(distance, ref.distance)
    # A segment: the foot of the perpendicular, in closed form.
    segment = kw.Bezier([[1.0, 1.0], [4.0, 5.0]])
    r = kwd.closest_point(segment, da.from_array(np.array([[3.0, 0.0], [9.0, 5.0]]), chunks=1))
    np.testing.assert_allclose(r.u.compute(), [0.08, 1.0], atol=1e-15)
    np.testing.assert_allclose(r.distance.compute(), [2.2, 5.0], atol=1e-14)
    # A scalar curve 2u + u^2 (Bezier 0, 1, 3) meets 2 at u = sqrt(3) - 1.
    r = kwd.closest_point(kw.Bezier([0.0, 1.0, 3.0]), da.from_array(np.array([2.0])))
    np.testing.assert_allclose(r.u.compute(), [np.sqrt(3) - 1], rtol=1e-14)


def _noisy_points(m: int) -> np.ndarray:
    x = np.linspace(0, 1, m)
    rng = np.random.default_rng(m)
    return np.c_[np.sin(3 * x), np.cos(2 * x), x**3] + 1e-3 * rng.standard_normal((m, 3))


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"parametrization": "centripetal"},
        {"parametrization": "uniform", "fix_ends": False},
        {"weights": "random"},
    ],
    ids=["chord", "centripetal", "uniform-free-ends", "weighted"],
)
def test_fit_agrees_with_the_in_memory_least_squares(client, options):
    pts = _noisy_points(20_001)
    if options.get("weights") == "random":
        options = {"weights": np.random.default_rng(1).uniform(0.5, 2.0, len(pts))}
    lazy_options = {
        k: (da.from_array(v, chunks=3_000) if isinstance(v, np.ndarray) else v)
        for k, v in options.items()
    }
    got = kwd.fit(da.from_array(pts, chunks=(3_000, 3)), 40, **lazy_options)
    ref = kwfit.fit(pts, 40, **options)
    np.testing.assert_allclose(np.asarray(got.knots), np.asarray(ref.knots), atol=1e-14)
    scale = np.abs(ref.control_points).max()
    np.testing.assert_allclose(got.control_points, ref.control_points, atol=1e-12 * scale)


def test_fit_reproduces_a_spline_in_its_space_exactly_enough():
    # Data on a cubic B-spline, at given parameters and with its own knots: the fit is
    # that spline (a closed form of least squares: zero residual).
    spline = kw.BSpline.clamped(np.random.default_rng(9).random((12, 2)), 3)
    u = np.sort(np.random.default_rng(10).uniform(*spline.domain, 5_000))
    u[0], u[-1] = spline.domain
    got = kwd.fit(
        da.from_array(spline(u), chunks=(700, 2)),
        12,
        parametrization=da.from_array(u, chunks=700),
        knots=np.asarray(spline.knots),
    )
    np.testing.assert_allclose(got.control_points, spline.control_points, atol=1e-12)
    # Scalar data: a parabola over chord parameters (u = x^2 normalised) is the line u.
    x = np.linspace(0, 1, 5_001)
    line = kwd.fit(da.from_array(x**2, chunks=1_000), 8)
    assert abs(float(line(0.5)) - 0.5) < 1e-12


def test_fit_refuses_bad_input_with_typed_errors():
    pts = da.from_array(_noisy_points(100), chunks=(30, 3))
    with pytest.raises(ControlPointError) as info:
        kwd.fit(pts, 101)
    assert (info.value.argument, info.value.rule, info.value.value) == ("n_control", "range", 101)
    with pytest.raises(ParameterError) as info:
        kwd.fit(pts, 10, parametrization="chordal")
    assert info.value.rule == "known_name"
    with pytest.raises(ShapeError) as info:
        kwd.fit(pts, 10, weights=da.ones(99))
    assert info.value.argument == "weights"
    with pytest.raises(ShapeError) as info:
        kwd.fit(da.from_array(np.ones((10, 2)) * (1 + 1j)), 4)
    assert info.value.rule == "real_numbers"
    # Knots with a span that holds no data: a singular system, said so.
    u = da.from_array(np.linspace(0.0, 0.4, 100), chunks=30)
    with pytest.raises(ParameterError) as info:
        kwd.fit(pts, 6, parametrization=u, knots=[0, 0, 0, 0, 0.5, 0.7, 1, 1, 1, 1])
    assert info.value.rule == "well_conditioned"


def test_the_curve_enters_the_graph_once():
    big = kw.BSpline.clamped(np.random.default_rng(2).random((20_000, 3)), 3)
    lazy = kwd.evaluate(big, da.linspace(0, 1, 1_000_000, chunks=10_000))
    assert lazy.numblocks[0] == 100
    graph = pickle.dumps(dict(lazy.__dask_graph__()))
    assert len(graph) < 1.5 * len(pickle.dumps(big))  # not 100 copies


@pytest.mark.parametrize("n", [8, 30, 1_000, 100_000])
def test_curves_pickle_to_at_most_twice_their_control_data(n):
    rng = np.random.default_rng(n)
    b = kw.BSpline.clamped(rng.random((n, 3)), 3)
    curves = [b, kw.NURBS(b.knots, b.control_points, rng.random(n) + 0.5, 3)]
    if n <= 1_000:
        curves.append(kw.Bezier(rng.random((n, 3))))
    for curve in curves:
        data = sum(
            np.asarray(getattr(curve, name)).nbytes
            for name in ("control_points", "knots", "weights")
            if hasattr(curve, name)
        )
        size = len(pickle.dumps(curve))
        assert size <= 2 * data, (type(curve).__name__, n, size, data)
        assert pickle.loads(pickle.dumps(curve)) == curve


def _fresh(code: str) -> str:
    """What ``code`` prints in a fresh interpreter importing the knotwork under test."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(kw.__file__).resolve().parents[1]  # source tree or site-packages
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env={"PYTHONPATH": str(root)}
    )
    assert out.returncode == 0, out.stderr
    return out.stdout.strip()


def test_dask_is_imported_only_when_used_and_its_absence_names_the_extra():
    assert _fresh("import sys, knotwork, knotwork.dask; print('dask' in sys.modules)") == "False"
    code = (
        "import sys; sys.modules['dask'] = None; sys.modules['dask.array'] = None\n"
        "import knotwork, knotwork.dask\n"
        "try:\n"
        "    knotwork.dask.evaluate(knotwork.Bezier([[0, 0], [1, 1]]), [0.5])\n"
        "except ImportError as e:\n"
        "    print(e)\n"
    )
    assert 'pip install "knotwork[dask]"' in _fresh(code)
