#!/usr/bin/env bash
# The Python package's tests: a virtual environment (target/python-venv), the package installed
# from the repository as the README says (`pip install ./python`), and its pytest suite (the
# package against the command line, the Dask example on a local cluster, the notebooks).
#
#   scripts/python_tests.sh deps     # only the virtual environment and the pinned test packages
#   scripts/python_tests.sh          # the above, the package, every test but the widget's
#   scripts/python_tests.sh widget   # the notebook widget in headless Chromium: needs web/dist
#                                    # (web/build.sh) and web/test's packages (npm ci); copies
#                                    # the bundle into the package (python/edla/web/) first
#
# The package is built with the workspace's dev profile (MATURIN_PEP517_ARGS), so that it reuses
# what `cargo test` compiled; a user's `pip install ./python` builds it optimised.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-tests}"
venv="$PWD/target/python-venv"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --disable-pip-version-check -r python/requirements-test.txt
[ "$mode" = deps ] && exit 0

if [ "$mode" = widget ]; then
  [ -f web/dist/edla_web_bg.wasm ] || { echo "python_tests.sh widget: no web/dist: run web/build.sh" >&2; exit 1; }
  [ -d web/test/node_modules/playwright-core ] || { echo "python_tests.sh widget: run npm ci in web/test" >&2; exit 1; }
  rm -rf python/edla/web
  mkdir -p python/edla/web
  cp -r web/dist/index.html web/dist/edla_web.js web/dist/edla_web_bg.wasm web/dist/imagery python/edla/web/
fi
MATURIN_PEP517_ARGS="--profile dev" "$venv/bin/python" -m pip install -q --disable-pip-version-check \
  --force-reinstall --no-deps ./python
# The command line the package is checked against: the workspace's debug build as `cargo test`
# builds it (`--no-run`: nothing to do after it; `cargo build --bin edla` would build it again
# without the dev-dependencies' features, the renderer and the app with it: ~2 min in CI).
cargo test -q --no-run --test cli
export EDLA_CLI="$PWD/target/debug/edla"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/edla-xdg}"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
export WGPU_BACKEND="${WGPU_BACKEND:-vulkan}"
# From the repository root, so that python/edla (the sources, without the native module) is not
# what `import edla` finds.
if [ "$mode" = widget ]; then
  "$venv/bin/python" -m pytest -q -p no:cacheprovider python/tests/test_widget.py
else
  "$venv/bin/python" -m pytest -q -p no:cacheprovider python/tests --ignore=python/tests/test_widget.py
fi
