"""IGES files (``.igs``, ``.iges``) through OCCT's ``IGESControl_Reader`` and
``IGESControl_Writer`` (``pip install knotwork[cad]``); see :mod:`knotwork.io._occt`
for what is read (every distinct edge) and how curves are converted.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from . import _occt
from ._common import Curve

__all__ = ["read", "write"]


def read(path: Any) -> list[Curve]:
    """Every distinct edge of the IGES file at ``path`` as a curve.

    Refuses a file as :func:`knotwork.io.step.read` refuses a STEP file, with the
    rules ``"iges_read"``, ``"iges_check"``, ``"iges_transfer"`` and ``"iges_curve"``.

    Examples
    --------
    A curve with a C0 knot comes back whole (OCCT would split it there):

    >>> import os, tempfile, knotwork as kw
    >>> corner = kw.BSpline([0, 0, 0, 1, 1, 2, 2, 2], [[0, 0], [1, 2], [2, 0], [3, 2], [4, 0]], 2)
    >>> path = os.path.join(tempfile.mkdtemp(), "corner.igs")
    >>> kw.io.save(corner, path), kw.io.load(path) == corner
    (0.0, True)
    """
    # OCCT splits IGES B-splines at every knot where they are only C0 (a circle's
    # double knots): continuity 0 keeps each curve whole, as it was written.
    with _occt.static_int("iges", "read.iges.bspline.continuity", 0):
        name, shape = _occt.read_shape(path, "iges", _reader)
    return _occt.curves_of(name, shape, "iges")


def _reader() -> Any:
    return _occt.ocp("IGESControl", "iges").IGESControl_Reader()


def write(curves: Sequence[Curve], path: Any, *, tol: float | None = None) -> float:
    """Writes one edge per curve to an IGES file; returns 0.0 (exact)."""
    iges = _occt.ocp("IGESControl", "iges")
    compound = _occt.compound_of(curves, "iges")

    def write_file(tmp: str) -> bool:
        writer = iges.IGESControl_Writer()
        writer.AddShape(compound)
        writer.ComputeModel()
        return bool(writer.Write(tmp))

    _occt.write_with(path, "iges", write_file)
    return 0.0
