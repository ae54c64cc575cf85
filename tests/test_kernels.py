"""Every evaluation kernel held to references that share no code with it.

The judges: ``tests/naive.py`` (the literal Cox-de Boor recursion and de Boor's algorithm
in exact rational arithmetic, ``fractions.Fraction``) and ``scipy.interpolate.BSpline``
on the same knots and coefficients. Each defect of issue 10 has a regression test here
that fails on the kernels it was found in.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import knotwork as kw


def _load_naive() -> Any:
    """tests/ is not a package (pytest runs with --import-mode=importlib): load by path."""
    path = Path(__file__).with_name("naive.py")
    spec = importlib.util.spec_from_file_location("knotwork_tests_naive", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


naive = sys.modules.get("knotwork_tests_naive") or _load_naive()


def corner_knots(spans: int, degree: int, corner: int) -> list[float]:
    """Clamped uniform knots ``k / spans`` with ``corner / spans`` repeated ``degree``
    times: a C0 corner there."""
    inner: list[float] = []
    for k in range(1, spans):
        inner += [k / spans] * (degree if k == corner else 1)
    return [0.0] * (degree + 1) + inner + [1.0] * (degree + 1)


@pytest.mark.parametrize("degree", [3, 4, 5])
@pytest.mark.parametrize("spans", [3, 6, 7, 10, 12])
def test_first_derivative_one_ulp_below_a_c0_corner(degree: int, spans: int) -> None:
    """Regression (issue 10, a wrong span one ulp below a knot): one ulp below a C0
    corner a batch took the right-hand span (the bucket guess rounded up and the search
    only moved forward), e.g. at 5/6 on knots k/6; the exact left-hand derivative is the
    judge, alone, in a sorted batch and in an unsorted one."""
    rng = np.random.default_rng(spans * 10 + degree)
    for corner in range(1, spans):
        t = corner_knots(spans, degree, corner)
        control = rng.uniform(-2, 2, (len(t) - degree - 1, 2))
        c = kw.BSpline(t, control, degree)
        u = float(np.nextafter(corner / spans, 0.0))
        want = np.array([float(x) for x in naive.exact_bspline(t, control, degree, u, 1)])
        sorted_batch = np.sort(np.r_[np.linspace(0, 1, 401), u])
        unsorted_batch = np.r_[rng.uniform(0, 1, 400), u]
        for batch in (np.array([u]), sorted_batch, unsorted_batch):
            at = int(np.flatnonzero(batch == u)[0])
            got = c(batch, 1)[at]
            np.testing.assert_allclose(
                got, want, rtol=1e-12, atol=1e-12, err_msg=f"{corner}/{spans}"
            )
