"""Queries of a surface: :meth:`closest_point` (point inversion, The NURBS Book, 6.1,
eqs. (6.6)-(6.8))."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._arrays import Floats, as_float_array, as_scalar, shape_error
from ..errors import ParameterError, ShapeError

__all__ = ["SurfaceClosestPoint", "closest_point"]

# Newton steps at most; it converges quadratically from the per-span starts.
_MAX_STEPS = 64
# Queries handled together (bounds the (queries x samples) distance table).
_BATCH = 64
# Patches Newton starts in per query, at most.
_STARTS = 16
# Halvings of a step that moves away from the query.
_HALVINGS = 6


class SurfaceClosestPoint(NamedTuple):
    """The closest point ``S(u, v)`` of a surface to each query, in the queries' shape."""

    u: Floats
    v: Floats
    point: Floats
    distance: Floats


def _cells(knots: Floats, degree: int, n: int, per_span: int) -> tuple[Floats, Floats]:
    """The non-empty knot spans' first control index (``span - degree``) and
    ``per_span`` parameters inside each span, at the centres of equal cells: none on a
    span's end, where a collapsed edge (a sphere's pole) would give Newton a singular
    start. Samples ``(spans, per_span)``."""
    spans = [i for i in range(degree, n) if knots[i + 1] > knots[i]]
    inner = (np.arange(per_span) + 0.5) / per_span
    lo, hi = knots[spans], knots[np.array(spans) + 1]
    return np.array(spans) - degree, lo[:, None] + inner * (hi - lo)[:, None]


def closest_point(surface: Any, points: ArrayLike, tol: float = 1e-12) -> SurfaceClosestPoint:
    """See :meth:`knotwork.surfaces.Surface.closest_point`."""
    dim = surface.dim
    q = as_float_array(points, "points", ShapeError)
    if surface._scalar:
        q = q[..., None]
    if q.ndim == 0 or q.shape[-1] != dim:
        raise shape_error("points", f"(..., {dim}): points of the surface's dimension", q.shape)
    if not np.all(np.isfinite(q)):
        raise ParameterError("points must be finite", argument="points", rule="finite")
    eps = as_scalar(tol, "tol")
    if not eps >= 0 or not np.isfinite(eps):
        raise ParameterError(
            f"tol must be non-negative and finite, got {eps}",
            argument="tol",
            rule="non_negative",
            value=eps,
        )
    shape = q.shape[:-1]
    flat = q.reshape(-1, dim)
    patches = _Patches(surface)
    out_u, out_v = np.empty(len(flat)), np.empty(len(flat))
    for start in range(0, len(flat), _BATCH):
        part = flat[start : start + _BATCH]
        u0, v0 = patches.starts(part)
        u1, v1 = _newton(surface, part, u0, v0, eps, (surface.domain_u, surface.domain_v))
        out_u[start : start + _BATCH], out_v[start : start + _BATCH] = u1, v1
    pts = np.asarray(surface(out_u, out_v, grid=False)).reshape(len(flat), dim)
    dist = np.linalg.norm(pts - flat, axis=1)
    point = pts.reshape((*shape, dim))
    return SurfaceClosestPoint(
        out_u.reshape(shape),
        out_v.reshape(shape),
        point[..., 0] if surface._scalar else point,
        dist.reshape(shape),
    )


