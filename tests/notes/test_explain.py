"""Tests of knotwork.notes.explain: step-by-step derivations as the lecture notes write them.

Expected lines are quoted from the notes (``shared/seeds``, see ``SEED-NOTES.md``),
never from one of their errata, each with its place in a comment.
"""

from __future__ import annotations

import doctest
import math
from fractions import Fraction as F

import pytest

from knotwork.errors import (
    ControlPointError,
    DegreeError,
    DomainError,
    KnotError,
    ParameterError,
)
from knotwork.notes import explain, symbolic


def flat(text):
    """Whitespace-normalised text, so that alignment padding does not matter."""
    return " ".join(text.split())


# --------------------------------------------------------------------------------------
# knots
# --------------------------------------------------------------------------------------


def test_knots_clamped_notes_example_k2_n3():
    # Notes, eq. (1.3) "e.g. k=2, n=3": u_i = 0 (0 <= i < 2), i - 2 + 1 (2 <= i <= 3),
    # 3 - 2 + 2 (3 < i <= 5); u = (0, 0, 1, 2, 3, 3); 6 = n + k + 1 knots.
    d = explain.knots("clamped", 4, 1, notation="order")
    assert d.result == (0, 0, 1, 2, 3, 3)
    assert all(type(x) is F for x in d.result)
    text = flat(d.to_text())
    assert "k = 2" in text and "n = 3" in text
    assert "u_2 = 2 - 2 + 1 = 1" in text
    assert "u_4 = 3 - 2 + 2 = 3" in text
    assert "m + 1 = n + k + 1 = 3 + 2 + 1 = 6" in text
    assert "u = (0, 0, 1, 2, 3, 3): n + k + 1 = 6 knots, as required" in text
    assert d.data["domain"] == (0, 3)
    assert str(d) == d.to_text()


def test_knots_degree3_five_points_gives_nine_and_names_the_erratum():
    # Notes: degree 3, 5 points -> k = 4, n = 4, n + k + 1 = 9 knots; the printed vector
    # (0,0,0,0,1,2,2,2) has eight: an erratum. The right vector is (0,0,0,0,1,2,2,2,2).
    d = explain.knots("clamped", 5, 3, notation="order")
    assert d.result == (0, 0, 0, 0, 1, 2, 2, 2, 2)
    text = flat(d.to_text())
    assert "n + k + 1 = 9 knots, as required" in text
    assert "(0, 0, 0, 0, 1, 2, 2, 2): an erratum" in text
    # Degree notation speaks of p; the same knots.
    d2 = explain.knots("clamped", 5, 3)
    assert d2.result == d.result
    assert "m + 1 = n + p + 2 = 4 + 3 + 2 = 9" in flat(d2.to_text())
    assert "k = 4" not in flat(d2.to_text()).split("Note:")[0].replace("p + 1 = 4", "")


def test_knots_degree1_five_points():
    # Notes: degree 1, 5 points -> k = 2, n = 4, 7 knots (0, 0, 1, 2, 3, 4, 4).
    d = explain.knots("clamped", 5, 1, notation="order")
    assert d.result == (0, 0, 1, 2, 3, 4, 4)
    assert "erratum" not in d.to_text()


def test_knots_unclamped_periodic_cubic():
    # Notes, "Periodic uniform knot": u_i = i - k (0 <= i <= n + k); cubic on 4 points:
    # k = 4, n = 3, 8 knots; the notes print (0,1,2,3,4,5,6,8): an erratum, it is 0..7.
    d = explain.knots("unclamped", 4, 3, notation="order")
    assert d.result == tuple(range(8))
    text = flat(d.to_text())
    assert "u_i = i - k, 0 <= i <= n + k" in text
    assert "u_7 = 7 - 4 + 4 = 7" in text
    assert "(0, 1, 2, 3, 4, 5, 6, 8): an erratum" in text
    assert d.data["domain"] == (3, 4)  # one span, normalised to [0, 1] in the notes


def test_knots_closed():
    # Notes, "Closed periodic": P(u) = sum N_{0,k}((u - i) mod (n + 1)) p_i, 0 <= u <= n+1.
    d = explain.knots("closed", 4, 2, notation="order")
    assert d.result == tuple(range(-2, 7))
    assert d.data["domain"] == (0, 4)
    text = flat(d.to_text())
    assert "mod (n + 1)" in text and "0 <= u <= n + 1 = 4" in text
    assert "p_2, p_3, p_0, p_1, p_2, p_3" in text
    assert "n' + k + 1 = 9 knots, as required" in text
    assert r"\bmod" in d.to_latex()


