"""knotwork.plot.surface, checked by its artists' data: the isocurves are the surface's
own values, the net its control points, the graph of a scalar surface ``(u, v, S)``."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

import knotwork as kw
from knotwork import surfaces as ks

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from knotwork import plot  # noqa: E402


@pytest.fixture(autouse=True)
def _close() -> Iterator[None]:
    yield
    plt.close("all")


def by_gid(ax: object, prefix: str) -> list[object]:
    return [a for a in ax.get_children() if (a.get_gid() or "").startswith(prefix)]  # type: ignore[attr-defined]


def test_isocurves_and_net_are_the_surface_s_own() -> None:
    s = ks.torus([0, 0, 0], 3.0, 1.0)
    ax = plot.surface(s, isocurves=4, samples=25)
    assert len(by_gid(ax, "surface")) == 1
    iso = {a.get_gid(): a for a in by_gid(ax, "isocurve-")}  # type: ignore[attr-defined]
    assert len(iso) == 8
    x, y, z = iso["isocurve-u-2"].get_data_3d()  # type: ignore[attr-defined]
    want = s(2 / 3, np.linspace(0, 1, 25))
    assert np.allclose(np.column_stack([x, y, z]), want, atol=1e-15)
    net = by_gid(ax, "control-net")
    assert len(net) == sum(s.shape)
    points = by_gid(ax, "control-points")[0]
    xs, ys, zs = points._offsets3d  # type: ignore[attr-defined]
    assert np.allclose(np.column_stack([xs, ys, zs]), s.control_net.reshape(-1, 3))


def test_a_scalar_surface_is_its_graph() -> None:
    s = kw.BSplineSurface.clamped(np.arange(12.0).reshape(3, 4) % 5, 2, 1)
    ax = plot.surface(s, isocurves=3, samples=9)
    x, y, z = by_gid(ax, "isocurve-v-1")[0].get_data_3d()  # type: ignore[attr-defined]
    u = np.linspace(*s.domain_u, 9)
    v = sum(s.domain_v) / 2
    assert np.allclose(x, u) and np.allclose(y, v) and np.allclose(z, s(u, v))
    assert ax.get_xlabel() == "u"


def test_plot_surface_refuses_what_it_cannot_draw() -> None:
    with pytest.raises(kw.ShapeError) as info:
        plot.surface(kw.BSpline.clamped([[0, 0], [1, 1]], 1))
    assert (info.value.argument, info.value.rule) == ("surface", "surface")
    _, flat = plt.subplots()
    with pytest.raises(kw.ShapeError) as info:
        plot.surface(ks.sphere([0, 0, 0], 1), ax=flat)
    assert info.value.rule == "projection_3d"
