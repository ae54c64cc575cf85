"""The knotwork save format: one JSON object per curve.

Its minimal form is the B-spline as it stands::

    {"degree": 1, "knots": [0, 0, 1, 2, 3, 3],
     "control_points": [[0, 0], [1, 1], [2, 0], [3, 1]]}

Optional fields: ``"format": "knotwork"``, ``"version": 1``, ``"kind"`` (``"bspline"``,
the default; ``"bezier"``, which takes only ``control_points``; ``"nurbs"``, which also
takes ``"weights"``, one positive number per control point), ``"periodic"`` (a closed
curve) and ``"name"``. The JSON Schema ships with the package
(:func:`schema`). Unknown fields are an error, so that a typo is not silently ignored.
"""

from __future__ import annotations

import json
import math
import os
from importlib import resources
from typing import Any, Union

from ..curves import NURBS, Bezier, BSpline
from ..errors import CurveError, FormatError

__all__ = ["Curve", "dumps", "from_dict", "load", "loads", "save", "schema", "to_dict"]

Curve = Union[BSpline, Bezier, NURBS]

_FIELDS = {
    "format",
    "version",
    "kind",
    "degree",
    "knots",
    "control_points",
    "weights",
    "periodic",
    "name",
}


def schema() -> dict[str, Any]:
    """The JSON Schema of the save format."""
    text = resources.files("knotwork").joinpath("schema/curve.schema.json").read_text("utf-8")
    result: dict[str, Any] = json.loads(text)
    return result


def to_dict(curve: Curve) -> dict[str, Any]:
    """The save-format object of ``curve``.

    Examples
    --------
    >>> from knotwork import BSpline, to_dict
    >>> to_dict(BSpline([0, 0, 1, 1], [[0, 0], [1, 1]], 1))["knots"]
    [0.0, 0.0, 1.0, 1.0]
    """
    head: dict[str, Any] = {"format": "knotwork", "version": 1}
    if isinstance(curve, Bezier):
        return {**head, "kind": "bezier", "control_points": curve.control_points.tolist()}
    if isinstance(curve, (NURBS, BSpline)):
        out = {
            **head,
            "kind": "nurbs" if isinstance(curve, NURBS) else "bspline",
            "degree": curve.degree,
            "knots": curve.knots.tolist(),
            "control_points": curve.control_points.tolist(),
        }
        if isinstance(curve, NURBS):
            out["weights"] = curve.weights.tolist()
        if curve.periodic:
            out["periodic"] = True
        return out
    raise TypeError(f"curve must be a Bezier, BSpline or NURBS, got {type(curve).__name__}")


def _require(condition: bool, message: str, argument: str, rule: str, value: Any = None) -> None:
    """A FormatError naming the save format's field (``argument``) and its ``rule``."""
    if not condition:
        raise FormatError(message, argument=argument, rule=rule, value=value)


def _refuse_fields(found: list[str], message: str, rule: str) -> None:
    """A FormatError naming the first of the fields ``found`` that may not be there."""
    if found:
        raise FormatError(message, argument=found[0], rule=rule, value=found[0])


#: The largest file :func:`load` reads (a curve of a million 3-D points is about 60 MB).
MAX_FILE_BYTES = 256 * 2**20
#: How deep lists may nest inside a field (control points are lists of lists).
_MAX_DEPTH = 2


def _check_numbers(name: str, value: Any) -> None:
    """Lists of real numbers only, nested at most two deep (JSON has no NaN, but
    Python's json accepts it; an integer too large for a float is refused too)."""
    stack = [(value if isinstance(value, list) else [value], 1)]
    while stack:
        items, depth = stack.pop()
        for item in items:
            if isinstance(item, list):
                _require(
                    depth < _MAX_DEPTH,
                    f"{name} must be nested at most {_MAX_DEPTH} lists deep, got deeper",
                    name,
                    "nesting",
                    depth + 1,
                )
                stack.append((item, depth + 1))
            elif isinstance(item, bool) or not isinstance(item, (int, float)):
                raise FormatError(
                    f"{name} must hold numbers, got {_short(item)}",
                    argument=name,
                    rule="numbers",
                    value=_short(item),
                )
            elif not math.isfinite(item if isinstance(item, float) else _as_float(name, item)):
                raise FormatError(
                    f"{name} must be finite, got {item!r}", argument=name, rule="finite", value=item
                )


def _as_float(name: str, item: int) -> float:
    try:
        return float(item)
    except OverflowError:
        raise FormatError(
            f"{name} must hold numbers within float64's range, got an integer of "
            f"{item.bit_length()} bits",
            argument=name,
            rule="float_range",
            value=f"an integer of {item.bit_length()} bits",
        ) from None


def _short(item: Any) -> str:
    text = repr(item) if not isinstance(item, (list, dict)) else type(item).__name__
    return text if len(text) <= 60 else text[:50] + "..."


def _refuse_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """``json.loads``'s object hook: a key given twice is an error, not its last value."""
    out: dict[str, Any] = {}
    for key, value in pairs:
        _require(
            key not in out,
            f"each field must appear once (no duplicate keys), got {key!r} twice",
            "text",
            "unique_keys",
            key,
        )
        out[key] = value
    return out


