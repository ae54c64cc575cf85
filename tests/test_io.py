"""The JSON save format, its shipped JSON Schema, and the ``knotwork`` command.

Expected points come from the notes' degree 1 exercise on four points (the README's
minimal curve): ``P(u) = (1-u) p0 + u p1`` on ``[0, 1]``, ``(2-u) p1 + (u-1) p2`` on
``[1, 2]``, ``(3-u) p2 + (u-2) p3`` on ``[2, 3]`` with ``p = (0,0), (1,1), (2,0), (3,1)``.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from importlib import resources
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import pytest

import knotwork as kw
from knotwork import Bezier, BSpline, FormatError
from knotwork.cli import main
from knotwork.io import schema

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*.json"))
NOTES_DEGREE1 = ROOT / "examples" / "notes-degree1.json"
README_MINIMAL = (
    '{"degree": 1, "knots": [0, 0, 1, 2, 3, 3], "control_points": [[0, 0], [1, 1], [2, 0], [3, 1]]}'
)
P4 = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]])


def _notes_degree1(u: float) -> list[float]:
    """The notes' piecewise-linear exercise, written out."""
    p0, p1, p2, p3 = P4
    if u <= 1:
        return list((1 - u) * p0 + u * p1)
    if u <= 2:
        return list((2 - u) * p1 + (u - 1) * p2)
    return list((3 - u) * p2 + (u - 2) * p3)


def _validator() -> jsonschema.protocols.Validator:
    spec = schema()
    cls = jsonschema.validators.validator_for(spec)
    cls.check_schema(spec)
    return cls(spec)


CURVES = [
    pytest.param(lambda: BSpline([0, 0, 1, 2, 3, 3], P4, 1), id="bspline"),
    pytest.param(lambda: BSpline.clamped([[0, 0, 0], [1, 2, 3], [2, 2, 1], [4, 0, 1]], 3), id="3d"),
    pytest.param(lambda: BSpline.clamped([0.0, 1.0, -1.0, 2.0], 2), id="scalar"),
    pytest.param(lambda: BSpline.unclamped(P4, 2, domain=(0, 1)), id="unclamped-mapped"),
    pytest.param(lambda: BSpline.closed([[0, 0], [1, 0], [1, 1], [0, 1]], 3), id="closed"),
    pytest.param(
        lambda: BSpline([0, 0.1, 0.35, 0.7, 1.0], [1 / 3, 2 / 7, 0.1], 1), id="non-dyadic"
    ),
    pytest.param(lambda: Bezier([[0, 0], [1, 2], [3, 2], [4, 0]]), id="bezier"),
    pytest.param(lambda: Bezier([0.0, 5.0, -2.0]), id="scalar-bezier"),
]


# ---------------------------------------------------------------------------------------
# The save format
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("make", CURVES)
def test_save_load_round_trip(make: Any, tmp_path: Path) -> None:
    curve = make()
    path = tmp_path / "curve.json"
    kw.save(curve, path)
    assert path.read_text(encoding="utf-8").endswith("\n")
    assert [p.name for p in tmp_path.iterdir()] == ["curve.json"]  # no temporary left over
    back = kw.load(path)
    assert type(back) is type(curve)
    # repr(float) in JSON is exact: the round trip is bitwise.
    assert back == curve
    a, b = curve.domain
    u = np.linspace(a, b, 11)
    np.testing.assert_array_equal(back(u), curve(u))
    assert back(u).shape == curve(u).shape
    assert kw.load(str(path)) == curve  # a str path works as well as a Path
    assert kw.loads(kw.dumps(curve)) == curve
    assert kw.loads(kw.dumps(curve, indent=None)) == curve
    assert kw.from_dict(kw.to_dict(curve)) == curve


def test_save_replaces_an_existing_file(tmp_path: Path) -> None:
    path = tmp_path / "curve.json"
    path.write_text("old contents that are not a curve")
    curve = Bezier([[0, 0], [1, 1]])
    kw.save(curve, path)
    assert kw.load(path) == curve


def test_the_readme_minimal_form_loads_as_it_stands() -> None:
    curve = kw.loads(README_MINIMAL)
    assert isinstance(curve, BSpline)
    assert curve.degree == 1
    assert not curve.periodic
    np.testing.assert_array_equal(curve.knots, [0, 0, 1, 2, 3, 3])
    np.testing.assert_array_equal(curve.control_points, P4)
    u = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
    np.testing.assert_allclose(curve(u), [_notes_degree1(x) for x in u], rtol=0, atol=1e-15)
    # The shipped example is the same curve.
    assert kw.load(NOTES_DEGREE1) == curve


