"""Every interop module imports its peer only when a conversion is called."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import knotwork

# The folder that holds the knotwork this test imported: the source tree in the quick
# loop (scripts/dev.sh), site-packages when the wheel is installed (CI), whose source
# tree has no compiled _core.
PACKAGE_ROOT = Path(knotwork.__file__).resolve().parents[1]


def _run(code: str) -> str:
    """What ``code`` prints in a fresh interpreter that imports the knotwork under test."""
    env = {"PYTHONPATH": str(PACKAGE_ROOT)}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_importing_knotwork_and_interop_loads_no_peer() -> None:
    code = (
        "import sys, knotwork\n"
        "import knotwork.interop.scipy, knotwork.interop.geomdl\n"
        "import knotwork.interop.rhino, knotwork.interop.occt\n"
        "c = knotwork.BSpline.clamped([[0, 0], [1, 1], [2, 0]], 2)\n"
        "c(0.5); c.insert_knot(0.5)\n"
        "print(sorted({'scipy', 'geomdl', 'rhino3dm', 'OCP'} & set(sys.modules)))\n"
    )
    assert _run(code).strip() == "[]"


def test_a_missing_peer_names_its_extra() -> None:
    code = (
        "import sys; sys.modules['rhino3dm'] = None\n"
        "import knotwork\n"
        "try:\n"
        "    knotwork.Bezier([[0, 0], [1, 1]]).to_rhino()\n"
        "except ImportError as e:\n"
        "    print(e)\n"
    )
    assert 'pip install "knotwork[rhino]"' in _run(code)
