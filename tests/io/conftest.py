"""Shared by the file-format tests: random curves of every kind the formats must carry
(degrees 1-7, clamped, periodic, rational, 2-D and 3-D) and a relative comparison."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from knotwork import NURBS, BSpline

DEGREES = range(1, 8)


def clamped_knots(rng: np.random.Generator, n: int, p: int) -> np.ndarray:
    inner = np.sort(rng.uniform(0, 1, n - p - 1))
    return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)]) * 3 - 1


def random_curves(seed: int, dim: int) -> Iterator[BSpline | NURBS]:
    """A clamped, a rational and a periodic (plain and rational) curve of each degree."""
    rng = np.random.default_rng(seed)
    for p in DEGREES:
        n = p + 1 + int(rng.integers(0, 5))
        pts = rng.uniform(-10, 10, (n, dim))
        t = clamped_knots(rng, n, p)
        yield BSpline(t, pts, p)
        yield NURBS(t, pts, p, weights=rng.uniform(0.3, 3, n))
        ring = rng.uniform(-10, 10, (p + 3, dim))
        yield BSpline.closed(ring, p)
        yield NURBS.closed(ring, p, weights=rng.uniform(0.3, 3, p + 3))


def close(a: np.ndarray, b: np.ndarray, rel: float = 1e-12) -> bool:
    scale = max(1.0, float(np.abs(b).max()))
    return bool(np.abs(np.asarray(a) - np.asarray(b)).max() <= rel * scale)


@pytest.fixture(name="random_curves")
def _random_curves() -> Any:
    return random_curves


@pytest.fixture(name="close")
def _close() -> Any:
    return close