def test_to_dict_is_the_documented_form() -> None:
    data = kw.to_dict(kw.loads(README_MINIMAL))
    assert data == {
        "format": "knotwork",
        "version": 1,
        "kind": "bspline",
        "degree": 1,
        "knots": [0.0, 0.0, 1.0, 2.0, 3.0, 3.0],
        "control_points": P4.tolist(),
    }
    closed = kw.to_dict(BSpline.closed([[0, 0], [1, 0], [1, 1]], 2))
    assert closed["periodic"] is True
    bezier = kw.to_dict(Bezier([[0, 0], [1, 1]]))
    assert bezier == {
        "format": "knotwork",
        "version": 1,
        "kind": "bezier",
        "control_points": [[0.0, 0.0], [1.0, 1.0]],
    }
    with pytest.raises(TypeError, match="curve must be a Bezier, BSpline or NURBS, got str"):
        kw.to_dict("not a curve")  # type: ignore[arg-type]


def test_optional_fields_load() -> None:
    curve = kw.from_dict(
        {
            "format": "knotwork",
            "version": 1,
            "kind": "bspline",
            "name": "the notes' degree 1 exercise",
            "periodic": False,
            **json.loads(README_MINIMAL),
        }
    )
    assert curve == kw.loads(README_MINIMAL)
    bezier = kw.from_dict({"kind": "bezier", "control_points": [[0, 0], [1, 2], [3, 0]]})
    assert bezier == Bezier([[0, 0], [1, 2], [3, 0]])


# ---------------------------------------------------------------------------------------
# The JSON Schema
# ---------------------------------------------------------------------------------------


def test_the_schema_ships_in_the_package_and_is_a_valid_schema() -> None:
    text = resources.files("knotwork").joinpath("schema/curve.schema.json").read_text("utf-8")
    assert json.loads(text) == schema()
    _validator()  # check_schema raises on an invalid schema


def test_there_are_examples() -> None:
    names = {p.name for p in EXAMPLES}
    assert {"notes-degree1.json", "clamped-cubic.json"} <= names


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_every_example_validates_and_loads(path: Path) -> None:
    data = json.loads(path.read_text(encoding="utf-8"))
    _validator().validate(data)
    curve = kw.load(path)
    a, b = curve.domain
    assert np.all(np.isfinite(curve(np.linspace(a, b, 11))))


def test_the_clamped_cubic_example_has_the_corrected_nine_knots() -> None:
    # SEED-NOTES errata: degree 3 on five points needs n + k + 1 = 9 knots.
    curve = kw.load(ROOT / "examples" / "clamped-cubic.json")
    assert curve.degree == 3
    assert len(curve.knots) == 9
    # Clamped: it passes through its first and last control points.
    np.testing.assert_array_equal(curve(list(curve.domain)), curve.control_points[[0, -1]])


@pytest.mark.parametrize("make", CURVES)
def test_to_dict_output_validates(make: Any) -> None:
    data = kw.to_dict(make())
    _validator().validate(data)
    _validator().validate(json.loads(kw.dumps(make())))


def test_the_readme_minimal_form_validates() -> None:
    _validator().validate(json.loads(README_MINIMAL))


