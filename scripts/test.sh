#!/usr/bin/env bash
# RideLab: runs every test — formatting, clippy (native and wasm32), the engine without egui,
# native unit/integration/UI (egui_kittest) tests, the two release wasm builds (the published dist/ and
# the browser tests' dist-test/ with the widget locator) and the headless Chromium browser tests.
# Installs what is missing first (scripts/setup.sh). Idempotent.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
step() { printf '\n== %s\n' "$*" >&2; }

step "setup (installs only what is missing)"
RIDELAB_SKIP_CHROMIUM=0 scripts/setup.sh

step "cargo fmt --check"
cargo fmt --all -- --check

step "clippy, native, all targets"
cargo clippy --all-targets -- -D warnings

step "the engine builds without egui (no default features)"
cargo clippy --lib --no-default-features -- -D warnings

step "clippy, wasm32 (published and test build)"
(. scripts/env.sh && cargo clippy --lib --target wasm32-unknown-unknown -- -D warnings)
(. scripts/env.sh && cargo clippy --lib --target wasm32-unknown-unknown --features test-locator -- -D warnings)

step "native tests (unit, integration, CLI, egui_kittest UI)"
cargo test --all-targets
cargo test --doc

step "benchmarks compile"
cargo bench --no-run

step "release wasm build, published site (dist/: size figure, smoke test; fails if the locator is in it)"
scripts/build-web.sh

# The same bundle plus `window.ridelab.widgetRect` (cargo feature test-locator): only the crate itself is
# recompiled (the dependencies are shared in target-wasm/), then wasm-bindgen and wasm-opt run again.
step "release wasm build, test build (dist-test/, with the widget locator)"
scripts/build-web.sh --test

step "browser tests (headless Chromium: smoke.mjs on dist/, run.mjs on dist-test/)"
RIDELAB_NO_BUILD=1 node tests/browser/run.mjs
