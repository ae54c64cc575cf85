"""The reader of the shared reference fixtures (``tests/data/*.json``) for pytest.

The same files are read by the Rust tests (``crates/knotwork/tests/fixtures/mod.rs``),
so that a reference case (the notes' exercises, The NURBS Book's examples, the notes'
knot vectors) is written once. Every value there comes from the source it names, never
from knotwork's output. Numbers are exact: an integer or a string ``"a/b"``.
"""

from __future__ import annotations

import json
from fractions import Fraction
from functools import cache
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent


@cache
def load(name: str) -> Any:
    """The parsed ``tests/data/<name>.json`` (read once)."""
    return json.loads((HERE / f"{name}.json").read_text(encoding="utf-8"))


def exact(value: int | str) -> Fraction:
    """A fixture number as a Fraction: ``3``, ``"-9/2"``."""
    return Fraction(value)


def exacts(values: list[Any]) -> tuple[Fraction, ...]:
    """A list of fixture numbers as a tuple of Fractions."""
    return tuple(exact(v) for v in values)


def pieces(
    function: list[dict[str, Any]],
) -> list[tuple[tuple[Fraction, ...], tuple[Fraction, ...]]]:
    """A basis function's pieces as ``[((a, b), (c0, c1, ...)), ...]``, exact."""
    return [(exacts(p["interval"]), exacts(p["coefficients"])) for p in function]


def value(function: list[dict[str, Any]], u: Fraction, end: Fraction) -> Fraction:
    """A basis function at ``u``: its piece on ``[a, b)`` (``[a, end]`` when ``b == end``),
    by Horner's rule; zero outside its pieces."""
    for (a, b), coefficients in pieces(function):
        if a <= u < b or (u == b == end):
            total = Fraction(0)
            for c in reversed(coefficients):
                total = total * u + c
            return total
    return Fraction(0)