GOOD = json.loads(README_MINIMAL)
# fmt: off
REJECTED = [
    pytest.param({**GOOD, "colour": "red"}, FormatError, id="unknown-field"),
    pytest.param({k: v for k, v in GOOD.items() if k != "knots"}, FormatError, id="missing-knots"),
    pytest.param({k: v for k, v in GOOD.items() if k != "degree"}, FormatError, id="no-degree"),
    pytest.param({"degree": 1, "knots": [0, 0, 1, 1]}, FormatError, id="no-control-points"),
    pytest.param({**GOOD, "degree": True}, FormatError, id="bool-degree"),
    pytest.param({**GOOD, "degree": "1"}, FormatError, id="string-degree"),
    pytest.param({**GOOD, "degree": -1}, kw.DegreeError, id="negative-degree"),
    pytest.param({**GOOD, "kind": "nurbs"}, FormatError, id="unknown-kind"),
    pytest.param({**GOOD, "version": 2}, FormatError, id="version-2"),
    pytest.param({**GOOD, "format": "svg"}, FormatError, id="wrong-format"),
    pytest.param({**GOOD, "periodic": "yes"}, FormatError, id="periodic-string"),
    pytest.param({**GOOD, "name": 7}, FormatError, id="name-not-a-string"),
    pytest.param({**GOOD, "control_points": [["a", 0]] * 4}, FormatError, id="string-point"),
    pytest.param({**GOOD, "knots": "001233"}, FormatError, id="knots-string"),
    pytest.param({"kind": "bezier", "knots": [0, 1], "control_points": [0, 1]}, FormatError,
                 id="bezier-with-knots"),
    pytest.param({"kind": "bezier", "periodic": True, "control_points": [0, 1]}, FormatError,
                 id="bezier-with-periodic"),
    pytest.param({"kind": "bezier", "degree": 1, "control_points": [0, 1]}, FormatError,
                 id="bezier-with-degree"),
    pytest.param([GOOD], FormatError, id="not-an-object"),
]
# fmt: on


@pytest.mark.parametrize(("data", "error"), REJECTED)
def test_the_schema_rejects_what_from_dict_rejects(data: Any, error: type[Exception]) -> None:
    with pytest.raises(error):
        kw.from_dict(data)
    with pytest.raises(jsonschema.ValidationError):
        _validator().validate(data)


# ---------------------------------------------------------------------------------------
# The command line
# ---------------------------------------------------------------------------------------


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "knotwork.cli", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
        check=False,
    )


def _points(stdout: str) -> list[list[float]]:
    return [[float(x) for x in line.split()] for line in stdout.splitlines()]


def test_eval_in_a_subprocess() -> None:
    result = _run("eval", "examples/notes-degree1.json", "--u", "0", "0.5", "1")
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    # One point per line, coordinates separated by spaces.
    assert result.stdout.splitlines() == ["0.0 0.0", "0.5 0.5", "1.0 1.0"]
    assert _points(result.stdout) == [_notes_degree1(u) for u in (0, 0.5, 1)]


def test_eval_through_main(capsys: pytest.CaptureFixture[str]) -> None:
    u = [0.0, 0.25, 1.0, 1.5, 2.0, 2.75, 3.0]
    status = main(["eval", str(NOTES_DEGREE1), "--u", *map(str, u)])
    out, err = capsys.readouterr()
    assert status == 0
    assert err == ""
    assert len(out.splitlines()) == len(u)
    np.testing.assert_allclose(_points(out), [_notes_degree1(x) for x in u], rtol=0, atol=1e-15)


