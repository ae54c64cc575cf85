"""A smoke test of an installed knotwork: one call into each room, with known answers.

scripts/check.sh runs it under the lowest Python the package declares, on the same abi3
wheel that the full test suite runs on; it needs only numpy. Every expected value is a
closed form (written next to it), never a value knotwork printed.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import pickle
import pkgutil
import sys

import numpy as np

import knotwork as kw
from knotwork.notes import symbolic


def import_every_module() -> None:
    """Every module of the package imports under this Python (syntax and import-time
    code newer than the declared minimum fail here); a missing optional peer is no
    failure (each is imported only when used, and says which extra to install)."""
    for module in pkgutil.walk_packages(kw.__path__, "knotwork."):
        try:
            importlib.import_module(module.name)
        except ModuleNotFoundError as exc:
            if exc.name is None or exc.name.split(".")[0] == "knotwork":
                raise


def main() -> None:
    import_every_module()
    # A 3-D surface: the bilinear patch's centre is the mean of its corners.
    patch = kw.surfaces.bilinear([0, 0, 0], [2, 0, 0], [0, 2, 0], [2, 2, 4])
    assert patch(0.5, 0.5).tolist() == [1.0, 1.0, 1.0]
    # to_beziers of a clamped cubic on two spans: its pieces meet at the interior knot.
    two = kw.BSpline([0, 0, 0, 0, 1, 2, 2, 2, 2], [[0, 0], [1, 2], [2, 2], [3, 1], [4, 0]], 3)
    pieces = two.to_beziers()
    assert len(pieces) == 2 and pieces[0](1.0).tolist() == pieces[1](0.0).tolist()
    assert kw.__version__ == importlib.metadata.version("knotwork"), kw.__version__
    # A clamped cubic on four points is a Bezier curve: at u = 1/2 the Bernstein weights
    # are 1/8, 3/8, 3/8, 1/8, so x = (0 + 3 + 9 + 4) / 8 = 2 and y = (6 + 6) / 8 = 1.5.
    points = [[0, 0], [1, 2], [3, 2], [4, 0]]
    c = kw.BSpline.clamped(points, 3)
    assert c(0.5).tolist() == [2.0, 1.5]
    assert kw.Bezier(points)(0.5).tolist() == [2.0, 1.5]
    # The end tangent of a Bezier curve is n (p_1 - p_0) = 3 (1, 2).
    assert kw.Bezier(points).derivatives(0.0, 1)[1].tolist() == [3.0, 6.0]
    # The exact circle: every point at distance 1 from the centre.
    u = np.linspace(0, 1, 101)
    radius = np.hypot(*kw.NURBS.circle([0, 0], 1)(u).T)
    assert np.all(np.abs(radius - 1) <= 4e-16), radius
    # Interpolation passes through its points; values survive pickling and JSON.
    fitted = kw.BSpline.interpolate(points, 3, parametrization="uniform")
    assert np.allclose(fitted([0, 1 / 3, 2 / 3, 1]), points, rtol=0, atol=1e-12)
    assert pickle.loads(pickle.dumps(fitted)) == fitted == kw.loads(kw.dumps(fitted))
    # The courseware: the uniform cubic's matrix 1/6 [[-1, 3, -3, 1], ...], exactly.
    m = symbolic.uniform_matrix(3)
    assert m.denominator == 6, m.denominator
    assert m.integer_entries == ((-1, 3, -3, 1), (3, -6, 3, 0), (-3, 0, 3, 0), (1, 4, 1, 0))
    assert kw.check(c).passed
    try:
        kw.BSpline([0, 1], points, 3)
    except kw.KnotError as exc:
        assert exc.argument == "knots", exc.argument
    else:
        raise AssertionError("too few knots were accepted")
    print(f"smoke test passed: knotwork {kw.__version__} on Python {sys.version.split()[0]}")


if __name__ == "__main__":
    main()
