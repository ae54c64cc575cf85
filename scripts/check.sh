#!/usr/bin/env bash
# Every check of the project: Rust format, lints and tests, and a build with the declared
# minimum Rust; the Python package built once as an abi3 wheel, installed into a fresh
# virtual environment with its test extras (ruff, mypy, the stub check, pytest) and under
# the lowest declared Python (a smoke test). Installs what it needs itself (pip, cargo);
# needs python3 and cargo.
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

step "fuzz the core for 60 s (crates/knotwork/examples/fuzz.rs; panics, hangs and NaN fail)"
# A bounded run with a fixed seed; crates/knotwork/README.md documents the longer run and
# the finding still open (a self_intersections that takes over a minute, which this seed
# does not reach).
cargo run --release --quiet -p knotwork --example fuzz -- \
    --seconds "${KNOTWORK_FUZZ_SECONDS:-60}" --seed "${KNOTWORK_FUZZ_SEED:-1}" --fail-on panic,hang,nan

# The Rust that Cargo.toml declares (rust-version) builds everything too; where that
# toolchain is not installed the step says so (no toolchain is downloaded here).
RUST_DECLARED="$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml)"
step "cargo +$RUST_DECLARED.0 build (the declared minimum Rust)"
if [ "$(rustc --version | cut -d' ' -f2)" = "$RUST_DECLARED.0" ]; then
    echo "the default rustc is $RUST_DECLARED.0: the steps above built everything with it"
elif rustup run "$RUST_DECLARED.0" rustc --version >/dev/null 2>&1; then
    # The binding's test harness cannot link outside Python (extension-module): its
    # library, and every target of the core.
    cargo "+$RUST_DECLARED.0" build --workspace --quiet
    cargo "+$RUST_DECLARED.0" build -p knotwork --all-targets --quiet
else
    echo "Rust $RUST_DECLARED is not installed (rustup toolchain list): step skipped"
fi

step "fresh virtual environment: $VENV"
rm -rf "$VENV"
"$PYTHON" -m venv "$VENV"
"$VENV/bin/python" -m pip install --quiet --upgrade pip
"$VENV/bin/python" -m pip install --quiet "maturin>=1.7,<2"

step "one abi3 wheel, built once: every check below installs this file"
rm -rf build/wheels
"$VENV/bin/maturin" build --release --quiet --out build/wheels -i "$VENV/bin/python"
WHEEL="$(ls build/wheels/knotwork-*-abi3-*.whl)"
echo "$WHEEL"
"$VENV/bin/python" -m pip install --quiet "$WHEEL[test]"

# The lowest Python pyproject.toml declares (requires-python), with the lowest numpy it
# declares: the same wheel installed and the smoke test run (scripts/smoke.py).
PY_LOWEST="$(sed -n 's/^requires-python = ">=\(.*\)"/\1/p' pyproject.toml)"
NUMPY_LOWEST="$(sed -n 's/^dependencies = \["numpy>=\(.*\)"\]/\1/p' pyproject.toml)"
step "smoke test under Python $PY_LOWEST with numpy $NUMPY_LOWEST"
LOWEST=""
for candidate in "python$PY_LOWEST" "$HOME"/.pyenv/versions/"$PY_LOWEST".*/bin/python; do
    # A pyenv shim exists for every version but runs only the selected ones: try it.
    if "$candidate" -c "import sys" >/dev/null 2>&1; then LOWEST="$candidate"; break; fi
done
if [ -n "$LOWEST" ]; then
    rm -rf "$VENV-lowest"
    "$LOWEST" -m venv "$VENV-lowest"
    "$VENV-lowest/bin/python" -m pip install --quiet "numpy==$NUMPY_LOWEST.*" "$WHEEL"
    (cd "$VENV-lowest" && bin/python "$OLDPWD/scripts/smoke.py")
else
    echo "Python $PY_LOWEST is not installed (python$PY_LOWEST, ~/.pyenv/versions): step skipped"
fi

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
