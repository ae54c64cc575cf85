"""knotwork.io's choice by extension, load / load_all / save, and the CLI's convert and
info on every format."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import knotwork as kw
from knotwork.cli import main

pytest.importorskip("ezdxf")
pytest.importorskip("svgelements")


def test_json_keeps_its_behaviour(tmp_path: Path) -> None:
    c = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
    for name in ("c.json", "c.curve", "noext"):  # any other extension is JSON, as before
        assert kw.io.save(c, tmp_path / name) == 0.0
        assert kw.io.load(tmp_path / name) == c == kw.load(tmp_path / name)
        assert kw.io.load_all(tmp_path / name) == [c]
        assert kw.io.json.load(tmp_path / name) == c
    assert kw.io.loads(kw.io.dumps(c)) == c and kw.io.from_dict(kw.io.to_dict(c)) == c
    assert kw.io.schema()["type"] == "object"
    with pytest.raises(kw.FormatError, match="holds one curve") as info:
        kw.io.save([c, c], tmp_path / "two.json")
    assert info.value.rule == "one_curve"


def test_extension_is_case_blind(tmp_path: Path) -> None:
    c = kw.NURBS.circle([0, 0], 2)
    kw.io.save(c, tmp_path / "C.DXF")
    (back,) = kw.io.load_all(tmp_path / "C.DXF")
    assert back == c


def test_load_wants_exactly_one_curve(tmp_path: Path) -> None:
    two = [kw.Bezier([[0, 0], [1, 1]]), kw.Bezier([[2, 2], [3, 1]])]
    kw.io.save(two, tmp_path / "two.dxf")
    with pytest.raises(kw.FormatError, match="use load_all") as info:
        kw.io.load(tmp_path / "two.dxf")
    assert info.value.rule == "one_curve" and info.value.value == 2
    assert len(kw.io.load_all(tmp_path / "two.dxf")) == 2


def test_save_refuses_what_is_not_curves(tmp_path: Path) -> None:
    for bad in ([], "curve", [kw.Bezier([[0, 0], [1, 1]]), 3], None):
        with pytest.raises(TypeError, match="curve_or_curves"):
            kw.io.save(bad, tmp_path / "x.dxf")
    assert not list(tmp_path.iterdir())


def test_missing_library_says_which_extra(tmp_path: Path, monkeypatch: Any) -> None:
    kw.io.save(kw.Bezier([[0, 0], [1, 1]]), tmp_path / "a.dxf")
    monkeypatch.setitem(sys.modules, "ezdxf", None)  # import ezdxf now fails
    with pytest.raises(ImportError, match=r"knotwork\[dxf\]"):
        kw.io.load_all(tmp_path / "a.dxf")
    monkeypatch.setitem(sys.modules, "svgelements", None)
    with pytest.raises(ImportError, match=r"knotwork\[svg\]"):
        kw.io.load_all(tmp_path / "a.svg")
    monkeypatch.setitem(sys.modules, "rhino3dm", None)
    with pytest.raises(ImportError, match=r"knotwork\[rhino\]"):
        kw.io.load_all(tmp_path / "a.3dm")
    for key in [k for k in sys.modules if k == "OCP" or k.startswith("OCP.")] + ["OCP"]:
        monkeypatch.setitem(sys.modules, key, None)  # OCCT's modules loaded earlier too
    for ext in ("step", "stp", "iges", "igs"):
        with pytest.raises(ImportError, match=r"knotwork\[cad\]"):
            kw.io.save(kw.Bezier([[0, 0], [1, 1]]), tmp_path / f"a.{ext}")


def test_peer_libraries_are_imported_only_when_used() -> None:
    import subprocess

    code = (
        "import sys, knotwork, knotwork.io, knotwork.io.dxf, knotwork.io.svg, "
        "knotwork.io.rhino, knotwork.io.step, knotwork.io.iges; "
        "print(sorted(m for m in ('ezdxf', 'svgelements', 'rhino3dm', 'OCP') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


# --- the CLI -------------------------------------------------------------------------------


def test_convert_dxf_to_svg_and_back(tmp_path: Path, capsys: Any) -> None:
    src = tmp_path / "in.dxf"
    curves = [
        kw.BSpline.clamped([[0, 0], [1, 3], [4, 2], [5, 0], [7, 1]], 3),
        kw.NURBS.circle([2, 2], 1),
    ]
    kw.io.save(curves, src)
    assert main(["convert", str(src), str(tmp_path / "out.svg")]) == 2  # the circle needs --tol
    assert "pass tol" in capsys.readouterr().err
    assert not (tmp_path / "out.svg").exists()
    assert main(["convert", str(src), str(tmp_path / "out.svg"), "--tol", "1e-9"]) == 0
    assert "2 curve(s) written within" in capsys.readouterr().out
    assert main(["convert", str(tmp_path / "out.svg"), str(tmp_path / "back.dxf")]) == 0
    assert "written exactly" in capsys.readouterr().out
    spline, circle = kw.io.load_all(tmp_path / "back.dxf")
    u = np.linspace(0, 1, 11)
    for i, piece in enumerate(curves[0].to_beziers()):
        np.testing.assert_allclose(spline(i + u), piece(u), atol=1e-12)
    x, y = (circle(np.linspace(*circle.domain, 200)) - 2).T
    assert np.abs(np.hypot(x, y) - 1).max() <= 1e-9


def test_convert_json_to_dxf(tmp_path: Path, capsys: Any) -> None:
    c = kw.NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, 0.5, 1])
    kw.io.save(c, tmp_path / "c.json")
    assert main(["convert", str(tmp_path / "c.json"), str(tmp_path / "c.dxf")]) == 0
    assert kw.io.load(tmp_path / "c.dxf") == c
    assert main(["convert", str(tmp_path / "c.dxf"), str(tmp_path / "back.json")]) == 0
    assert kw.io.load(tmp_path / "back.json") == c


def test_info_on_many_curves_and_skipped_content(tmp_path: Path, capsys: Any) -> None:
    import ezdxf

    doc = ezdxf.new("R2000")
    doc.modelspace().add_circle((0, 0), 1)
    doc.modelspace().add_line((0, 0), (1, 1))
    doc.modelspace().add_text("label")
    doc.saveas(tmp_path / "d.dxf")
    assert main(["info", str(tmp_path / "d.dxf")]) == 0
    out, err = capsys.readouterr()
    assert out.splitlines()[0] == "# curve 0"
    assert "<NURBS degree=2 dim=2 n_control=9 domain=[0, 1]>" in out and "weights:" in out
    assert "# curve 1" in out and "knotwork: warning:" in err and "1 x TEXT" in err


def test_convert_errors(tmp_path: Path, capsys: Any) -> None:
    assert main(["convert", str(tmp_path / "missing.svg"), str(tmp_path / "o.dxf")]) == 2
    assert "missing.svg" in capsys.readouterr().err
    (tmp_path / "empty.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg"/>')
    assert main(["convert", str(tmp_path / "empty.svg"), str(tmp_path / "o.dxf")]) == 2
    assert "no curves" in capsys.readouterr().err
