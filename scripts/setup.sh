#!/usr/bin/env bash
# Installs what EDLA's build and tests need on a fresh Debian 12 machine (idempotent; safe to
# run again). Run as root or with sudo available. Today the simulation core needs only the Rust
# toolchain; the renderer and web layers add their packages here as they land.
set -euo pipefail

need_cmd() { command -v "$1" >/dev/null 2>&1; }

if ! need_cmd cargo; then
  echo "setup: cargo not found: install the Rust toolchain (rustup) first" >&2
  exit 1
fi
rustup component add clippy rustfmt >/dev/null 2>&1 || true
echo "setup: ok ($(cargo --version))"
