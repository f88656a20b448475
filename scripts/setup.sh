#!/usr/bin/env bash
# RideLab web toolchain setup: installs whatever is missing (idempotent; fast when everything is there).
#   wasm32 target, trunk 0.21.14, wasm-bindgen-cli = the version in Cargo.lock, npm axe-core + binaryen + playwright-core
#   (tests/browser, from package-lock.json), Debian chromium + chromium-driver.
# Needs rustup/cargo, node/npm; apt-get (as root, or with sudo) only if /usr/bin/chromium is missing.
# Set RIDELAB_SKIP_CHROMIUM=1 to skip the browser (building dist/ does not need it).
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$RIDELAB_ROOT"

TRUNK_VERSION="0.21.14"
say() { echo "setup: $*" >&2; }

# 1. The wasm32 target.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

# 2. trunk (its own Cargo.lock: --locked).
if [ "$(trunk --version 2>/dev/null || true)" != "trunk $TRUNK_VERSION" ]; then
  say "installing trunk $TRUNK_VERSION (cargo install, takes a few minutes)"
  cargo install --locked trunk --version "$TRUNK_VERSION"
fi

# 3. wasm-bindgen-cli: exactly the wasm-bindgen version in Cargo.lock (the CLI and the crate must match).
#    Without --locked: the CLI's own lock file pins crates that no longer build with this toolchain.
WBG_VERSION="$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)"
if [ -z "$WBG_VERSION" ]; then
  say "no wasm-bindgen in Cargo.lock"; exit 1
fi
if [ "$(wasm-bindgen --version 2>/dev/null || true)" != "wasm-bindgen $WBG_VERSION" ]; then
  say "installing wasm-bindgen-cli $WBG_VERSION (cargo install, takes a few minutes)"
  cargo install wasm-bindgen-cli --version "$WBG_VERSION"
fi
if ! grep -q "^wasm_bindgen = \"$WBG_VERSION\"" Trunk.toml; then
  say "Trunk.toml [tools] wasm_bindgen must be \"$WBG_VERSION\" (the version in Cargo.lock)"; exit 1
fi

# 4. npm tools, pinned by tests/browser/package-lock.json, into tests/browser/node_modules.
npm_ok() {
  node -e '
    const lock = require("./package-lock.json").packages;
    for (const name of ["axe-core", "binaryen", "jsqr", "playwright-core", "pngjs"]) {
      const want = lock["node_modules/" + name].version;
      const have = require("./node_modules/" + name + "/package.json").version;
      if (want !== have) process.exit(1);
    }' 2>/dev/null
}
if ! (cd tests/browser && npm_ok); then
  say "installing npm tools (axe-core, binaryen, jsqr, playwright-core, pngjs) into tests/browser/node_modules"
  (cd tests/browser && npm ci --no-audit --no-fund)
fi
if [ "$(wasm-opt --version 2>/dev/null | cut -d' ' -f3)" != "132" ]; then
  say "wasm-opt on PATH is not binaryen 132: $(command -v wasm-opt || echo none)"; exit 1
fi

# 5. Chromium for the headless smoke test (Debian's package; no browser downloads).
if [ "${RIDELAB_SKIP_CHROMIUM:-0}" != 1 ] && [ ! -x /usr/bin/chromium ]; then
  say "installing Debian chromium + chromium-driver"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y chromium chromium-driver
fi
