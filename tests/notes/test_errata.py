"""The notes' errata where a student types them: the constructor, explain, recognise.

The right vectors are computed here from the notes' own rules, never copied from an
erratum: equation (1.3) for the clamped (open) uniform vector, ``u_i = i`` (the notes'
``u_i = i - k``, shifted) for the periodic one. The misprinted vectors are the input, as
a student types them from the slides (``shared/seeds``, the degree 3 example on five
points and the periodic cubic on four).
"""

from __future__ import annotations

import doctest
import re
from fractions import Fraction

import numpy as np
import pytest

import knotwork as kw
from knotwork.errors import DegreeError, KnotError, ParameterError
from knotwork.notes import errata, explain

PRINTED_CLAMPED = [0, 0, 0, 0, 1, 2, 2, 2]  # the notes' slide, degree 3, five points
PRINTED_PERIODIC = [0, 1, 2, 3, 4, 5, 6, 8]  # the notes' slide, periodic cubic, four points


def eq_1_3(n_points: int, degree: int) -> list[int]:
    """The notes' equation (1.3): u_i = 0 for i < k, i - k + 1 for k <= i <= n,
    n - k + 2 for n < i <= n + k."""
    k, n = degree + 1, n_points - 1
    return [0 if i < k else i - k + 1 if i <= n else n - k + 2 for i in range(n + k + 1)]


def periodic(n_points: int, degree: int) -> list[int]:
    """The notes' u_i = i - k, 0 <= i <= n + k, shifted by k."""
    return list(range(n_points + degree + 1))


def numbers_in(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", text)]


def test_the_constructor_says_nine_and_gives_the_completed_clamped_vector() -> None:
    points = np.arange(10.0).reshape(5, 2)
    with pytest.raises(KnotError) as info:
        kw.BSpline(PRINTED_CLAMPED, points, 3)
    e = info.value
    assert (e.argument, e.rule, e.value) == ("knots", "knot_count", 8)
    msg = str(e)
    assert "= 9" in msg and "got 8" in msg
    suggested = numbers_in(msg[msg.rindex("[") :])
    assert suggested == eq_1_3(5, 3)
    # The suggestion is a vector the constructor accepts.
    assert kw.BSpline(suggested, points, 3).n_control == 5
    # The library knows nothing of the notes' errata: no erratum number in its message.
    assert "erratum" not in msg


def test_the_constructor_completes_either_end_and_only_one_knot_short() -> None:
    points = np.zeros((5, 2))
    right = eq_1_3(5, 3)
    with pytest.raises(KnotError) as info:
        kw.BSpline(right[1:], points, 3)  # the start one knot short
    assert numbers_in(str(info.value)[str(info.value).rindex("[") :]) == right
    for knots in (right[1:-1], right[:-2], PRINTED_PERIODIC):  # no one-knot completion
        with pytest.raises(KnotError) as info:
            kw.BSpline(knots, points, 3)
        assert "would fit" not in str(info.value)


def test_recognise_names_the_printed_vector_and_gives_the_right_one() -> None:
    for typed in (
        PRINTED_CLAMPED,
        [float(x) for x in PRINTED_CLAMPED],
        [str(x) for x in PRINTED_CLAMPED],
    ):
        e = errata.recognise(typed, 5, 3)
        assert e is not None and e.label == "E1"
        assert list(e.right or ()) == eq_1_3(5, 3)
        assert "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in e.message()
        assert "notes' printed" in e.message() and "9 knots" in e.message()
    # With as many points as the printed vector fits (four), still the notes' vector.
    assert errata.recognise(PRINTED_CLAMPED, 4, 3) is errata.erratum("knot-count")
    e = errata.recognise(PRINTED_PERIODIC, 4, 3)
    assert e is not None and e.label == "E2" and list(e.right or ()) == periodic(4, 3)
    assert "periodic" in e.message() and "(0, 1, 2, 3, 4, 5, 6, 7)" in e.message()


def test_recognise_knows_nothing_else() -> None:
    assert errata.recognise(eq_1_3(5, 3), 5, 3) is None
    assert errata.recognise(periodic(4, 3), 4, 3) is None
    assert errata.recognise(PRINTED_CLAMPED, 5, 2) is None  # another degree
    assert errata.recognise(PRINTED_CLAMPED, 7, 3) is None  # another example
    assert errata.recognise([Fraction(1, 3)] * 2, 1, 0) is None


def test_recognise_refuses_what_is_not_knots() -> None:
    with pytest.raises(KnotError) as info:
        errata.recognise([0, "x", 1], 1, 1)
    assert (info.value.argument, info.value.rule) == ("knots[1]", "type")
    with pytest.raises(KnotError, match="finite"):
        errata.recognise([0, float("nan")], 1, 0)
    with pytest.raises(ParameterError) as pinfo:
        errata.recognise(PRINTED_CLAMPED, -1, 3)
    assert pinfo.value.argument == "n_points"
    with pytest.raises(DegreeError):
        errata.recognise(PRINTED_CLAMPED, 5, 3.0)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="erratum must be one of"):
        errata.erratum("nope")
    with pytest.raises(ParameterError, match="not a knot vector"):
        errata.erratum("continuity").message()


