#!/usr/bin/env bash
# Installs what EDLA's build and tests need on a fresh Debian 12 machine (idempotent; safe to
# run again). Run as root (or with sudo available).
#   - the Rust toolchain's clippy and rustfmt components;
#   - the software rasterizers the renderer uses when there is no GPU: lavapipe (Vulkan,
#     mesa-vulkan-drivers + libvulkan1) and llvmpipe through EGL (libegl1, libegl-mesa0,
#     libgl1-mesa-dri);
#   - for the browser build and its test: chromium (headless, WebGL2 through SwiftShader),
#     nodejs and npm (playwright-core drives chromium). web/build.sh adds
#     the wasm32 target and wasm-bindgen-cli itself;
#   - for the native window's check (scripts/native_window.sh): Xvfb, xdotool and ImageMagick.
set -euo pipefail

have() { command -v "$1" >/dev/null 2>&1; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; elif have sudo; then sudo "$@"; else echo "setup: need root for: $*" >&2; return 1; fi; }

if ! have cargo; then
  echo "setup: cargo not found: install the Rust toolchain (rustup) first" >&2
  exit 1
fi
rustup component add clippy rustfmt >/dev/null 2>&1 || true

apt_packages=(mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri chromium xvfb xdotool imagemagick)
command -v node >/dev/null 2>&1 || apt_packages+=(nodejs)
command -v npm >/dev/null 2>&1 || apt_packages+=(npm)
missing=()
for p in "${apt_packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "setup: ok ($(cargo --version); ${apt_packages[*]} present)"
