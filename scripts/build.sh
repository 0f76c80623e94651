#!/usr/bin/env bash
# Builds rotkit's JavaScript package with wasm-pack.
#   (default)  pkg/      the npm package: node/ (CommonJS + an ESM wrapper, no
#                        init call) and web/ (ES module with init()/initSync()
#                        for browsers and bundlers), one package.json whose
#                        exports map picks the right one
#   web        www/pkg/  the package's web build for the calculator, plus
#                        three.js copied into www/vendor/
#   site       dist/     the calculator as static files, ready for any host
# Run it through npm (npm run build / build:web / build:site) so that the
# binaryen devDependency's wasm-opt is on PATH.
set -euo pipefail
cd "$(dirname "$0")/.."

wasm_pack() {
  local target="$1" out="$2"
  wasm-pack --quiet build --release --target "$target" --out-dir "$out" --out-name rotkit --no-pack
  # TypeErrors that name the parameter where wasm-bindgen throws plain Errors,
  # and optional parameters in the TypeScript declarations.
  node scripts/patch-glue.mjs "$out/rotkit.js"
}

package() {
  rm -rf pkg target/js
  wasm_pack nodejs target/js/node
  wasm_pack web target/js/web
  node scripts/assemble-package.mjs target/js pkg
}

case "${1:-package}" in
  package) package ;;
  web | site)
    package
    rm -rf www/pkg
    cp -r pkg/web www/pkg
    node scripts/vendor.mjs
    if [ "$1" = site ]; then node scripts/build-site.mjs; fi
    ;;
  *)
    echo "usage: build.sh [package|web|site]" >&2
    exit 2
    ;;
esac
