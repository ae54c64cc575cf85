"""STEP files (``.step``, ``.stp``) through OCCT's ``STEPControl_Reader`` and
``STEPControl_Writer`` (``pip install knotwork[cad]``); see :mod:`knotwork.io._occt`
for what is read (every distinct edge) and how curves are converted.

OCCT writes STEP reals with 12 decimals: a coordinate comes back within about
``1e-12`` (absolute) of what was written; knots likewise.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from . import _occt
from ._common import Curve

__all__ = ["read", "write"]


def read(path: Any) -> list[Curve]:
    """Every distinct edge of the STEP file at ``path`` as a curve.

    Raises
    ------
    FormatError
        Naming the path: for a file OCCT cannot read (rule ``"step_read"``), one
        whose load check fails (``"step_check"``, naming the entity), one with nothing
        to transfer (``"step_transfer"``), or an edge that OCCT cannot convert
        (``"step_curve"``) or knotwork cannot hold (the curve's rule).
    OSError
        For a file that cannot be read, naming the path; OCCT never sees it.

    Examples
    --------
    >>> import os, tempfile, knotwork as kw
    >>> path = os.path.join(tempfile.mkdtemp(), "c.step")
    >>> kw.io.save(kw.NURBS.circle([0, 0, 1], 2), path)
    0.0
    >>> (c,) = kw.io.load_all(path)
    >>> c(0.25).round(9).tolist()
    [0.0, 2.0, 1.0]
    """
    name, shape = _occt.read_shape(path, "step", _reader)
    return _occt.curves_of(name, shape, "step")


def _reader() -> Any:
    return _occt.ocp("STEPControl", "step").STEPControl_Reader()


def write(curves: Sequence[Curve], path: Any, *, tol: float | None = None) -> float:
    """Writes one edge per curve to a STEP file (AP214, "as is"); returns 0.0.

    ``tol`` is accepted for the common signature and not needed (STEP holds B-splines
    and NURBS exactly, to its 12 written decimals).
    """
    step = _occt.ocp("STEPControl", "step")
    compound = _occt.compound_of(curves, "step")

    def write_file(tmp: str) -> bool:
        writer = step.STEPControl_Writer()
        writer.Transfer(compound, step.STEPControl_StepModelType.STEPControl_AsIs)
        done = _occt.ocp("IFSelect", "step").IFSelect_ReturnStatus.IFSelect_RetDone
        return bool(writer.Write(tmp) == done)

    _occt.write_with(path, "step", write_file)
    return 0.0
