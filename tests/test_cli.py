"""``knotwork explain basis|knots|de-casteljau``: the notes' derivations in a terminal.

Reference values: the lecture notes' exercise "degree 1, 4 control points" (knots
(0, 0, 1, 2, 3, 3), ``P(u) = (2 - u) p_1 + (u - 1) p_2`` on [1, 2]); SEED-NOTES'
errata for the misprinted knot vectors (eight knots for degree 3 on five points,
(0, 1, 2, 3, 4, 5, 6, 8) for the periodic cubic).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from knotwork.cli import main

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    status = main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


def error(capsys: pytest.CaptureFixture[str], *argv: str) -> str:
    status, out, err = run(capsys, *argv)
    assert status == 2, (out, err)
    assert out == ""
    assert err.startswith("knotwork: error: "), err
    return err


# --------------------------------------------------------------------------- basis


def test_basis_degree1_four_points_gives_the_notes_pieces(
    capsys: pytest.CaptureFixture[str],
) -> None:
    status, out, err = run(capsys, "explain", "basis", "--degree", "1", "--points", "4")
    assert status == 0 and err == ""
    assert "knots (0, 0, 1, 2, 3, 3)" in out
    assert "P(u) = (1 - u) p_0 + u p_1" in out
    assert "P(u) = (2 - u) p_1 + (u - 1) p_2   for 1 <= u < 2" in out
    assert "P(u) = (3 - u) p_2 + (u - 2) p_3   for 2 <= u <= 3" in out
    assert "N_{1,1}(u) = 2 - u   for 1 <= u < 2" in out  # degree notation by default
    assert "N_{0,2}" not in out


def test_basis_order_notation(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(
        capsys, "explain", "basis", "--degree", "1", "--points", "4", "--notation", "order"
    )
    assert status == 0
    assert out.startswith("Cox-de Boor recursion: B-spline basis functions of order k = 2")
    assert "N_{1,2}(u) = 2 - u   for 1 <= u < 2" in out
    assert "N_{i,k}(u) = (u - u_i)/(u_{i+k-1} - u_i) N_{i,k-1}(u)" in out
    assert "0/0 = 0" in out


def test_basis_from_knots_is_the_same(capsys: pytest.CaptureFixture[str]) -> None:
    _, from_points, _ = run(capsys, "explain", "basis", "--degree", "1", "--points", "4")
    status, from_knots, _ = run(
        capsys, "explain", "basis", "--degree", "1", "--knots", "0", "0", "1", "2", "3", "3"
    )
    assert status == 0
    assert from_knots == from_points


def test_basis_exact_knots(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(
        capsys, "explain", "basis", "--degree", "1", "--knots", "0", "0", "1/3", "0.5", "1", "1"
    )
    assert status == 0
    assert "for 1/3 <= u < 1/2" in out


def test_basis_latex_and_markdown(capsys: pytest.CaptureFixture[str]) -> None:
    status, latex, _ = run(
        capsys, "explain", "basis", "--degree", "2", "--points", "3", "--format", "latex"
    )
    assert status == 0
    assert "\\frac" in latex and "^{2}" in latex
    assert "\\begin{cases}" in latex
    status, md, _ = run(
        capsys, "explain", "basis", "--degree", "2", "--points", "3", "--format", "markdown"
    )
    assert status == 0
    assert md.startswith("### Cox-de Boor")
    assert "$" in md


@pytest.mark.parametrize("kind", ["clamped", "unclamped", "closed"])
def test_basis_kinds(capsys: pytest.CaptureFixture[str], kind: str) -> None:
    status, out, _ = run(
        capsys, "explain", "basis", "--degree", "2", "--points", "4", "--kind", kind
    )
    assert status == 0
    assert "The curve, span by span" in out
    if kind == "closed":
        assert "Closed B-spline curve" in out
        assert "knots (-2, -1, 0, 1, 2, 3, 4, 5, 6)" in out
    if kind == "unclamped":
        assert "knots (0, 1, 2, 3, 4, 5, 6)" in out


# --------------------------------------------------------------------------- knots


def test_knots_clamped_degree3_five_points(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(
        capsys, "explain", "knots", "--kind", "clamped", "--points", "5", "--degree", "3"
    )
    assert status == 0
    assert "u = (0, 0, 0, 0, 1, 2, 2, 2, 2): n + p + 2 = 9 knots, as required." in out
    assert "erratum" in out  # the notes print eight knots


def test_knots_order_notation_and_latex(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(
        capsys,
        "explain",
        "knots",
        "--kind",
        "unclamped",
        "--points",
        "4",
        "--degree",
        "3",
        "--notation",
        "order",
        "--format",
        "latex",
    )
    assert status == 0
    assert "\\subsection*" in out
    assert "k = 4" in out
    assert "u_{7}" in out


# --------------------------------------------------------------------------- de Casteljau


def test_de_casteljau_exact(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(
        capsys, "explain", "de-casteljau", "--points", "0,0 1,2 3,0", "--u", "0.25"
    )
    assert status == 0
    assert out.startswith("De Casteljau's algorithm at u = 1/4")
    assert "P_0^1 = 3/4 (0, 0) + 1/4 (1, 2) = (1/4, 1/2)" in out
    assert "P(1/4) = P_0^2 = (9/16, 3/4) (exact)." in out


def test_de_casteljau_several_u_and_separate_arguments(
    capsys: pytest.CaptureFixture[str],
) -> None:
    status, out, _ = run(
        capsys,
        "explain",
        "de-casteljau",
        "--points",
        "0,0",
        "1,2",
        "3,0",
        "--u",
        "0.25",
        "0.5",
        "0.75",
        "--format",
        "markdown",
    )
    assert status == 0
    assert out.count("### De Casteljau's algorithm at u = ") == 3


def test_de_casteljau_one_dimensional(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(capsys, "explain", "de-casteljau", "--points", "0 1 3", "--u", "1/2")
    assert status == 0
    assert "P(1/2) = P_0^2 = 5/4 (exact)." in out


# --------------------------------------------------------------------------- errors


def test_the_notes_eight_knots_are_refused_with_the_right_vector(
    capsys: pytest.CaptureFixture[str],
) -> None:
    eight = ["0", "0", "0", "0", "1", "2", "2", "2"]
    for extra in ([], ["--points", "5"]):
        err = error(capsys, "explain", "basis", "--degree", "3", "--knots", *eight, *extra)
        assert "9" in err
        assert "(0, 0, 0, 0, 1, 2, 2, 2, 2)" in err
        assert "erratum" in err


def test_the_notes_eight_knots_as_a_four_point_vector_on_request(
    capsys: pytest.CaptureFixture[str],
) -> None:
    eight = ["0", "0", "0", "0", "1", "2", "2", "2"]
    status, out, _ = run(
        capsys, "explain", "basis", "--degree", "3", "--knots", *eight, "--points", "4"
    )
    assert status == 0
    assert "4 control points" in out


def test_the_notes_periodic_knots_are_refused(capsys: pytest.CaptureFixture[str]) -> None:
    knots = ["0", "1", "2", "3", "4", "5", "6", "8"]
    err = error(capsys, "explain", "basis", "--degree", "3", "--knots", *knots)
    assert "(0, 1, 2, 3, 4, 5, 6, 7)" in err and "erratum" in err
    err = error(
        capsys, "explain", "basis", "--degree", "3", "--knots", *knots, "--kind", "unclamped"
    )
    assert "evenly spaced" in err


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["explain", "basis", "--degree", "1", "--knots", "0", "2", "1"], "non-decreasing"),
        (["explain", "basis", "--degree", "2", "--knots", "0", "0.1", "1"], "at least"),
        (["explain", "basis", "--degree", "1", "--knots", "0", "x", "1"], "knots[1]"),
        (["explain", "basis", "--degree", "1"], "--points"),
        (["explain", "basis", "--degree", "5", "--points", "3"], "at least"),
        (["explain", "basis", "--degree", "1", "--points", "4", "--kind", "open"], "clamped"),
        (["explain", "knots", "--kind", "periodic", "--points", "4", "--degree", "3"], "unclamped"),
        (["explain", "de-casteljau", "--points", "0,0 1,2", "--u", "1.5"], "[0, 1]"),
        (["explain", "de-casteljau", "--points", "0,0 1,2,3", "--u", "0.5"], "dimension"),
        (["explain", "de-casteljau", "--points", "0,0 1,", "--u", "0.5"], "1,"),
        (["explain", "de-casteljau", "--points", "0,0 1,2", "--u", "half"], "u"),
    ],
)
def test_errors_exit_2(capsys: pytest.CaptureFixture[str], argv: list[str], words: str) -> None:
    assert words in error(capsys, *argv)


def test_argparse_errors_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["explain", "basis", "--points", "4"])  # --degree is required
    assert exc.value.code == 2
    assert "--degree" in capsys.readouterr().err


# --------------------------------------------------------------------------- unchanged


def test_eval_and_info_still_work(capsys: pytest.CaptureFixture[str]) -> None:
    example = str(EXAMPLES / "notes-degree1.json")
    status, out, _ = run(capsys, "eval", example, "--u", "0", "3")
    assert status == 0
    assert len(out.splitlines()) == 2
    status, out, _ = run(capsys, "info", example)
    assert status == 0
    assert out.startswith("<BSpline degree=1")
