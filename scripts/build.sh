#!/usr/bin/env bash
# Builds rotkit's JavaScript package: the wasm core plus the JavaScript layer.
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

# The wasm core: cargo's release build (opt-level 3: see README, "Speed and
# size"), then binaryen's wasm-opt (the npm binaryen devDependency) at -Oz,
# which measured 0.3 KB gzip smaller than -O3 and no slower, debug info
# stripped.
wasm() {
  cargo build --quiet --release --lib --target wasm32-unknown-unknown
  mkdir -p target/js
  # --converge repeats the passes while they still shrink the module;
  # --low-memory-unused lets it fold small constant addresses into loads
  # (Rust's stack grows down from 1 MiB and never reaches the first 1 KB).
  wasm-opt -Oz --converge --low-memory-unused --enable-simd --enable-bulk-memory \
    --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-multivalue \
    --strip-debug --strip-producers \
    target/wasm32-unknown-unknown/release/rotkit.wasm -o target/js/rotkit_bg.wasm
}

package() {
  rm -rf pkg
  wasm
  node scripts/assemble-package.mjs target/js/rotkit_bg.wasm pkg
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
