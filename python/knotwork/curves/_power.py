"""Piecewise polynomials in the power basis as Bernstein pieces (no peer needed).

A piece ``sum_j c_j (u - x_i)^j`` on ``[x_i, x_{i+1}]`` of width ``h`` is, in the local
``t = (u - x_i) / h``, ``sum_j a_j t^j`` with ``a_j = c_j h^j``; its Bernstein
coefficients are ``b_r = sum_{j <= r} C(r, j) / C(k, j) a_j`` (Farin, *Curves and
Surfaces for CAGD*, 5th ed., section 6.3, the monomial-to-Bernstein conversion; scipy's
``BPoly.from_power_basis`` computes the same sums).
"""

from __future__ import annotations

from math import comb

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats, as_float_array
from ..errors import KnotError, ShapeError


def _conversion(k: int) -> Floats:
    """``M[r, j] = C(r, j) / C(k, j)`` for ``j <= r`` (0 above the diagonal)."""
    m = np.zeros((k + 1, k + 1))
    for r in range(k + 1):
        for j in range(r + 1):
            m[r, j] = comb(r, j) / comb(k, j)
    return m


def bernstein_pieces(c: ArrayLike, x: ArrayLike) -> tuple[Floats, Floats, int]:
    """``(knots, control_points, degree)`` of the B-spline equal to the piecewise
    polynomial with coefficients ``c`` (scipy's ``PPoly`` layout: ``(k + 1, m)`` or
    ``(k + 1, m, dim)``, the highest power first, in powers of ``u - x[i]``) on the
    breakpoints ``x`` (``m + 1``, increasing): each breakpoint ``k + 1`` times, the
    pieces' Bernstein coefficients one after the other."""
    coef = as_float_array(c, "c", ShapeError)
    if coef.ndim not in (2, 3) or coef.shape[0] == 0 or coef.shape[1] == 0:
        raise ShapeError(
            f"c must have shape (k + 1, m) or (k + 1, m, dim) with k + 1, m >= 1, got {coef.shape}",
            argument="c",
            rule="shape",
            value=coef.shape,
        )
    breaks = as_float_array(x, "x", KnotError)
    k, m = coef.shape[0] - 1, coef.shape[1]
    if breaks.shape != (m + 1,):
        raise ShapeError(
            f"x must hold m + 1 = {m + 1} breakpoints for c of shape {coef.shape}, got "
            f"shape {breaks.shape}",
            argument="x",
            rule="shape",
            value=breaks.shape,
        )
    h = np.diff(breaks)
    if not np.all(np.isfinite(breaks)) or not np.all(h > 0):
        raise KnotError(
            f"x must be finite and increasing (x[0] < x[1] < ...), got {breaks[:4].tolist()}...",
            argument="x",
            rule="increasing",
            value=tuple(float(v) for v in breaks[:4]),
        )
    ascending = coef[::-1]  # a_j of (u - x_i)^j
    scale = h[np.newaxis, :] ** np.arange(k + 1)[:, np.newaxis]  # h_i^j
    local = ascending * scale.reshape(scale.shape + (1,) * (coef.ndim - 2))
    points = np.tensordot(_conversion(k), local, axes=(1, 0))  # (k + 1, m, ...)
    flat = np.swapaxes(points, 0, 1).reshape((k + 1) * m, *coef.shape[2:])
    return np.repeat(breaks, k + 1), np.ascontiguousarray(flat), k
