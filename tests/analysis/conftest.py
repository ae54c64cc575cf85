"""Random splines for the analysis tests, shared as a fixture.

Each comes from a seeded generator, so a failure names a reproducible case: knot
vectors with repeated knots (multiplicity up to ``degree + 1`` at the ends and inside,
so some are clamped, some unclamped, some discontinuous), integer or non-uniform,
shifted and scaled knots, and coefficients of random size.
"""

from __future__ import annotations

from typing import Callable

import numpy as np
import pytest

RandomSpline = Callable[[np.random.Generator, int, int], tuple[np.ndarray, np.ndarray]]


def _multiplicities(rng: np.random.Generator, total: int, p: int) -> list[int]:
    """Knot multiplicities summing to ``total``: the ends 1..p+1 (both p+1, clamped,
    three times in ten), inside simple or repeated up to p+1 at a random rate."""
    ends = [p + 1, p + 1] if rng.random() < 0.3 else list(rng.integers(1, p + 2, size=2))
    rate = rng.random()
    inner: list[int] = []
    while sum(inner) < total - sum(ends):
        repeat = p > 0 and rng.random() < rate
        inner.append(int(rng.integers(2, p + 2)) if repeat else 1)
    inner[-1:] = [inner[-1] - (sum(inner) - (total - sum(ends)))] if inner else []
    return [int(ends[0]), *[r for r in inner if r > 0], int(ends[1])]


def random_spline(rng: np.random.Generator, p: int, dim: int) -> tuple[np.ndarray, np.ndarray]:
    """``(knots, coefficients)`` of a random spline of degree ``p``; ``dim = 0``: scalar."""
    while True:
        n = p + 1 + int(rng.integers(0, 9))
        mults = _multiplicities(rng, n + p + 1, p)
        if rng.integers(3) == 0:
            values = np.arange(len(mults), dtype=float)
        else:
            gaps = rng.uniform(0.05, 1.0, len(mults) - 1)
            values = np.concatenate([[0.0], np.cumsum(gaps)])
            values = values * 10.0 ** rng.uniform(-1, 1) + rng.uniform(-10, 10)
        knots = np.repeat(values, mults)
        if knots[p] < knots[n]:
            break
    shape = (n,) if dim == 0 else (n, dim)
    return knots, rng.normal(size=shape) * 10.0 ** rng.uniform(-3, 3)


@pytest.fixture
def spline() -> RandomSpline:
    """The random spline factory: ``spline(rng, degree, dim)``."""
    return random_spline
