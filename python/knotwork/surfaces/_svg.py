"""A small SVG picture of a surface for Jupyter (``_repr_svg_``): isoparametric lines
and the control net, in an isometric view for 3-d surfaces (the plane for 2-d ones;
a scalar surface is drawn as the graph ``(u, v, S(u, v))``)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .._arrays import Floats

WIDTH, HEIGHT, MARGIN = 320, 240, 12
_COS, _SIN = np.cos(np.pi / 6), np.sin(np.pi / 6)


def _view(points: Floats) -> Floats:
    """``(..., dim)`` points as ``(..., 2)`` picture coordinates (y up, unscaled)."""
    if points.shape[-1] == 2:
        return points
    x, y, z = points[..., 0], points[..., 1], points[..., 2]
    return np.stack([(x - y) * _COS, z + (x + y) * _SIN], axis=-1)


def _graph(surface: Any, u: Floats, v: Floats, values: Floats) -> Floats:
    """A scalar surface's values as the points ``(u, v, S)``."""
    uu, vv = np.meshgrid(u, v, indexing="ij")
    return np.stack([uu, vv, values], axis=-1)


def surface_svg(surface: Any, lines: int = 9, samples: int = 48) -> str:
    """The SVG text of ``surface``: ``lines`` isocurves each way and its control net."""
    (a, b), (c, d) = surface.domain_u, surface.domain_v
    u, v = np.linspace(a, b, samples), np.linspace(c, d, samples)
    iso_u, iso_v = np.linspace(a, b, lines), np.linspace(c, d, lines)
    net = np.asarray(surface.control_net, dtype=float)
    rows, cols = surface(iso_u, v), surface(u, iso_v)
    if surface.dim == 1:
        rows, cols = _graph(surface, iso_u, v, rows), _graph(surface, u, iso_v, cols)
        shape = net.shape
        gu = np.linspace(a, b, shape[0])
        gv = np.linspace(c, d, shape[1])
        net = _graph(surface, gu, gv, net)
    pictures = [_view(rows), np.swapaxes(_view(cols), 0, 1), _view(net)]
    flat = np.concatenate([p.reshape(-1, 2) for p in pictures])
    lo, hi = flat.min(axis=0), flat.max(axis=0)
    size = np.where(hi - lo > 0, hi - lo, 1.0)
    scale = min((WIDTH - 2 * MARGIN) / size[0], (HEIGHT - 2 * MARGIN) / size[1])
    centre = (lo + hi) / 2

    def path(line: Floats) -> str:
        x = WIDTH / 2 + (line[:, 0] - centre[0]) * scale
        y = HEIGHT / 2 - (line[:, 1] - centre[1]) * scale
        return " ".join(f"{p:.2f},{q:.2f}" for p, q in zip(x, y))

    def polylines(lines: Floats, style: str) -> str:
        return "".join(f'<polyline points="{path(line)}" {style}/>' for line in lines)

    iso = 'fill="none" stroke="#1f5fbf" stroke-width="1.2"'
    dashed = 'fill="none" stroke="#999" stroke-dasharray="3 3"'
    net_view = pictures[2]
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
        f'viewBox="0 0 {WIDTH} {HEIGHT}">'
        f"{polylines(net_view, dashed)}{polylines(np.swapaxes(net_view, 0, 1), dashed)}"
        f"{polylines(pictures[0], iso)}{polylines(pictures[1], iso)}</svg>"
    )
