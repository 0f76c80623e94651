#!/usr/bin/env bash
# Builds rotkit's JavaScript packages with wasm-pack.
#   node  pkg/       CommonJS for Node: require('<repo>/pkg') works with no init call
#   web   www/pkg/   ES module for browsers (init() fetches the .wasm), plus
#                    three.js copied into www/vendor/ for the calculator
#   site  dist/      the calculator as static files, ready for any host
# Run it through npm (npm run build / build:web / build:site) so that the
# binaryen devDependency's wasm-opt is on PATH.
set -euo pipefail
cd "$(dirname "$0")/.."

build() {
  local target="$1" out="$2"
  wasm-pack --quiet build --release --target "$target" --out-dir "$out" --out-name rotkit
  # TypeErrors that name the parameter where wasm-bindgen throws plain Errors.
  node scripts/patch-glue.mjs "$out/rotkit.js"
}

case "${1:-node}" in
  node) build nodejs pkg ;;
  web)
    build web www/pkg
    node scripts/vendor.mjs
    ;;
  site)
    build web www/pkg
    node scripts/vendor.mjs
    node scripts/build-site.mjs
    ;;
  *)
    echo "usage: build.sh node|web|site" >&2
    exit 2
    ;;
esac
