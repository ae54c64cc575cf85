"""Shared test settings.

The property tests (hypothesis) run a fixed set of examples by default, so that a red
run of `scripts/check.sh` or CI is the code's doing and can be rerun; set
``HYPOTHESIS_PROFILE=explore`` to draw new examples on every run.
"""

from __future__ import annotations

import os

from hypothesis import settings

settings.register_profile("reproducible", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "reproducible"))
