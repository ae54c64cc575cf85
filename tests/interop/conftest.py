"""Curves that every peer's tests convert: degrees 1 to 7, clamped, unclamped, closed
(with multiplicities at the seam too) and rational, in 2-D and 3-D, drawn from a seeded
generator (the same curves every run)."""

from __future__ import annotations

from typing import Callable

import numpy as np
import pytest

import knotwork as kw


def closed_knots(period: list[float], T: float, p: int, copy: int) -> np.ndarray:
    """A closed curve's whole knots: the knots of one period (``period[0] == 0``)
    continued by ``T``, read so that ``t[p]`` is copy ``copy`` of the first knot."""
    n_unique = len(period)
    start = copy - p
    i = np.arange(start, start + n_unique + 2 * p + 1)
    return np.asarray(period)[i % n_unique] + (i // n_unique) * T


def _closed(rng: np.random.Generator, p: int, dim: int, mult: int, copy: int) -> kw.BSpline:
    n_unique = p + 3
    inner = np.sort(rng.uniform(0.5, 9.5, n_unique - mult))
    if p >= 2:
        inner[1] = inner[0]  # an interior knot of multiplicity 2
    period = [0.0] * mult + inner.tolist()
    t = closed_knots(period, 10.0, p, copy)
    q = rng.normal(size=(n_unique, dim))
    return kw.BSpline(t, q[np.arange(n_unique + p) % n_unique], p, periodic=True)


def _polynomial(rng: np.random.Generator, dim: int) -> list[kw.BSpline]:
    out = []
    for p in range(1, 8):
        n = p + 1 + int(rng.integers(0, 5))
        pts = rng.normal(size=(n, dim)) * 10
        out.append(kw.BSpline.clamped(pts, p, domain=(-1.5, 2.25)))
        out.append(kw.BSpline.unclamped(pts, p))
        inner = np.sort(rng.uniform(0, 1, n - p - 1))
        if len(inner) >= 2 and p >= 2:
            inner[1] = inner[0]  # an interior knot of multiplicity 2
        t = np.concatenate([[0.0] * (p + 1), inner, [1.0] * (p + 1)])
        out.append(kw.BSpline(t, pts, p))
        wild = np.sort(rng.uniform(-3, 3, n + p + 1))
        out.append(kw.BSpline(wild, pts, p))  # unclamped, non-uniform
        out.append(kw.BSpline.closed(pts, p))
        out.append(_closed(rng, p, dim, mult=1, copy=0))
        out.append(_closed(rng, p, dim, mult=min(2, p), copy=0))
        out.append(_closed(rng, p, dim, mult=min(2, p), copy=min(2, p) - 1))
    return out


def _rational(rng: np.random.Generator, curves: list[kw.BSpline]) -> list[kw.NURBS]:
    out = []
    for c in curves:
        n, p = c.n_control, c.degree
        w = rng.uniform(0.25, 4, n)
        if c.periodic:
            w[n - p :] = w[:p]
        out.append(kw.NURBS.from_bspline(c, w))
    return out


def make_curves(dim: int, seed: int = 12) -> dict[str, list[kw.Curve]]:
    rng = np.random.default_rng(seed)
    splines = _polynomial(rng, dim)
    beziers = [kw.Bezier(rng.normal(size=(p + 1, dim))) for p in range(1, 8)]
    return {"bspline": splines, "nurbs": _rational(rng, splines), "bezier": beziers}


@pytest.fixture(scope="session", params=[2, 3], ids=["2d", "3d"])
def curves(request: pytest.FixtureRequest) -> dict[str, list[kw.Curve]]:
    return make_curves(request.param)


def _parameters(curve: kw.Curve, count: int = 41) -> np.ndarray:
    """Many parameters of the domain and every knot in it."""
    a, b = curve.domain
    u = np.linspace(a, b, count)
    knots = np.asarray(getattr(curve, "knots", []))
    return np.unique(np.concatenate([u, knots[(knots >= a) & (knots <= b)]]))


def _scale(curve: kw.Curve) -> float:
    """The size that agreement is relative to: the largest coordinate, at least 1."""
    return float(max(1.0, np.abs(curve.control_points).max()))


@pytest.fixture(scope="session")
def parameters() -> Callable[..., np.ndarray]:
    return _parameters


@pytest.fixture(scope="session")
def scale() -> Callable[[kw.Curve], float]:
    return _scale
