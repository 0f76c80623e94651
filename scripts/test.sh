#!/usr/bin/env bash
# Every test rotkit has, in the order a failure is cheapest to find:
# the pure Rust core natively, the binding inside wasm, the built Node
# package from JavaScript, then the calculator page in headless Chromium.
# Run it as `npm test`, which bootstraps first and puts wasm-opt on PATH.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s\n' "$*"; }

step "cargo test: the pure Rust core"
cargo test --quiet

step "wasm-pack test --node: the JavaScript binding inside wasm"
wasm-pack test --node

step "node --test tests/js: the built package as Node users call it"
bash scripts/build.sh node
node --test tests/js/

if [ -d tests/browser ] && ls tests/browser/*.test.mjs >/dev/null 2>&1; then
  step "node --test tests/browser: the calculator in headless Chromium"
  bash scripts/build.sh web
  node --test --test-concurrency=1 tests/browser/
fi
