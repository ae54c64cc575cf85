"""The span's polynomial as MathML (rendered by the browser itself: offline, no CDN).

Everything here is markup: the exact polynomials come from :mod:`knotwork.notes.symbolic`
(``Polynomial`` with ``Fraction`` coefficients); this module writes them as MathML in
the global parameter ``u``, in the span's local parameter ``t = (u - a) / (b - a)`` and
in the matrix form ``[t^p .. t 1] M [p_{j-p} .. p_j]^T``. The only arithmetic is the
change of variable ``u = a + (b - a) t`` on exact coefficients, through
``Polynomial.shifted``.

Examples
--------
>>> from knotwork.notes.symbolic import Polynomial
>>> poly(Polynomial((2, -1)), "u")
'<mo>-</mo><mi>u</mi><mo>+</mo><mn>2</mn>'
>>> local(Polynomial((2, -1)), 1, 2).coefficients  # 2 - u with u = 1 + t: 1 - t
(Fraction(1, 1), Fraction(-1, 1))
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction

from ..notes.symbolic import Polynomial

__all__ = ["local", "math_block", "matrix", "number", "poly", "power", "signed", "sub", "table"]


def number(q: Fraction) -> str:
    """``|q|`` as ``<mn>`` or ``<mfrac>`` (the sign is the caller's)."""
    q = abs(q)
    if q.denominator == 1:
        return f"<mn>{q.numerator}</mn>"
    return f"<mfrac><mn>{q.numerator}</mn><mn>{q.denominator}</mn></mfrac>"


def sub(name: str, index: str, sup: str | None = None) -> str:
    """``name_index`` (with ``^sup``): ``<msub>`` / ``<msubsup>``."""
    base = f"<mi>{name}</mi><mrow>{index}</mrow>"
    if sup is None:
        return f"<msub>{base}</msub>"
    return f"<msubsup>{base}<mrow>{sup}</mrow></msubsup>"


def power(var: str, k: int) -> str:
    if k == 1:
        return f"<mi>{var}</mi>"
    return f"<msup><mi>{var}</mi><mn>{k}</mn></msup>"


def poly(p: Polynomial, var: str) -> str:
    """The polynomial expanded, highest power first: ``-u + 2``, ``1/6 t^3``."""
    terms = [(k, c) for k, c in enumerate(p.coefficients) if c != 0]
    if not terms:
        return "<mn>0</mn>"
    out = []
    for n, (k, c) in enumerate(reversed(terms)):
        sign = "-" if c < 0 else "+"
        if n or c < 0:
            out.append(f"<mo>{sign}</mo>")
        if k == 0:
            out.append(number(c))
        else:
            coefficient = "" if abs(c) == 1 else number(c) + "<mo>&#x2062;</mo>"
            out.append(coefficient + power(var, k))
    return "".join(out)


def local(p: Polynomial, a: Fraction | int, b: Fraction | int) -> Polynomial:
    """``p(a + (b - a) t)`` as a polynomial in ``t``, exactly."""
    h = Fraction(b) - Fraction(a)
    shifted = p.shifted(a).coefficients
    return Polynomial(c * h**k for k, c in enumerate(shifted))


def matrix(columns: Sequence[Polynomial], degree: int) -> tuple[int, list[list[int]]]:
    """``M = (1/d) A`` of ``[t^p .. t 1] M``: column ``j`` the coefficients of
    ``columns[j]``, highest power in row 0; ``(d, A)`` with ``A`` integer."""
    entries = [
        [col.coefficients[degree - r] if degree - r < len(col.coefficients) else Fraction(0)]
        for r in range(degree + 1)
        for col in columns
    ]
    flat = [row[0] for row in entries]
    d = math.lcm(*(x.denominator for x in flat)) if flat else 1
    width = len(columns)
    rows = [[int(x * d) for x in flat[r * width : (r + 1) * width]] for r in range(degree + 1)]
    return d, rows


def table(rows: Sequence[Sequence[str]], cls: str = "") -> str:
    """A bracketed ``<mtable>`` of MathML cells."""
    body = "".join(
        "<mtr>" + "".join(f"<mtd>{cell}</mtd>" for cell in row) + "</mtr>" for row in rows
    )
    # The brackets are the page's CSS (class "bracket"): a stretched <mo>[</mo> needs a
    # font with a MATH table, which a student's machine may lack.
    classes = f"bracket {cls}".strip()
    return f'<mtable class="{classes}">{body}</mtable>'


def signed(x: int) -> str:
    return f"<mn>{x}</mn>" if x >= 0 else f"<mrow><mo>-</mo><mn>{-x}</mn></mrow>"


def math_block(rows: Sequence[str], label: str) -> str:
    """One ``<math>`` per row, each in its own ``<div>`` (left-aligned, wrapping in a
    narrow panel where one wide table would be cut)."""
    ns = 'xmlns="http://www.w3.org/1998/Math/MathML"'
    return "".join(
        f'<div class="math-row"><math {ns} aria-label="{label}">{row}</math></div>' for row in rows
    )
