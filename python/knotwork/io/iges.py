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

    Raises
    ------
    FormatError
        For a file OCCT cannot read or transfer (rules ``"iges_read"``,
        ``"iges_transfer"``), or an edge knotwork cannot hold, naming the path.
    OSError
        For a file that cannot be read, naming the path.

    Examples
    --------
    >>> import os, tempfile, knotwork as kw
    >>> path = os.path.join(tempfile.mkdtemp(), "c.igs")
    >>> kw.io.save(kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3), path)
    0.0
    >>> (c,) = kw.io.load_all(path)
    >>> c.degree, c(1).round(12).tolist()
    (3, [4.0, 0.0])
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