class _Patches:
    """The knot-span patches of a surface: samples inside each, and the box of the
    control points each depends on (the patch lies in their convex hull, weights
    being positive), a lower bound of any distance to the patch."""

    def __init__(self, surface: Any) -> None:
        n_u, n_v = surface.shape
        p, q = surface.degree
        first_u, self.su = _cells(np.asarray(surface.knots_u), p, n_u, 2 * p + 3)
        first_v, self.sv = _cells(np.asarray(surface.knots_v), q, n_v, 2 * q + 3)
        dim = surface.dim
        values = surface(self.su.reshape(-1), self.sv.reshape(-1))
        self.grid = np.asarray(values).reshape(*self.su.shape, *self.sv.shape, dim)
        net = np.asarray(surface._net)
        lo = np.empty((len(first_u), len(first_v), dim))
        hi = np.empty_like(lo)
        for i, a in enumerate(first_u):
            for j, b in enumerate(first_v):
                block = net[a : a + p + 1, b : b + q + 1].reshape(-1, dim)
                lo[i, j], hi[i, j] = block.min(axis=0), block.max(axis=0)
        self.lo, self.hi = lo.reshape(-1, dim), hi.reshape(-1, dim)
        # The edges of an open direction: a minimum there is no stationary point of
        # the distance, so no interior start need lead to it; each edge gets a start.
        self.edges = []
        (a, b), (c, d) = surface.domain_u, surface.domain_v
        all_u, all_v = self.su.reshape(-1), self.sv.reshape(-1)
        if not surface.periodic_u:
            for t in (a, b):
                line = np.asarray(surface(np.array([t]), all_v)).reshape(len(all_v), dim)
                self.edges.append((np.full(len(all_v), t), all_v, line))
        if not surface.periodic_v:
            for t in (c, d):
                line = np.asarray(surface(all_u, np.array([t]))).reshape(len(all_u), dim)
                self.edges.append((all_u, np.full(len(all_u), t), line))

    def starts(self, part: Floats) -> tuple[Floats, Floats]:
        """Starts ``(m, k)``: the nearest sample of each patch that may hold a nearer
        point than the nearest sample of all (at most ``_STARTS`` patches, nearest
        boxes first; the nearest sample of all where fewer patches qualify), and the
        nearest sample of each edge of the domain."""
        cu, pu, cv, pv, dim = self.grid.shape
        cells = self.grid.transpose(0, 2, 1, 3, 4).reshape(cu * cv, pu * pv, dim)
        d2 = ((cells[None] - part[:, None, None, :]) ** 2).sum(axis=3)  # (m, cells, samples)
        inner = np.argmin(d2, axis=2)  # each cell's nearest sample
        best_d2 = np.take_along_axis(d2, inner[..., None], axis=2)[..., 0]
        gap = np.maximum(self.lo[None] - part[:, None], 0) + np.maximum(
            part[:, None] - self.hi[None], 0
        )
        bound = (gap**2).sum(axis=2)  # (m, cells): no point of the patch is nearer
        upper = best_d2.min(axis=1)
        order = np.argsort(bound, axis=1)[:, :_STARTS]
        useful = np.take_along_axis(bound, order, axis=1) <= upper[:, None]
        overall = np.argmin(best_d2, axis=1)
        chosen = np.where(useful, order, overall[:, None])
        sample = np.take_along_axis(inner, chosen, axis=1)
        iu, iv = chosen // cv, chosen % cv
        ku, kv = sample // pv, sample % pv
        us, vs = [self.su[iu, ku]], [self.sv[iv, kv]]
        for eu, ev, line in self.edges:
            nearest = np.argmin(((line[None] - part[:, None]) ** 2).sum(axis=2), axis=1)
            us.append(eu[nearest][:, None])
            vs.append(ev[nearest][:, None])
        return np.concatenate(us, axis=1), np.concatenate(vs, axis=1)


def _newton(
    surface: Any,
    part: Floats,
    u0: Floats,
    v0: Floats,
    tol: float,
    domain: tuple[tuple[float, float], tuple[float, float]],
) -> tuple[Floats, Floats]:
    """Newton's iteration on ``f = S_u . r = 0``, ``g = S_v . r = 0``, ``r = S - P``
    (The NURBS Book, eqs. (6.6)-(6.7)), from every start, clamped to the domain (a
    closed direction wraps). A step that would move away from the query is halved
    (up to ``_HALVINGS`` times), so that a start far from its minimum cannot wander
    off; the nearest point reached over all of a query's starts is returned."""
    (a, b), (c, d) = domain
    m, k = u0.shape
    p = np.repeat(part, k, axis=0)
    u, v = u0.reshape(-1).copy(), v0.reshape(-1).copy()
    dist = _distance(surface, u, v, p)
    # A step may leave the distance larger by rounding alone: near the minimum the
    # distance changes by the square of the step, below float64's resolution.
    slack = 1e-13 * (1.0 + dist + np.linalg.norm(p, axis=1))
    active = np.ones(len(u), dtype=bool)
    for _ in range(_MAX_STEPS):
        idx = np.nonzero(active)[0]
        if len(idx) == 0:
            break
        du, dv, su, sv, ok, gu, gv = _step(surface, u[idx], v[idx], p[idx], ((a, b), (c, d)))
        nu, nv, nd, worse = _halved(surface, u[idx], v[idx], du, dv, p[idx], dist[idx] + slack[idx])
        if worse.any():
            # Newton's direction climbs where the distance is not convex there: a
            # scaled steepest descent step instead (the Gauss-Newton diagonal).
            gu2, gv2, nd2, worse2 = _halved(
                surface, u[idx], v[idx], gu, gv, p[idx], dist[idx] + slack[idx]
            )
            swap = worse & ~worse2
            nu, nv, nd = np.where(swap, gu2, nu), np.where(swap, gv2, nv), np.where(swap, nd2, nd)
            worse = worse & worse2
        keep = ~worse
        move = np.linalg.norm((nu - u[idx])[:, None] * su + (nv - v[idx])[:, None] * sv, axis=1)
        u[idx] = np.where(keep, nu, u[idx])
        v[idx] = np.where(keep, nv, v[idx])
        dist[idx] = np.where(keep, nd, dist[idx])
        active[idx[(move <= tol) | ~ok | ~keep]] = False
    best = np.argmin(dist.reshape(m, k), axis=1)
    rows = np.arange(m)
    return u.reshape(m, k)[rows, best], v.reshape(m, k)[rows, best]


