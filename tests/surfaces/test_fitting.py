"""Grid interpolation (A9.4) and least squares against independent references: the
data themselves, a bicubic polynomial reproduced exactly, and the Kronecker-product
least squares solved by numpy on a design matrix of naive Cox-de Boor values."""

from __future__ import annotations

import numpy as np
import pytest
from tests.naive import cox_de_boor

import knotwork as kw
from knotwork import surfaces as ks

RNG = np.random.default_rng(94)


def grid(n_u: int, n_v: int) -> np.ndarray:
    x, y = np.meshgrid(np.linspace(0, 2, n_u), np.linspace(-1, 1, n_v), indexing="ij")
    return np.stack([x, y, np.sin(2 * x) * np.cos(y) + 0.1 * x * y], axis=-1)


@pytest.mark.parametrize("parametrization", ["chord", "centripetal", "uniform"])
@pytest.mark.parametrize(("p", "q"), [(1, 1), (2, 3), (3, 3)])
def test_interpolation_passes_through_every_point(p: int, q: int, parametrization: str) -> None:
    data = grid(7, 6) + RNG.uniform(-0.05, 0.05, (7, 6, 3))
    s = ks.interpolate_grid(data, p, q, parametrization=parametrization)  # type: ignore[arg-type]
    u, v = ks.grid_parameters(data, parametrization)  # type: ignore[arg-type]
    assert s.degree == (p, q) and s.domain_u == (0.0, 1.0)
    assert np.allclose(s(u, v), data, rtol=0, atol=1e-13)


def test_interpolation_reproduces_a_bicubic_polynomial() -> None:
    # Uniform parameters on a uniform grid: z = f(x, y) with f bicubic is a cubic
    # B-spline surface, so the interpolant is f itself between the data too.
    x, y = np.linspace(0, 1, 6), np.linspace(0, 1, 5)

    def f(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return 1 + a - 2 * a**3 * b + 3 * a * b**2 - b**3 + a**2 * b**3

    data = np.stack([*np.meshgrid(x, y, indexing="ij"), f(*np.meshgrid(x, y, indexing="ij"))], -1)
    s = ks.interpolate_grid(data, 3, 3, parametrization="uniform")
    t = np.linspace(0, 1, 23)
    xs, ys = np.meshgrid(t, t, indexing="ij")
    assert np.allclose(s(t, t)[..., 2], f(xs, ys), rtol=0, atol=1e-13)
    assert np.allclose(s(t, t)[..., 0], xs, rtol=0, atol=1e-14)


def test_least_squares_is_the_kronecker_solution() -> None:
    data = grid(14, 11) + RNG.uniform(-0.05, 0.05, (14, 11, 3))
    s = ks.fit_grid(data, 6, 5, 3, 2)
    u, v = ks.grid_parameters(data)
    bu = np.array([[cox_de_boor(s.knots_u, i, 3, t) for i in range(6)] for t in u])
    bv = np.array([[cox_de_boor(s.knots_v, j, 2, t) for j in range(5)] for t in v])
    design = np.kron(bu, bv)  # rows (k, l), columns (i, j)
    solution, *_ = np.linalg.lstsq(design, data.reshape(-1, 3), rcond=None)
    assert np.allclose(s.control_net, solution.reshape(6, 5, 3), rtol=0, atol=1e-11)
    corners = ks.fit_grid(data, 6, 5, fix_ends=True)
    assert np.allclose(corners(0.0, 0.0), data[0, 0], atol=1e-13)
    assert np.allclose(corners(1.0, 1.0), data[-1, -1], atol=1e-13)


def test_a_pole_row_is_left_out_of_the_parameters() -> None:
    s = ks.sphere([0, 0, 0], 1.0)
    data = s(np.linspace(0, 1, 9), np.linspace(0, 1, 8))  # rows 0 and 8 are the poles
    u, v = ks.grid_parameters(data)
    assert np.all(np.diff(u) > 0) and np.all(np.diff(v) > 0)
    fitted = ks.interpolate_grid(data, 3, 3)
    assert np.allclose(fitted(u, v), data, rtol=0, atol=1e-13)


@pytest.mark.parametrize(
    ("points", "argument", "rule"),
    [
        (np.zeros((5, 3)), "points", "shape"),
        (np.zeros((1, 4, 3)), "points", "shape"),
        (np.zeros((4, 4, 3)), "points", "not_coincident"),
        (np.where(np.arange(48).reshape(4, 4, 3) == 7, np.nan, 1.0), "points", "finite"),
    ],
)
def test_hostile_grids(points: np.ndarray, argument: str, rule: str) -> None:
    with pytest.raises(kw.CurveError) as info:
        ks.interpolate_grid(points)
    assert (info.value.argument, info.value.rule) == (argument, rule), str(info.value)