def test_knots_formats():
    d = explain.knots("clamped", 4, 1, notation="order")
    md = d.to_markdown()
    assert md.startswith("### Clamped") and "$u_{2} = 2 - 2 + 1 = 1$" in md
    tex = d.to_latex()
    assert tex.startswith(r"\subsection*{Clamped")
    assert r"\begin{cases} 0 & 0 \le i < k" in tex and r"\begin{itemize}" in tex
    # The notation can be changed after the fact.
    assert "n + p + 2" in d.to_text(notation="degree")


def test_knots_errors():
    # Notes: "k cannot exceed the number of control points, n + 1".
    with pytest.raises(DegreeError, match="order k = 4 cannot exceed"):
        explain.knots("clamped", 3, 3)
    with pytest.raises(KnotError, match="notes' word for kind='unclamped'"):
        explain.knots("periodic", 4, 3)
    with pytest.raises(DegreeError):
        explain.knots("clamped", 4, -1)


# --------------------------------------------------------------------------------------
# basis
# --------------------------------------------------------------------------------------


def test_basis_notes_degree2_example():
    # Notes, "Example" (degree 2, 3 control points, knots 0,0,0,1,1,1), line by line.
    d = explain.basis([0, 0, 0, 1, 1, 1], 2, notation="order")
    text = flat(d.to_text())
    # Order 1: five functions, only N_{2,1} on a non-empty span.
    assert "N_{0,1}(u) = 0: the span [u_0, u_1) = [0, 0) is empty" in text
    assert "N_{2,1}(u) = 1 for 0 <= u <= 1" in text
    # N_{0,2} = (u-0)/(0-0) N_{0,1} + (0-u)/(0-0) N_{1,1} = 0
    assert "= (u - 0)/(0 - 0) N_{0,1}(u) + (0 - u)/(0 - 0) N_{1,1}(u) = 0 + 0 = 0" in text
    # N_{1,2} = (u-0)/(0-0) N_{1,1} + (1-u)/(1-0) N_{2,1} = 1 - u
    assert "= (u - 0)/(0 - 0) N_{1,1}(u) + (1 - u)/(1 - 0) N_{2,1}(u)" in text
    assert "N_{1,2}(u) = 1 - u for 0 <= u <= 1" in text
    # N_{2,2} = (u-0)/(1-0) N_{2,1} + (1-u)/(1-1) N_{3,1} = u
    assert "= (u - 0)/(1 - 0) N_{2,1}(u) + (1 - u)/(1 - 1) N_{3,1}(u)" in text
    # N_{0,3} = (u - u_0)/(u_2 - u_0) N_{0,2} + (u_3 - u)/(u_3 - u_1) N_{1,2}
    #         = (u-0)/(0-0) N_{0,2} + (1-u)/(1-0) N_{1,2} = (1-u)(1-u) = (1-u)^2
    assert (
        "N_{0,3}(u) = (u - u_0)/(u_2 - u_0) N_{0,2}(u) + (u_3 - u)/(u_3 - u_1) N_{1,2}(u)" in text
    )
    assert "N_{0,3}(u) = (1 - u) * (1 - u) = (1 - u)^2" in text
    # N_{1,3} = u(1-u) + (1-u)u = 2u(1-u);  N_{2,3} = u^2
    assert "N_{1,3}(u) = u * (1 - u) + (1 - u) * u = 2u(1 - u)" in text
    assert "N_{2,3}(u) = u * u = u^2" in text
    # Every 0/0 of the notes' derivation: N_{0,2} (both), N_{1,2} (first), N_{2,2}
    # (second), N_{3,2} (both), N_{0,3} (first), N_{2,3} (second).
    assert text.count("Dropped as 0/0 = 0") == 6
    assert text.count("the first, as") == 4 and text.count("the second, as") == 4
    # The polynomial equation: P(u) = (1-u)^2 p0 + 2u(1-u) p1 + u^2 p2 (0 <= u <= 1).
    assert "P(u) = (1 - u)^2 p_0 + 2u(1 - u) p_1 + u^2 p_2 for 0 <= u <= 1" in text
    assert d.result == symbolic.basis_pieces([0, 0, 0, 1, 1, 1], 2)
    assert len(d.data["triangle"]) == 3


