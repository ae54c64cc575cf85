#!/usr/bin/env bash
# Every check of the project: Rust format, lints and tests; the Python package built and
# installed into a fresh virtual environment with its test extras; ruff, mypy, the stub
# check, and pytest. Installs what it needs itself (pip, cargo); needs python3 and cargo.
set -euo pipefail
cd "$(dirname "$0")/.."

VENV="${KNOTWORK_VENV:-build/check-venv}"
PYTHON="${PYTHON:-python3}"

step() { printf '\n==> %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy -D warnings"
cargo clippy --workspace --all-targets -- -D warnings

step "cargo test (core crate)"
# The binding crate links against the interpreter only when loaded by Python, so its
# code is tested through pytest; the core crate holds all the mathematics.
cargo test -p knotwork

step "fresh virtual environment: $VENV"
rm -rf "$VENV"
"$PYTHON" -m venv "$VENV"
"$VENV/bin/python" -m pip install --quiet --upgrade pip
"$VENV/bin/python" -m pip install --quiet ".[test]"

step "ruff"
"$VENV/bin/ruff" check python tests
"$VENV/bin/ruff" format --check python tests

step "mypy (strict) and stubtest"
"$VENV/bin/mypy" python/knotwork
# Run from outside the checkout so that the installed package is the one checked.
(cd "$VENV" && bin/python -m mypy.stubtest knotwork._core)

step "chromium for the studio's browser tests"
if ! command -v chromium >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        apt-get update -qq && apt-get install -y -qq chromium >/dev/null
    else
        echo "chromium is not installed and cannot be installed here (not root):" \
            "the browser tests will be skipped"
    fi
fi

step "pytest (tests, and the docstring examples of the installed package)"
"$VENV/bin/python" -m pytest tests -q -p no:cacheprovider
(cd "$VENV" && bin/python -m pytest -q -p no:cacheprovider --doctest-modules \
    --pyargs knotwork -o addopts="" -o testpaths="")
