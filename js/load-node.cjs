// Node loader (CommonJS): the wasm file next to this one, compiled and
// instantiated synchronously, so `require('rotkit')` needs no init call.
attach(
  new WebAssembly.Instance(
    new WebAssembly.Module(require('fs').readFileSync(require('path').join(__dirname, 'rotkit_bg.wasm'))),
    {},
  ).exports,
);