def test_basis_notes_degree1_exercise():
    # Notes, "Exercise" (degree 1, 4 points, knots 0,0,1,2,3,3).
    d = explain.basis([0, 0, 1, 2, 3, 3], 1, notation="order")
    text = flat(d.to_text())
    # N_{1,2} = (u-0)/(1-0) N_{1,1} + (2-u)/(2-1) N_{2,1} = u N_{1,1} + (2-u) N_{2,1}
    assert (
        "= (u - 0)/(1 - 0) N_{1,1}(u) + (2 - u)/(2 - 1) N_{2,1}(u) "
        "= u N_{1,1}(u) + (2 - u) N_{2,1}(u)"
    ) in text
    assert "N_{1,2}(u) = u for 0 <= u < 1" in text
    assert "N_{1,2}(u) = 2 - u for 1 <= u < 2" in text
    # N_{2,2} = (u-1)/(2-1) N_{2,1} + (3-u)/(3-2) N_{3,1}: u - 1 on [1,2], 3 - u on [2,3]
    assert "= (u - 1)/(2 - 1) N_{2,1}(u) + (3 - u)/(3 - 2) N_{3,1}(u)" in text
    # N_{3,2} = (u-2)/(3-2) N_{3,1} + (3-u)/(3-3) N_{4,1} = u - 2 (2 <= u <= 3)
    assert "= (u - 2)/(3 - 2) N_{3,1}(u) + (3 - u)/(3 - 3) N_{4,1}(u)" in text
    assert "N_{3,2}(u) = u - 2 for 2 <= u <= 3" in text
    for line in (
        "P(u) = (1 - u) p_0 + u p_1 for 0 <= u < 1",
        "P(u) = (2 - u) p_1 + (u - 1) p_2 for 1 <= u < 2",
        "P(u) = (3 - u) p_2 + (u - 2) p_3 for 2 <= u <= 3",
    ):
        assert line in text


def test_basis_degree_notation_and_formats():
    d = explain.basis([0, 0, 0, 1, 1, 1], 2)
    text = d.to_text()
    assert "N_{0,2}(u)" in text and "N_{0,3}" not in text
    assert "N_{0,3}(u)" in d.to_text(notation="order")
    md = d.to_markdown()
    assert "$$\n\\begin{aligned}" in md and r"\frac{u - 0}{0 - 0} N_{0,0}(u)" in md
    tex = d.to_latex(notation="order")
    assert r"\begin{align*}" in tex and r"\frac{u - 0}{0 - 0} N_{0,1}(u)" in tex
    assert r"N_{1,3}(u) &= u \cdot (1 - u) + (1 - u) \cdot u = 2u(1 - u)" in tex


def test_basis_with_an_interior_double_knot():
    # Degree 2, knot 1 of multiplicity 2: the 0/0 at the double knot is dropped, and the
    # middle function is 2(u - 1)(2 - u) on [1, 2] (hand: (u-1)/1 (2-u) + (2-u)/1 (u-1)).
    d = explain.basis([0, 0, 0, 1, 1, 2, 2, 2], 2)
    text = flat(d.to_text())
    assert "= (u - 1)/(1 - 1) N_{3,0}(u) + (2 - u)/(2 - 1) N_{4,0}(u)" in text
    assert "N_{3,2}(u) = (u - 1) * (2 - u) + (2 - u) * (u - 1) = 2(u - 1)(2 - u)" in text
    assert "P(u) = (2 - u)^2 p_2 + 2(u - 1)(2 - u) p_3 + (u - 1)^2 p_4 for 1 <= u <= 2" in text


def test_basis_validation_speaks_to_students():
    # The notes' eight knots for degree 3 and 5 control points.
    with pytest.raises(KnotError, match=r"\(0, 0, 0, 0, 1, 2, 2, 2, 2\)"):
        explain.basis([0, 0, 0, 0, 1, 2, 2, 2], 3, n_control=5)
    with pytest.raises(KnotError, match=r"\(0, 1, 2, 3, 4, 5, 6, 7\)"):
        explain.basis([0, 1, 2, 3, 4, 5, 6, 8], 3, kind="unclamped")


def test_basis_without_a_curve():
    # One cardinal B-spline on 0..3 (degree 2): no curve (k > n + 1), said so.
    d = explain.basis([0, 1, 2, 3], 2)
    assert d.data["curve"] is None
    assert "no curve P(u)" in d.to_text()
    # The cardinal quadratic: u^2/2, (-2u^2 + 6u - 3)/2, (3 - u)^2/2 (de Boor).
    assert [pc.coefficients for pc in d.result[0].pieces] == [
        (0, 0, F(1, 2)),
        (F(-3, 2), 3, -1),
        (F(9, 2), -3, F(1, 2)),
    ]


# --------------------------------------------------------------------------------------
# de Casteljau
# --------------------------------------------------------------------------------------


