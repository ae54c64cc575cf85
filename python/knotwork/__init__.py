"""knotwork: Bezier, B-spline and NURBS curves, exact where it must be, fast, explained.

Examples
--------
>>> import knotwork as kw
>>> curve = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], degree=3)
>>> curve(0.5).tolist()
[2.0, 1.5]
>>> kw.basis(curve.knots, 3, 0.5).tolist()
[0.125, 0.375, 0.375, 0.125]
"""

from __future__ import annotations

from . import _core
from .curves import NURBS, Bezier, BSpline, DeBoorNet, RationalDeBoorNet
from .errors import (
    ControlPointError,
    CurveError,
    DegreeError,
    DomainError,
    FormatError,
    KnotError,
    ParameterError,
    ShapeError,
    WeightError,
)
from .io import dumps, from_dict, load, loads, save, to_dict
from .knots import (
    KnotVector,
    SparseBasis,
    Triangle,
    basis,
    basis_derivatives,
    basis_function,
    basis_sparse,
    basis_triangle,
)
from .notes.check import check
from .surfaces import BezierSurface, BSplineSurface, NURBSSurface

# One version source: the workspace's in Cargo.toml, compiled into the extension (and
# written by maturin into the wheel's metadata, which pyproject.toml leaves dynamic).
__version__: str = _core.__version__


#: The most threads :func:`set_num_threads` accepts (more than any machine's cores).
MAX_THREADS = 4096


def set_num_threads(n: int) -> None:
    """Limits knotwork's parallel kernels to ``n`` threads (``0``: one per core), at most
    :data:`MAX_THREADS`.

    The environment variable ``KNOTWORK_NUM_THREADS``, read at the first parallel call,
    does the same. Large evaluations (from ``knotwork._core.PARALLEL_MIN`` points) run
    on these threads; results do not depend on their number.

    Examples
    --------
    >>> import knotwork
    >>> knotwork.set_num_threads(1); knotwork.get_num_threads()
    1
    >>> knotwork.set_num_threads(0)
    """
    from ._arrays import as_count

    # A stated limit: rayon would try to start every thread asked for (10**12 hung).
    _core.set_num_threads(as_count(n, "n", limit=MAX_THREADS))


def get_num_threads() -> int:
    """The number of threads knotwork's parallel kernels use."""
    return int(_core.get_num_threads())


# The courseware moved to knotwork.notes; the old module names still resolve, with a
# warning, so that ``from knotwork import symbolic`` keeps working for a while.
_MOVED = {"symbolic", "explain", "tour"}


def __getattr__(name: str) -> object:
    if name in _MOVED:
        import importlib
        import warnings

        warnings.warn(
            f"knotwork.{name} moved to knotwork.notes.{name}",
            DeprecationWarning,
            stacklevel=2,
        )
        return importlib.import_module(f"knotwork.notes.{name}")
    raise AttributeError(f"module 'knotwork' has no attribute {name!r}")


__all__ = [
    "MAX_THREADS",
    "NURBS",
    "BSpline",
    "BSplineSurface",
    "Bezier",
    "BezierSurface",
    "ControlPointError",
    "CurveError",
    "DeBoorNet",
    "DegreeError",
    "DomainError",
    "FormatError",
    "KnotError",
    "KnotVector",
    "NURBSSurface",
    "ParameterError",
    "RationalDeBoorNet",
    "ShapeError",
    "SparseBasis",
    "Triangle",
    "WeightError",
    "__version__",
    "basis",
    "basis_derivatives",
    "basis_function",
    "basis_sparse",
    "basis_triangle",
    "check",
    "dumps",
    "from_dict",
    "get_num_threads",
    "load",
    "loads",
    "save",
    "set_num_threads",
    "to_dict",
]
