"""Surfaces against Splipy's own evaluator and derivatives (SINTEF's splipy, a peer of
the ``test`` extra), polynomial and rational, to 1e-12 relative."""

from __future__ import annotations

import numpy as np
import pytest

import knotwork as kw

splipy = pytest.importorskip("splipy")
RNG = np.random.default_rng(1101)


def knots(n: int, p: int) -> list[float]:
    return [0.0] * (p + 1) + np.sort(RNG.uniform(0, 1, n - p - 1)).tolist() + [1.0] * (p + 1)


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("p", "q"), [(1, 2), (3, 3), (4, 2)])
def test_points_and_partials_match_splipy(p: int, q: int, rational: bool) -> None:
    n_u, n_v = p + 3, q + 4
    ku, kv = knots(n_u, p), knots(n_v, q)
    net = RNG.uniform(-1, 1, (n_u, n_v, 3))
    w = RNG.uniform(0.4, 2.0, (n_u, n_v)) if rational else np.ones((n_u, n_v))
    ours = (
        kw.NURBSSurface(ku, kv, net, p, q, weights=w)
        if rational
        else kw.BSplineSurface(ku, kv, net, p, q)
    )
    # splipy orders the net with u fastest, rational points in projective form (w P, w).
    pts = np.concatenate([net * w[..., None], w[..., None]], axis=2) if rational else net
    flat = pts.transpose(1, 0, 2).reshape(n_u * n_v, -1)
    theirs = splipy.Surface(
        splipy.BSplineBasis(p + 1, ku), splipy.BSplineBasis(q + 1, kv), flat, rational=rational
    )
    u, v = RNG.uniform(0, 1, 9), RNG.uniform(0, 1, 7)
    d = ours.derivatives(u, v, 2)
    scale = max(1.0, float(np.max(np.abs(d))))
    for k, m in [(0, 0), (1, 0), (0, 1), (1, 1), (2, 0), (0, 2)]:
        want = theirs.derivative(u, v, d=(k, m)) if (k, m) != (0, 0) else theirs(u, v)
        assert np.max(np.abs(d[k, m] - want)) <= 1e-12 * scale, (k, m)