def test_eval_prints_full_precision(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # P(u) = u on [0, 1]: the printed value must read back as the same float.
    path = tmp_path / "line.json"
    path.write_text('{"degree": 1, "knots": [0, 0, 1, 1], "control_points": [0, 1]}')
    assert main(["eval", str(path), "--u", "0.1", str(1 / 3)]) == 0
    out = capsys.readouterr().out
    assert [float(line) for line in out.splitlines()] == [0.1, 1 / 3]


def test_eval_a_bezier_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bezier.json"
    kw.save(Bezier([[0, 0], [1, 2], [3, 0]]), path)
    assert main(["eval", str(path), "--u", "0.5"]) == 0
    # (1-u)^2 p0 + 2u(1-u) p1 + u^2 p2 at u = 1/2: p0/4 + p1/2 + p2/4 = (1/2 + 3/4, 1).
    assert _points(capsys.readouterr().out) == [[1.25, 1.0]]


def test_eval_extrapolate(capsys: pytest.CaptureFixture[str]) -> None:
    # The last span (3-u) p2 + (u-2) p3 continued to u = 4: -p2 + 2 p3 = (4, 2).
    assert main(["eval", str(NOTES_DEGREE1), "--u", "4", "--extrapolate"]) == 0
    assert _points(capsys.readouterr().out) == [[4.0, 2.0]]


def test_eval_derivative() -> None:
    # The derivative of the notes' piecewise line: p1 - p0 on [0, 1), p2 - p1 on [1, 2).
    result = _run(
        "eval", "examples/notes-degree1.json", "--u", "0", "0.5", "1.5", "--derivative", "1"
    )
    assert result.returncode == 0, result.stderr
    assert _points(result.stdout) == [[1.0, 1.0], [1.0, 1.0], [1.0, -1.0]]


def test_eval_derivative_of_a_quadratic(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # P(u) = 2u(1-u) + 4u^2 = 2u + 2u^2 on [0, 1]: P'(u) = 2 + 4u.
    path = tmp_path / "quadratic.json"
    kw.save(BSpline.clamped([0.0, 1.0, 4.0], 2), path)
    assert main(["eval", str(path), "--u", "0", "0.5", "1", "--derivative", "1"]) == 0
    assert _points(capsys.readouterr().out) == [[2.0], [4.0], [6.0]]


def test_info(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["info", str(NOTES_DEGREE1)]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    assert out.splitlines() == [
        "<BSpline degree=1 dim=2 n_control=4 domain=[0, 3]>",
        "control_points: [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]]",
        "knots: [0.0, 0.0, 1.0, 2.0, 3.0, 3.0]",
    ]


def test_info_in_a_subprocess() -> None:
    result = _run("info", "examples/clamped-cubic.json")
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[0] == "<BSpline degree=3 dim=2 n_control=5 domain=[0, 2]>"
    assert "knots: [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0]" in result.stdout


def _bad_files(tmp_path: Path) -> dict[str, tuple[list[str], str]]:
    """Arguments of a failing command and a regex its stderr must match."""
    erratum = tmp_path / "erratum.json"
    erratum.write_text(
        '{"degree": 3, "knots": [0, 0, 0, 0, 1, 2, 2, 2], "control_points": '
        "[[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]]}"
    )
    broken = tmp_path / "broken.json"
    broken.write_text('{"degree": 1, "knots": [0, 0, 1, 2, 3, 3], ')
    missing = tmp_path / "missing.json"
    notes = str(NOTES_DEGREE1)
    return {
        "missing-file": (
            ["eval", str(missing), "--u", "0"],
            rf"No such file or directory: '{missing}'",
        ),
        "bad-curve": (
            ["eval", str(erratum), "--u", "0"],
            rf"{erratum}: knots must number n_control \+ degree \+ 1 = 5 \+ 3 \+ 1 = 9 .*got 8",
        ),
        "invalid-json": (["info", str(broken)], rf"{broken}: not valid JSON"),
        "u-above-domain": (
            ["eval", notes, "--u", "0", "4"],
            r"u must lie in the domain \[0, 3\], got u = 4 \(pass extrapolate=True",
        ),
        "u-below-domain": (
            ["eval", notes, "--u", "-0.5"],
            r"u must lie in the domain \[0, 3\], got u = -0\.5",
        ),
        "u-nan": (["eval", notes, "--u", "nan"], r"u must be finite: u\[0\] = NaN"),
        "info-missing-file": (["info", str(missing)], "No such file or directory"),
    }


BAD = [
    "missing-file",
    "bad-curve",
    "invalid-json",
    "u-above-domain",
    "u-below-domain",
    "u-nan",
    "info-missing-file",
]


@pytest.mark.parametrize("case", BAD)
def test_bad_input_exits_2_with_a_message(
    case: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args, message = _bad_files(tmp_path)[case]
    assert main(args) == 2
    out, err = capsys.readouterr()
    assert out == ""  # no partial output: u is checked before anything is printed
    assert err.startswith("knotwork: error: ")
    assert len(err.splitlines()) == 1
    assert re.search(message, err), err
    assert "Traceback" not in err
    assert "panic" not in err.lower()


@pytest.mark.parametrize("case", ["missing-file", "bad-curve", "u-above-domain"])
def test_bad_input_exits_2_in_a_subprocess(case: str, tmp_path: Path) -> None:
    args, message = _bad_files(tmp_path)[case]
    result = _run(*args)
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr.startswith("knotwork: error: ")
    assert "Traceback" not in result.stderr
    assert re.search(message, result.stderr), result.stderr


@pytest.mark.parametrize(
    "args",
    [
        pytest.param([], id="no-command"),
        pytest.param(["eval", "examples/notes-degree1.json"], id="no-u"),
        pytest.param(["eval", "examples/notes-degree1.json", "--u", "x"], id="u-not-a-number"),
        pytest.param(["frobnicate"], id="unknown-command"),
    ],
)
def test_usage_errors_exit_2(args: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(args)
    assert info.value.code == 2
    assert "usage: knotwork" in capsys.readouterr().err


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"knotwork {kw.__version__}"
