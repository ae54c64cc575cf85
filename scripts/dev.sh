#!/usr/bin/env bash
# The contributor's quick inner loop: the extension built in place (no wheel, no install)
# and pytest run on the source tree. The full fresh-venv run stays `scripts/check.sh`.
#
#   bash scripts/dev.sh setup          once: a virtual environment with the test extras
#   bash scripts/dev.sh build          the extension, into python/knotwork/ (ignored by git)
#   bash scripts/dev.sh test [ARGS]    build, then pytest ARGS (default: tests -q -x)
#   bash scripts/dev.sh python [ARGS]  the venv's python with the source tree on its path
#
# KNOTWORK_DEV_VENV picks the environment (default build/dev-venv); several checkouts
# (git worktrees) may share one, since knotwork itself is never installed into it.
set -euo pipefail
cd "$(dirname "$0")/.."

VENV="${KNOTWORK_DEV_VENV:-build/dev-venv}"
PY="$VENV/bin/python"

setup() {
    python3 -m venv "$VENV"
    "$PY" -m pip install --quiet --upgrade pip
    # The test extras of pyproject.toml, without building knotwork itself.
    mapfile -t deps < <("$PY" - <<'EOF'
import tomllib
with open("pyproject.toml", "rb") as f:
    meta = tomllib.load(f)["project"]
print("\n".join(meta["dependencies"] + meta["optional-dependencies"]["test"]))
EOF
)
    "$PY" -m pip install --quiet "${deps[@]}" maturin
}

build() {
    # An optimised build without link-time optimisation: a few times faster to link.
    PYO3_PYTHON="$PY" cargo build --quiet --profile dev-release -p knotwork-python
    rm -f python/knotwork/_core*.so
    cp target/dev-release/lib_core.so "python/knotwork/_core$("$PY" -c \
        'import sysconfig; print(sysconfig.get_config_var("EXT_SUFFIX"))')"
}

[ -x "$PY" ] || [ "${1:-}" = setup ] || { echo "no $VENV: run 'bash scripts/dev.sh setup' first" >&2; exit 2; }
export PYTHONPATH="$PWD/python${PYTHONPATH:+:$PYTHONPATH}"
case "${1:-test}" in
    setup) setup ;;
    build) build ;;
    test) shift || true; build; "$PY" -m pytest -p no:cacheprovider "${@:-tests}" ;;
    python) shift; "$PY" "$@" ;;
    *) echo "usage: bash scripts/dev.sh setup|build|test [pytest args]|python [args]" >&2; exit 2 ;;
esac
