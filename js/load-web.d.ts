
/** What `init` accepts: a URL or path to `rotkit_bg.wasm`, a `Response`, its bytes, or a compiled module. */
export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;
/** What `initSync` accepts: the wasm bytes or a compiled module. */
export type SyncInitInput = BufferSource | WebAssembly.Module;

/** The instantiated module's exports, for those who need its memory. */
export interface InitOutput {
    readonly memory: WebAssembly.Memory;
}

/**
 * Instantiates rotkit's wasm synchronously from its bytes or a compiled
 * `WebAssembly.Module` (`{ module }` is accepted too). Calling it again
 * returns the first instance.
 */
export function initSync(module: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * Loads rotkit's wasm: by default `rotkit_bg.wasm` next to this module
 * (fetched), or from the URL, `Response`, bytes or module given
 * (`{ module_or_path }` is accepted too). Await it once before using the
 * API; calling it again returns the first instance.
 */
export default function init(module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>): Promise<InitOutput>;