def bernstein_point(points, u):
    """The Bezier curve by the notes' Bernstein form, sum C(n,i) u^i (1-u)^(n-i) p_i."""
    n = len(points) - 1
    return tuple(
        sum(math.comb(n, i) * u**i * (1 - u) ** (n - i) * pt[c] for i, pt in enumerate(points))
        for c in range(len(points[0]))
    )


@pytest.mark.parametrize("u", ["0.25", "0.5", "0.75"])  # the notes' three figures
def test_de_casteljau_exact_at_the_notes_parameters(u):
    points = [(0, 0), (1, 3), (4, 3), (5, 0)]
    d = explain.de_casteljau(points, u)
    t = F(u)
    assert d.result == bernstein_point(points, t)
    assert all(type(x) is F for x in d.result)
    levels = d.data["levels"]
    assert [len(level) for level in levels] == [4, 3, 2, 1]
    assert d.data["exact"] is True
    # Each new point divides its segment in the ratio u : 1 - u.
    for lev in range(1, 4):
        for i, pt in enumerate(levels[lev]):
            a, b = levels[lev - 1][i], levels[lev - 1][i + 1]
            assert all(p - x == t * (y - x) for p, x, y in zip(pt, a, b))
    text = d.to_text()
    assert f"u : 1 - u = {t} : {1 - t}" in text
    assert "(exact)" in text


def test_de_casteljau_text_quarter():
    # P_0^1 at u = 1/4 between (0, 0) and (1, 2): 3/4 (0, 0) + 1/4 (1, 2) = (1/4, 1/2).
    d = explain.de_casteljau([(0, 0), (1, 2), (3, 2)], F(1, 4))
    assert "P_0^1 = 3/4 (0, 0) + 1/4 (1, 2) = (1/4, 1/2)" in d.to_text()
    assert r"P_{0}^{1} = \frac{3}{4}\,\left(0, 0\right)" in d.to_latex()
    assert d.to_markdown().startswith("### De Casteljau's algorithm at u = 1/4")


def test_de_casteljau_floats():
    points = [(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.5)]
    d = explain.de_casteljau(points, 0.3)
    assert d.data["exact"] is False
    assert all(type(x) is float for x in d.result)
    assert d.result == pytest.approx(bernstein_point(points, 0.3), rel=1e-15, abs=1e-15)
    assert "(floating point)" in d.to_text()
    # A float u with exact points also computes in floats.
    assert explain.de_casteljau([(0, 0), (1, 1)], 0.5).data["exact"] is False


def test_de_casteljau_scalars():
    # 1-D points: the result is a number; products written with *.
    d = explain.de_casteljau([0, 1, 3], "1/2")
    assert d.result == F(5, 4)  # (0 + 2*1 + 3)/4
    assert "1/2 * 0 + 1/2 * 1 = 1/2" in d.to_text()


def test_de_casteljau_errors():
    with pytest.raises(DomainError, match=r"u must lie in the Bezier domain \[0, 1\], got 2"):
        explain.de_casteljau([(0, 0), (1, 1)], 2)
    with pytest.raises(
        ControlPointError, match=r"points\[1\] has 3 coordinates, points\[0\] has 2"
    ):
        explain.de_casteljau([(0, 0), (1, 1, 1)], "0.5")
    with pytest.raises(ControlPointError, match="at least one point"):
        explain.de_casteljau([], "0.5")
    with pytest.raises(ParameterError, match="finite"):
        explain.de_casteljau([(0, 0), (1, 1)], float("nan"))
    with pytest.raises(ControlPointError, match=r"points\[0\]\[1\] must be finite"):
        explain.de_casteljau([(0.0, float("inf")), (1.0, 1.0)], 0.5)
    with pytest.raises(ParameterError, match="bool"):
        explain.de_casteljau([(0, 0), (1, 1)], True)


def test_derivation_notation_is_checked():
    with pytest.raises(ValueError, match="notation must be"):
        explain.knots("clamped", 4, 1, notation="k")


def test_doctests():
    result = doctest.testmod(explain, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 5 and result.failed == 0


def test_the_title_follows_the_notation_it_is_rendered_in() -> None:
    # The derivation is built in degree notation; rendered in the notes' order notation
    # its title must say order k = 2 too, not only its body.
    d = explain.basis([0, 0, 1, 2, 3, 3], 1)
    assert d.to_text().splitlines()[0].endswith("degree p = 1")
    assert "order k = 2" in d.to_text(notation="order").splitlines()[0]
    assert "order k = 2" in d.to_markdown(notation="order").splitlines()[0]
