// Browser and bundler loader: `await init()` fetches rotkit_bg.wasm next to
// this module (or pass a URL, Response, bytes or WebAssembly.Module), and
// `initSync(bytes or module)` instantiates synchronously. Either may be
// called again; later calls return the first instance's exports.

/** Accepts `{ module_or_path }` / `{ module }` as well as the value itself. */
function unwrap(input, key) {
  return input !== null && typeof input === 'object' && key in input ? input[key] : input;
}

export function initSync(module) {
  if (wasm === null) {
    const m = unwrap(module, 'module');
    const compiled = m instanceof WebAssembly.Module ? m : new WebAssembly.Module(m);
    attach(new WebAssembly.Instance(compiled, {}).exports);
  }
  return wasm;
}

export default async function init(moduleOrPath) {
  if (wasm !== null) return wasm;
  let input = await unwrap(moduleOrPath, 'module_or_path');
  if (input === undefined) input = new URL('rotkit_bg.wasm', import.meta.url);
  if (typeof input === 'string' || input instanceof URL || (typeof Request === 'function' && input instanceof Request)) {
    input = fetch(input);
  }
  input = await input;
  let instance;
  if (typeof Response === 'function' && input instanceof Response) {
    if (!input.ok) throw new Error(`rotkit: fetching the wasm failed: ${input.status} ${input.statusText}`);
    const streamable = (input.headers.get('Content-Type') || '').startsWith('application/wasm');
    instance = streamable
      ? (await WebAssembly.instantiateStreaming(input, {})).instance
      : (await WebAssembly.instantiate(await input.arrayBuffer(), {})).instance;
  } else if (input instanceof WebAssembly.Module) {
    instance = await WebAssembly.instantiate(input, {});
  } else {
    instance = (await WebAssembly.instantiate(input, {})).instance;
  }
  if (wasm === null) attach(instance.exports);
  return wasm;
}