def from_dict(data: Any) -> Curve:
    """The curve of a save-format object.

    Raises
    ------
    FormatError
        For a field that is missing, unknown or of the wrong type.
    CurveError
        (a subclass) for a curve that breaks a rule, e.g. the wrong number of knots.
    """
    _require(
        isinstance(data, dict),
        f"a curve must be a JSON object, got {type(data).__name__}",
        "text",
        "json_object",
        type(data).__name__,
    )
    unknown = sorted(set(data) - _FIELDS)
    _refuse_fields(
        unknown, f"unknown field(s) {unknown}; allowed: {sorted(_FIELDS)}", "known_field"
    )
    fmt = data.get("format", "knotwork")
    _require(fmt == "knotwork", f"format must be 'knotwork', got {fmt!r}", "format", "one_of", fmt)
    version = data.get("version", 1)
    _require(version == 1, f"version must be 1, got {version!r}", "version", "one_of", version)
    name = data.get("name", "")
    _require(isinstance(name, str), f"name must be a string, got {name!r}", "name", "type", name)
    kind = data.get("kind", "bspline")
    _require(
        kind in ("bspline", "bezier", "nurbs"),
        f"kind must be 'bspline', 'bezier' or 'nurbs', got {kind!r}",
        "kind",
        "one_of",
        kind,
    )
    _require("control_points" in data, "control_points is required", "control_points", "required")
    _check_numbers("control_points", data["control_points"])
    if kind == "bezier":
        extra = sorted({"degree", "knots", "periodic", "weights"} & set(data))
        message = f"a Bezier curve takes no {extra}: its knots are implied"
        _refuse_fields(extra, message, "bezier_fields")
        return Bezier(data["control_points"])
    for field in ("degree", "knots"):
        _require(field in data, f"{field} is required for a B-spline", field, "required")
    degree = data["degree"]
    _require(
        isinstance(degree, int) and not isinstance(degree, bool),
        f"degree must be an integer, got {degree!r}",
        "degree",
        "type",
        degree if isinstance(degree, (int, float, str)) else type(degree).__name__,
    )
    _require(isinstance(data["knots"], list), "knots must be a list of numbers", "knots", "type")
    _check_numbers("knots", data["knots"])
    periodic = data.get("periodic", False)
    _require(
        isinstance(periodic, bool),
        f"periodic must be true or false, got {periodic!r}",
        "periodic",
        "type",
        periodic if isinstance(periodic, (int, float, str)) else type(periodic).__name__,
    )
    if kind == "nurbs":
        _require("weights" in data, "weights is required for a NURBS curve", "weights", "required")
        _require(
            isinstance(data["weights"], list),
            "weights must be a list of numbers",
            "weights",
            "type",
        )
        _check_numbers("weights", data["weights"])
        return NURBS(
            data["knots"],
            data["control_points"],
            degree,
            weights=data["weights"],
            periodic=periodic,
        )
    _require(
        "weights" not in data,
        "weights belong to kind 'nurbs', not to a B-spline",
        "weights",
        "nurbs_only",
    )
    return BSpline(data["knots"], data["control_points"], degree, periodic=periodic)


def loads(text: str) -> Curve:
    """The curve saved in the JSON ``text``.

    Raises
    ------
    FormatError
        For text that is not JSON, repeats a field, nests deeper than Python's
        ``json`` reads, or does not follow the format (see :func:`from_dict`).
    """
    if not isinstance(text, str):
        raise FormatError(
            f"text must be a str of JSON, got {type(text).__name__}",
            argument="text",
            rule="type",
            value=type(text).__name__,
        )
    try:
        data = json.loads(text, object_pairs_hook=_refuse_duplicates)
    except json.JSONDecodeError as exc:
        raise FormatError(
            f"not valid JSON: {exc}", argument="text", rule="json_syntax", value=exc.pos
        ) from exc
    except FormatError:
        raise
    except RecursionError:
        raise FormatError(
            "text must be JSON nested a few hundred levels deep at most, got deeper "
            "(Python's json reads each level by recursion)",
            argument="text",
            rule="json_depth",
        ) from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise FormatError(
            f"not a number JSON can hold here: {exc}", argument="text", rule="json_number"
        ) from None
    return from_dict(data)


def dumps(curve: Curve, *, indent: int | None = 2) -> str:
    """The JSON text of ``curve``."""
    return json.dumps(to_dict(curve), indent=indent)


def load(path: str | os.PathLike[str]) -> Curve:
    """The curve saved in the file at ``path``.

    Raises
    ------
    FormatError
        For a file that is not UTF-8 text, is larger than ``MAX_FILE_BYTES``, or does
        not hold a saved curve (see :func:`loads`); the message starts with the path.
    CurveError
        (a subclass) for a curve that breaks a rule, after the path.
    OSError
        For a file that cannot be read (missing, a directory, no permission); its
        message names the path.
    """
    name = os.fspath(path)
    with open(path, "rb") as f:
        raw = f.read(MAX_FILE_BYTES + 1)
    if len(raw) > MAX_FILE_BYTES:
        raise FormatError(
            f"{name}: path must name a file of at most {MAX_FILE_BYTES} bytes",
            argument="path",
            rule="size_limit",
            value=name,
        )
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise FormatError(
            f"{name}: path must name a UTF-8 text file, got byte {raw[exc.start]:#04x} "
            f"at offset {exc.start}",
            argument="path",
            rule="utf8",
            value=exc.start,
        ) from None
    try:
        return loads(text)
    except CurveError as exc:
        raise type(exc)(
            f"{name}: {exc}", argument=exc.argument, rule=exc.rule, value=exc.value
        ) from exc


def save(curve: Curve, path: str | os.PathLike[str]) -> None:
    """Writes ``curve`` to ``path``; the file is replaced only once the text is complete."""
    text = dumps(curve) + "\n"
    tmp = f"{os.fspath(path)}.tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)