def _halved(
    surface: Any, u: Floats, v: Floats, du: Floats, dv: Floats, p: Floats, limit: Floats
) -> tuple[Floats, Floats, Floats, NDArray[np.bool_]]:
    """The step ``(du, dv)`` from ``(u, v)``, clamped to the domain, halved until the
    distance is at most ``limit`` (``_HALVINGS`` times at most): the new parameters,
    their distances, and where no step got there."""
    (a, b), (c, d) = surface.domain_u, surface.domain_v
    scale = np.ones(len(u))
    for _ in range(_HALVINGS):
        nu = _clamp(surface, u + scale * du, a, b, "u")
        nv = _clamp(surface, v + scale * dv, c, d, "v")
        nd = _distance(surface, nu, nv, p)
        worse = nd > limit
        if not worse.any():
            break
        scale = np.where(worse, scale / 2, scale)
    return nu, nv, nd, worse


def _distance(surface: Any, u: Floats, v: Floats, p: Floats) -> Floats:
    pts = np.asarray(surface(u, v, grid=False)).reshape(len(u), -1)
    return np.asarray(np.linalg.norm(pts - p, axis=1))


def _step(
    surface: Any,
    u: Floats,
    v: Floats,
    p: Floats,
    domain: tuple[tuple[float, float], tuple[float, float]],
) -> tuple[Floats, Floats, Floats, Floats, NDArray[np.bool_], Floats, Floats]:
    """Newton's step ``(du, dv)`` of eq. (6.7) at each ``(u, v)``, the tangents there,
    where a step is defined, and the steepest descent step scaled by ``|S_u|^2``,
    ``|S_v|^2``. On an edge of the domain whose step points outwards
    that parameter stays and the other takes the edge curve's own Newton step
    (``dv = -g / J_vv``): the minimum along the edge; at a corner both stay."""
    der = surface.derivatives(u, v, 2, grid=False)
    if der.ndim == 3:  # a scalar surface
        der = der[..., None]
    s, su, sv = der[0, 0], der[1, 0], der[0, 1]
    suu, suv, svv = der[2, 0], der[1, 1], der[0, 2]
    r = s - p
    f, g = (su * r).sum(1), (sv * r).sum(1)
    j11 = (su * su).sum(1) + (r * suu).sum(1)
    j12 = (su * sv).sum(1) + (r * suv).sum(1)
    j22 = (sv * sv).sum(1) + (r * svv).sum(1)
    det = j11 * j22 - j12 * j12
    ok = det != 0
    safe = np.where(ok, det, 1.0)
    du = np.where(ok, -(j22 * f - j12 * g) / safe, 0.0)
    dv = np.where(ok, -(j11 * g - j12 * f) / safe, 0.0)
    (a, b), (c, d) = domain
    # (A closed direction has no edge: it wraps.)
    held_u = (((u <= a) & (du < 0)) | ((u >= b) & (du > 0))) & (not surface.periodic_u)
    held_v = (((v <= c) & (dv < 0)) | ((v >= d) & (dv > 0))) & (not surface.periodic_v)
    along_v = held_u & ~held_v & (j22 > 0)
    along_u = held_v & ~held_u & (j11 > 0)
    du = np.where(held_u, 0.0, np.where(along_u, -f / np.where(along_u, j11, 1.0), du))
    dv = np.where(held_v, 0.0, np.where(along_v, -g / np.where(along_v, j22, 1.0), dv))
    ok = (ok | along_u | along_v) & ~(held_u & held_v)
    gu = -f / np.where((su * su).sum(1) > 0, (su * su).sum(1), 1.0)
    gv = -g / np.where((sv * sv).sum(1) > 0, (sv * sv).sum(1), 1.0)
    gu, gv = np.where(held_u, 0.0, gu), np.where(held_v, 0.0, gv)
    # Where Newton's system is singular (a pole), the descent step is the step.
    du, dv = np.where(ok, du, gu), np.where(ok, dv, gv)
    return du, dv, su, sv, ok | (gu != 0) | (gv != 0), gu, gv


def _clamp(surface: Any, t: Floats, lo: float, hi: float, d: str) -> Floats:
    closed = surface.periodic_u if d == "u" else surface.periodic_v
    if closed:
        return lo + np.mod(t - lo, hi - lo)
    return np.clip(t, lo, hi)
