// Makes wasm-bindgen's generated glue keep rotkit's promise that every bad
// argument is a TypeError or RangeError naming the parameter:
// - a method given something that is not the expected class (e.g.
//   rotation.multiply(null)) throws a plain Error "expected instance of
//   Rotation"; here it becomes a TypeError that names the parameter;
// - a call on an object after free() throws a plain Error "null pointer
//   passed to rust"; here it becomes a TypeError that says what happened,
//   naming the parameter where the freed object is an argument.
// - in the TypeScript declarations, optional parameters become optional.
// Each replacement must match, so a wasm-bindgen upgrade that changes the
// glue fails the build instead of silently dropping the fix.
import { readFileSync, writeFileSync } from 'node:fs';

const file = process.argv[2];
let glue = readFileSync(file, 'utf8');

function replace(pattern, replacement, what) {
  const next = glue.replace(pattern, replacement);
  if (next === glue) {
    console.error(`patch-glue: ${what} not found in ${file}; update scripts/patch-glue.mjs`);
    process.exit(1);
  }
  glue = next;
}

replace(/_assertClass\((\w+), (\w+)\);/g, "_assertClass($1, $2, '$1');", 'calls of _assertClass');
replace(
  /function _assertClass\(instance, klass\) \{\n\s*if \(!\(instance instanceof klass\)\) \{\n\s*throw new Error\(`expected instance of \$\{klass.name\}`\);\n\s*\}\n\}/,
  `function _assertClass(instance, klass, param) {
    if (!(instance instanceof klass)) {
        const got = instance === null ? 'null' : Array.isArray(instance) ? 'an array' : typeof instance === 'object' ? (instance.constructor && instance.constructor.name) || 'object' : typeof instance;
        throw new TypeError(\`\${param} must be a \${klass.name}, got \${got}\`);
    }
    if (!instance.__wbg_ptr) {
        throw new TypeError(\`\${param}: this \${klass.name} was freed by free() and cannot be used any more\`);
    }
}`,
  'the _assertClass function',
);
replace(
  /throw new Error\(getStringFromWasm0\(arg0, arg1\)\);/,
  `const message = getStringFromWasm0(arg0, arg1);
            throw new TypeError(message === 'null pointer passed to rust' ? 'an object used here (this, or an argument) was freed by free() and cannot be used any more' : message);`,
  'the wasm-bindgen throw import',
);
// A method called on a freed object (or on an object of another class, via
// call()) would enter wasm with a null or foreign pointer; wasm-bindgen's
// own error there leaks a slot of its externref table each time, and after
// about a thousand the module is broken for good. Check in JS first.
const classes = { rotation: 'Rotation', quaternion: 'Quaternion', batch: 'Batch' };
replace(/wasm\.(rotation|quaternion|batch)_(\w+)\(this\.__wbg_ptr/g, (all, prefix, name) =>
  `wasm.${prefix}_${name}(_live(this, ${classes[prefix]})`, 'method calls on this.__wbg_ptr');
replace(/(const ptr = this\.__destroy_into_raw\(\);\n\s*)(wasm\.__wbg_\w+_free\(ptr, 0\);)/g, '$1if (ptr) $2',
  'free() bodies');
replace(/\nfunction _assertClass\(/, `
function _live(self, klass) {
    if (!(self instanceof klass)) {
        throw new TypeError(\`this must be a \${klass.name}\`);
    }
    if (!self.__wbg_ptr) {
        throw new TypeError(\`this \${klass.name} was freed by free() and cannot be used any more\`);
    }
    return self.__wbg_ptr;
}

function _assertClass(`, 'the place for _live');
writeFileSync(file, glue);

// TypeScript: wasm-bindgen writes every parameter as required, but an
// options object whose fields are all optional may be left out, as may
// `equals(other, tol)`'s tol and `Batch.run(count)`'s count.
const dts = file.replace(/\.js$/, '.d.ts');
let types = readFileSync(dts, 'utf8');
const before = types;
types = types.replace(/\bopts: (\{[^}]*\})/g, (all, fields) =>
  fields.split(',').every((f) => f.includes('?:')) ? `opts?: ${fields}` : all,
);
// `[Symbol.dispose]` (for `using`) needs TypeScript's esnext.disposable lib;
// declared, it breaks every consumer that targets ES2022 without
// skipLibCheck. The method is still there at run time.
types = types.replace(/^\s*\[Symbol\.dispose\]\(\): void;\n/gm, '');
types = types.replace(/equals\(other: Rotation, tol: number\)/, 'equals(other: Rotation, tol?: number)');
types = types.replace(/run\(count: number\)/, 'run(count?: number)');
if (types === before) {
  console.error(`patch-glue: no optional parameters found in ${dts}; update scripts/patch-glue.mjs`);
  process.exit(1);
}
writeFileSync(dts, types);
