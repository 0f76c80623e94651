#!/usr/bin/env bash
# Builds rotkit's JavaScript package with wasm-pack.
#   (default)  pkg/      the npm package: web/ (one ES module for browsers,
#                        bundlers and workers: `await init()` fetches the
#                        wasm) and node/ (CommonJS plus an ESM entry; the
#                        wasm loads with the module), each also under
#                        toolkit/ for the `rotkit/toolkit` entry, and one
#                        package.json whose exports map picks the right one
#   web        www/pkg/  the package's web build for the calculator, plus
#                        three.js copied into www/vendor/
#   site       dist/     the calculator as static files, ready for any host
# wasm-pack builds the wasm once per target the package ships and runs
# wasm-bindgen (the generated glue and declarations) and binaryen's
# wasm-opt (the npm binaryen devDependency, with the flags in Cargo.toml's
# [package.metadata.wasm-pack]); scripts/assemble-package.mjs puts the
# façade (js/index.js, js/toolkit.js) over each glue. Works on a fresh clone: it
# bootstraps first, and honours CARGO_TARGET_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/bootstrap.sh --build
# wasm-opt (and the package builders) from node_modules, so wasm-pack
# downloads nothing.
export PATH="$PWD/node_modules/.bin:$PATH"

# Dependencies' source paths (panic locations carry them) as /crates/…: the
# package then names no directory of the build machine, and its size does
# not depend on where CARGO_HOME is. Added to .cargo/config.toml's flags;
# fetched first, since a fresh CARGO_HOME has no sources yet to list.
cargo fetch --quiet
shopt -s nullglob
remaps=()
for dir in "${CARGO_HOME:-$HOME/.cargo}"/registry/src/*/; do
  remaps+=("'--remap-path-prefix=${dir%/}=/crates'")
done
remap="target.wasm32-unknown-unknown.rustflags=[$(IFS=,; echo "${remaps[*]}")]"

package() {
  rm -rf pkg build/wasm-pack
  # Two wasm modules per target: rotkit (the conversions) and rotkit_toolkit
  # (the same plus the toolkit's exports, `--features toolkit`), so that
  # users who only convert download only the conversions.
  for target in web nodejs; do
    wasm-pack --quiet build --release --target "$target" --out-dir "build/wasm-pack/$target" --out-name rotkit --no-pack -- --config "$remap"
    wasm-pack --quiet build --release --target "$target" --out-dir "build/wasm-pack/$target-toolkit" --out-name rotkit_toolkit --no-pack -- --features toolkit --config "$remap"
  done
  node scripts/assemble-package.mjs build/wasm-pack pkg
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
