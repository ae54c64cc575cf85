"""A small SVG picture of a curve, for Jupyter's rich display (``_repr_svg_``).

Curves of dimension 2 or more are drawn in their first two coordinates with the
control polygon; scalar curves as the graph of ``u -> P(u)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._arrays import Floats

WIDTH, HEIGHT, MARGIN = 320, 240, 12


def _frame(points: Floats) -> Floats:
    """Maps points into the picture, keeping the aspect ratio, y up."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    size = np.where(hi - lo > 0, hi - lo, 1.0)
    scale = min((WIDTH - 2 * MARGIN) / size[0], (HEIGHT - 2 * MARGIN) / size[1])
    centre = (lo + hi) / 2
    x = WIDTH / 2 + (points[:, 0] - centre[0]) * scale
    y = HEIGHT / 2 - (points[:, 1] - centre[1]) * scale
    return np.column_stack([x, y])


def _path(points: Floats) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in points)


def curve_svg(curve: Any, samples: int = 256) -> str:
    """The SVG text of ``curve`` with its control polygon."""
    a, b = curve.domain
    u = np.linspace(a, b, samples)
    pts = np.asarray(curve(u), dtype=float)
    ctrl = np.asarray(curve.control_points, dtype=float)
    if pts.ndim == 1 or pts.shape[1] == 1:
        # Scalar curve: its graph, with the control values spread evenly over the domain
        # (a picture, not a construction: the Greville abscissae would place them exactly).
        values = pts.reshape(-1)
        n = len(ctrl.reshape(-1))
        pts = np.column_stack([u, values])
        ctrl = np.column_stack([np.linspace(a, b, n), ctrl.reshape(-1)])
    else:
        pts, ctrl = pts[:, :2], ctrl[:, :2]
    framed = _frame(np.vstack([pts, ctrl]))
    curve_xy, ctrl_xy = framed[: len(pts)], framed[len(pts) :]
    dots = "".join(f'<circle cx="{x:.2f}" cy="{y:.2f}" r="3" fill="#c33"/>' for x, y in ctrl_xy)
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
        f'viewBox="0 0 {WIDTH} {HEIGHT}">'
        f'<polyline points="{_path(ctrl_xy)}" fill="none" stroke="#999" '
        f'stroke-dasharray="4 3"/>'
        f'<polyline points="{_path(curve_xy)}" fill="none" stroke="#1f5fbf" stroke-width="2"/>'
        f"{dots}</svg>"
    )
