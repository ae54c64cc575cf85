"""Curves in and out of files: knotwork's JSON format, DXF, SVG, Rhino 3dm, STEP, IGES.

:func:`load`, :func:`load_all` and :func:`save` choose the format by the file's
extension (any other extension is the knotwork JSON format, :mod:`knotwork.io.json`):

=============== =================================== ===============================
extension       module                              needs
=============== =================================== ===============================
``.json``       :mod:`knotwork.io.json`             nothing
``.dxf``        :mod:`knotwork.io.dxf`              ``pip install knotwork[dxf]``
``.svg``        :mod:`knotwork.io.svg`              ``pip install knotwork[svg]``
``.3dm``        :mod:`knotwork.io.rhino`            ``pip install knotwork[rhino]``
``.step .stp``  :mod:`knotwork.io.step`             ``pip install knotwork[cad]``
``.iges .igs``  :mod:`knotwork.io.iges`             ``pip install knotwork[cad]``
=============== =================================== ===============================

Each peer library is imported only when its format is used. Content a reader does not
read is listed in a :class:`SkippedContentWarning`; malformed content is a
:class:`~knotwork.FormatError` naming the path, the place in the file and the rule; a
file that cannot be opened is the ``OSError`` of ``open``; a file is written to a
temporary name and renamed only once complete.

Examples
--------
>>> import os, tempfile, knotwork as kw
>>> folder = tempfile.mkdtemp()
>>> c = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
>>> kw.io.save(c, os.path.join(folder, "c.json"))
0.0
>>> kw.io.load(os.path.join(folder, "c.json")) == c
True
"""

from __future__ import annotations

import importlib
import os
from typing import Any

from ..errors import FormatError
from . import json
from ._common import MAX_FILE_BYTES, Curve, SkippedContentWarning, as_curves
from .json import dumps, from_dict, loads, schema, to_dict

__all__ = [
    "FORMATS",
    "MAX_FILE_BYTES",
    "Curve",
    "SkippedContentWarning",
    "dumps",
    "from_dict",
    "load",
    "load_all",
    "loads",
    "save",
    "schema",
    "to_dict",
]

#: The module of each file extension (lower case); any other extension is JSON.
FORMATS: dict[str, str] = {
    ".json": "json",
    ".dxf": "dxf",
    ".svg": "svg",
    ".3dm": "rhino",
    ".step": "step",
    ".stp": "step",
    ".iges": "iges",
    ".igs": "iges",
}


def _module(path: str | os.PathLike[str]) -> Any:
    ext = os.path.splitext(os.fspath(path))[1].lower()
    return importlib.import_module(f"{__name__}.{FORMATS.get(ext, 'json')}")


def load_all(path: str | os.PathLike[str]) -> list[Curve]:
    """Every curve in the file at ``path``, in file order (the format by its extension).

    Raises
    ------
    FormatError
        For malformed content: the message names the path, the place and the rule.
    OSError
        For a file that cannot be read (missing, a directory...), naming the path.
    ImportError
        When the format's optional library is not installed (the message says which
        extra to install).

    Examples
    --------
    >>> import os, tempfile, knotwork as kw
    >>> path = os.path.join(tempfile.mkdtemp(), "two.svg")
    >>> kw.io.save([kw.Bezier([[0, 0], [1, 1]]), kw.Bezier([[2, 0], [3, 1], [4, 0]])], path)
    0.0
    >>> [c.degree for c in kw.io.load_all(path)]
    [1, 2]
    """
    module = _module(path)
    if module is json:
        return [json.load(path)]
    result: list[Curve] = module.read(path)
    return result


def load(path: str | os.PathLike[str]) -> Curve:
    """The one curve in the file at ``path`` (see :func:`load_all` for files of many).

    For a ``.json`` file (or any extension not in :data:`FORMATS`) this is
    :func:`knotwork.io.json.load`, as before the other formats came.

    Raises
    ------
    FormatError
        As :func:`load_all`, and (rule ``"one_curve"``) for a file that holds no curve
        or more than one.
    """
    module = _module(path)
    if module is json:
        return json.load(path)
    curves = load_all(path)
    if len(curves) != 1:
        name = os.fspath(path)
        raise FormatError(
            f"{name}: load reads a file of exactly one curve, got {len(curves)} "
            "(use load_all for many)",
            argument="path",
            rule="one_curve",
            value=len(curves),
        )
    return curves[0]


def save(curve_or_curves: Any, path: str | os.PathLike[str], *, tol: float | None = None) -> float:
    """Writes a curve or a list of curves to ``path`` (the format by its extension).

    Returns the bound on the distance between what was written and the curves: 0.0
    where the format holds them exactly. ``tol`` allows an approximation within
    ``tol`` where a format cannot hold a curve exactly (an SVG path of a NURBS curve
    or of degree above 3); without it such a curve is refused. The file is replaced
    only once it is complete.

    Raises
    ------
    FormatError
        For a curve the format cannot hold (its message says what and why), and for
        many curves given to the JSON format, which holds one.

    Examples
    --------
    >>> import os, tempfile, knotwork as kw
    >>> path = os.path.join(tempfile.mkdtemp(), "arc.svg")
    >>> bound = kw.io.save(kw.NURBS.circle([0, 0], 1), path, tol=1e-6)
    >>> 0 < bound <= 1e-6
    True
    """
    module = _module(path)
    curves = as_curves(curve_or_curves)
    if module is json:
        if len(curves) != 1:
            raise FormatError(
                f"the knotwork JSON format holds one curve, got {len(curves)}; save each "
                "to its own file or use a format of many (.dxf, .svg)",
                argument="curve_or_curves",
                rule="one_curve",
                value=len(curves),
            )
        json.save(curves[0], path)
        return 0.0
    bound: float = module.write(curves, path, tol=tol)
    return bound
