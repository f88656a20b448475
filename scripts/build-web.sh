#!/usr/bin/env bash
# RideLab browser build: setup, then `trunk build --release --offline --public-url ./` (wasm in target-wasm/).
#   scripts/build-web.sh          the published site: dist/ (no test code in it)
#   scripts/build-web.sh --test   the browser tests' build: dist-test/, with the cargo feature `test-locator`
#                                 (window.ridelab.widgetRect, src/web/locator.rs); otherwise the same bundle
# Further arguments go to trunk build. Prints the wasm size, raw and gzipped, and (published site) checks that
# no test code reached it.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$RIDELAB_ROOT"
RIDELAB_SKIP_CHROMIUM="${RIDELAB_SKIP_CHROMIUM:-1}" scripts/setup.sh

dist=dist
features=()
if [ "${1:-}" = --test ]; then
  shift
  dist=dist-test
  features=(--features test-locator)
fi

trunk build --release --offline --public-url ./ --dist "$dist" "${features[@]}" "$@"

for wasm in "$dist"/*.wasm; do
  raw=$(stat -c %s "$wasm")
  gz=$(gzip -9 -c "$wasm" | wc -c)
  echo "build-web: $wasm: $raw bytes raw ($((raw / 1024)) KiB), $gz bytes gzip -9" >&2
done
if [ "$dist" = dist ] && grep -qi widgetrect "$dist"/*.js "$dist"/*.wasm; then
  echo "build-web: the widget locator (widgetRect) reached the published bundle in $dist/" >&2
  exit 1
fi