def test_explain_names_the_erratum_where_the_vector_is_typed() -> None:
    text = " ".join(explain.basis(PRINTED_PERIODIC, 3, notation="order").to_text().split())
    assert "erratum E2" in text and "(0, 1, 2, 3, 4, 5, 6, 7)" in text
    text = " ".join(explain.basis(PRINTED_CLAMPED, 3).to_text().split())
    assert "erratum E1" in text and "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in text
    with pytest.raises(KnotError, match=r"E1 of the tour"):
        explain.basis(PRINTED_CLAMPED, 3, n_control=5)
    assert "Note:" not in explain.basis(eq_1_3(5, 3), 3).to_text()


def test_the_list_is_numbered_as_the_tour_numbers_it() -> None:
    assert [e.number for e in errata.ERRATA] == list(range(1, len(errata.ERRATA) + 1))
    assert len({e.key for e in errata.ERRATA}) == len(errata.ERRATA)
    keys = {e.key for e in errata.ERRATA}
    assert {"domain", "closed-curve", "continuity"} <= keys
    assert "C^(m-1)" in errata.erratum("continuity").notes
    assert "C^(p-r)" in errata.erratum("continuity").correction


def test_doctests() -> None:
    result = doctest.testmod(errata, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 0


def test_first_equal_to_last_on_periodic_knots_is_the_closed_curve_erratum() -> None:
    # The notes: periodic knots "generate closed curves when first = last control points".
    # Measured here: the periodic cubic on such points does not close (its ends are
    # (p0 + 4 p1 + p2) / 6 and (p_{n-2} + 4 p_{n-1} + p_n) / 6, by the notes' matrix M).
    square = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0], [0.0, 0.0]]
    curve = kw.BSpline.unclamped(square, 3)
    a, b = curve.domain
    p = np.array(square)
    assert np.allclose(curve(a), (p[0] + 4 * p[1] + p[2]) / 6)
    assert np.allclose(curve(b), (p[2] + 4 * p[3] + p[4]) / 6)
    assert not np.allclose(curve(a), curve(b))
    e = errata.recognise(curve.knots, 5, 3, control_points=square)
    assert e is errata.erratum("closed-curve") and "wraps degree points" in e.message()
    # Clamped knots, or distinct end points: nothing to recognise.
    assert errata.recognise(eq_1_3(5, 3), 5, 3, control_points=square) is None
    assert errata.recognise(curve.knots, 5, 3, control_points=[*square[:-1], [1, 1]]) is None
    with pytest.raises(kw.ControlPointError):
        errata.recognise(curve.knots, 5, 3, control_points=[[0, 0], ["a", "b"]])
