// rotkit's TypeScript declarations, written by hand beside js/rotkit.js
// (the JavaScript layer over the wasm core). The API and conventions are
// the Rust core's; see its doc comments (cargo doc) for the algorithms.

/**
 * A prepared batch conversion whose input and output buffers live in wasm
 * memory: fill `batch.input`, call `batch.run(count)`, read
 * `batch.output` (and `batch.gimbalLock`), with no copies across the
 * boundary. With capacity 1 it is also the cheapest way to convert one
 * rotation at a time in a hot loop.
 *
 * `input`, `output` and `gimbalLock` are views on wasm memory: get them
 * again after anything that allocates in wasm (creating another `Batch`,
 * a `convert`, `applyRotations` or `composeRotations` call), because
 * growing the memory detaches old views (they then have length 0).
 * `Rotation` and `Quaternion` objects allocate nothing in wasm. Call `free()` when done; a FinalizationRegistry
 * frees a forgotten batch eventually.
 *
 * @example
 * const b = new Batch(1000, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
 * b.input.set(myQuaternions);      // 4 numbers per item
 * b.run(1000);
 * const angles = b.output;         // 3 numbers per item
 */
export class Batch {
    /**
     * Releases the batch's buffers in wasm memory (also
     * `[Symbol.dispose]`); the batch and its views cannot be used after.
     */
    free(): void;
    /**
     * A conversion of up to `capacity` items, with the options of
     * `convert` (except `out` and `gimbalLock`, which are the batch's own
     * buffers).
     *
     * Throws `TypeError` for wrong types, `RangeError` for a capacity that
     * is not a whole number from 0 to 2^24.
     */
    constructor(capacity: number, opts: { from: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', to: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', seq?: string, fromSeq?: string, toSeq?: string, degrees?: boolean, scalarFirst?: boolean, orthonormalize?: boolean, invalid?: 'throw' | 'nan' });
    /**
     * Converts item 0 only and returns its gimbal-lock flag: the cheapest
     * call there is (no arguments to check), for converting one rotation
     * at a time through a capacity-1 batch in a hot loop.
     *
     * Throws `RangeError` for a batch of capacity 0 or an item that cannot
     * be converted (unless `invalid: 'nan'`).
     *
     * @example
     * const one = new Batch(1, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
     * const input = one.input, output = one.output;   // take the views once
     * for (const q of quaternions) { input.set(q); one.runOne(); use(output[0], output[1], output[2]); }
     */
    runOne(): boolean;
    /**
     * Converts the first `count` items (default: all) from `input` into
     * `output`. Throws `RangeError` for a count beyond the capacity or an
     * item that cannot be converted (unless `invalid: 'nan'`).
     */
    run(count?: number): void;
    /**
     * How many items the buffers hold.
     */
    readonly capacity: number;
    /**
     * One entry per item: 1 where the Euler result is at gimbal lock.
     */
    readonly gimbalLock: Uint8Array;
    /**
     * The input buffer (capacity × numbers per input item), a view on wasm
     * memory.
     */
    readonly input: Float64Array;
    /**
     * The output buffer (capacity × numbers per output item), a view.
     */
    readonly output: Float64Array;
}

/**
 * A general quaternion `w + x i + y j + z k` (not necessarily unit).
 * Immutable: every method returns a new object.
 */
export class Quaternion {
    /**
     * Marks this quaternion as disposed, as `Rotation.free()`; optional.
     */
    free(): void;
    /**
     * Component-wise sum.
     */
    add(o: Quaternion): Quaternion;
    /**
     * `w − x i − y j − z k`.
     */
    conjugate(): Quaternion;
    /**
     * Four-dimensional dot product.
     */
    dot(o: Quaternion): number;
    /**
     * Exponential `e^w (cos|v| + v̂ sin|v|)`. Throws `RangeError` if the
     * result overflows.
     */
    exp(): Quaternion;
    /**
     * From `[x, y, z, w]`, or `[w, x, y, z]` with `{ scalarFirst: true }`.
     *
     * Throws `TypeError` unless `a` is 4 numbers, `RangeError` for NaN or
     * ±Infinity.
     */
    static fromArray(a: ArrayLike<number>, opts?: { scalarFirst?: boolean }): Quaternion;
    /**
     * `q* / |q|²`. Throws `RangeError` for the zero quaternion.
     */
    inverse(): Quaternion;
    /**
     * Natural logarithm `ln|q| + v̂ atan2(|v|, w)`. Throws `RangeError`
     * for zero.
     */
    log(): Quaternion;
    /**
     * Hamilton product `this · o`.
     *
     * @example new Quaternion(1, 1, 3, 2).mul(new Quaternion(1, 1, 0, 2)).mul(new Quaternion(1, 1, 1, 1)) // (w, x, y, z) = (-12, 4, 14, 2)
     */
    mul(o: Quaternion): Quaternion;
    /**
     * `w + x i + y j + z k` from four finite numbers.
     *
     * Throws `TypeError` for a non-number, `RangeError` for NaN or ±Infinity.
     *
     * @example new Quaternion(1, 1, 3, 2) // 2 + i + j + 3k
     */
    constructor(x: number, y: number, z: number, w: number);
    /**
     * Euclidean norm, without overflow or underflow.
     *
     * Throws `RangeError` where the norm exceeds f64::MAX.
     */
    norm(): number;
    /**
     * This quaternion scaled to norm 1. Throws `RangeError` for zero.
     */
    normalize(): Quaternion;
    /**
     * Every component times `s`.
     */
    scale(s: number): Quaternion;
    /**
     * Component-wise difference.
     */
    sub(o: Quaternion): Quaternion;
    /**
     * `[x, y, z, w]`, or `[w, x, y, z]` with `{ scalarFirst: true }`.
     */
    toArray(opts?: { scalarFirst?: boolean }): Float64Array;
    /**
     * The rotation this quaternion represents (normalized first). Throws
     * `RangeError` for zero.
     */
    toRotation(): Rotation;
    /**
     * The scalar (real) part.
     */
    readonly w: number;
    /**
     * The i component.
     */
    readonly x: number;
    /**
     * The j component.
     */
    readonly y: number;
    /**
     * The k component.
     */
    readonly z: number;
}

/**
 * A 3D rotation. Immutable: every method returns a new object. A plain
 * JavaScript object holding its canonical unit quaternion (no wasm memory
 * of its own), so it needs no `free()`.
 *
 * Conventions: active, right-handed rotations; quaternions `[x, y, z, w]`
 * (`{ scalarFirst: true }` for `[w, x, y, z]`); matrices for column
 * vectors (`v' = R v`), 9 numbers row-major; radians unless
 * `{ degrees: true }`.
 */
export class Rotation {
    private constructor();
    /**
     * Marks this rotation as disposed: using it afterwards throws a
     * `TypeError`. Optional (there is no memory to release); also
     * `[Symbol.dispose]` where the runtime has it.
     */
    free(): void;
    /**
     * The angle of the rotation taking `this` to `other`, in [0, π]
     * radians (atan2-based: exact for tiny angles).
     */
    angleTo(other: Rotation): number;
    /**
     * Rotates the vector `v` (`R v`).
     *
     * Throws `TypeError` unless `v` is 3 numbers, `RangeError` for
     * non-finite values.
     *
     * @example Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2).apply([1, 0, 0]) // ≈ [0, 1, 0]
     */
    apply(v: ArrayLike<number>): Float64Array;
    /**
     * Whether `other` is within `tol` radians (default 1e-12) of this
     * rotation; `q` and `−q` are the same rotation.
     *
     * Throws `TypeError` for a non-number `tol`, `RangeError` for a
     * negative or NaN one.
     */
    equals(other: Rotation, tol?: number): boolean;
    /**
     * From an axis (any non-zero length) and an angle, right-handed. A
     * zero axis is allowed only with angle 0.
     *
     * Throws `TypeError` unless `axis` is 3 numbers and `angle` a number,
     * `RangeError` for non-finite values or a zero axis with a non-zero
     * angle.
     *
     * @example Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true })
     */
    static fromAxisAngle(axis: ArrayLike<number>, angle: number, opts?: { degrees?: boolean }): Rotation;
    /**
     * From Euler angles in sequence order. `seq` is three of x, y, z with
     * no two neighbours equal: UPPERCASE intrinsic (`'ZYX'` =
     * yaw-pitch-roll about the body's axes), lowercase extrinsic (`'xyz'`,
     * fixed axes); proper sequences like `'ZXZ'` too. Intrinsic `'ZYX'`
     * `[a, b, c]` equals extrinsic `'xyz'` `[c, b, a]`.
     *
     * Throws `TypeError` for a non-string `seq` or `angles` not 3 numbers,
     * `RangeError` for an unknown or mixed-case sequence or a non-finite
     * angle.
     *
     * @example Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true })
     */
    static fromEuler(seq: string, angles: ArrayLike<number>, opts?: { degrees?: boolean }): Rotation;
    /**
     * From a rotation matrix for column vectors: 9 numbers row-major or 3
     * rows of 3. A matrix within 1e-2 of orthonormal (‖MᵀM − I‖_F) is
     * projected to the nearest rotation; `{ orthonormalize: true }` accepts
     * any matrix with positive determinant and returns its nearest
     * rotation.
     *
     * Throws `TypeError` for a wrong shape, `RangeError` for non-finite
     * entries, a reflection or singular matrix (det ≤ 0), or a matrix too
     * far from a rotation.
     *
     * @example Rotation.fromMatrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]]) // 90° about x
     */
    static fromMatrix(m: ArrayLike<number> | ArrayLike<number>[], opts?: { orthonormalize?: boolean }): Rotation;
    /**
     * From a quaternion `[x, y, z, w]` (or `[w, x, y, z]` with
     * `{ scalarFirst: true }`), normalized first: any non-zero finite
     * quaternion is accepted, `[1e300, 0, 0, 1e300]` and `[1e-300, 0, 0, 0]`
     * included.
     *
     * Throws `TypeError` unless `q` is 4 numbers, `RangeError` for a zero,
     * NaN or infinite quaternion.
     *
     * @example Rotation.fromQuaternion([0, 0, Math.SQRT1_2, Math.SQRT1_2]) // 90° about z
     */
    static fromQuaternion(q: ArrayLike<number>, opts?: { scalarFirst?: boolean }): Rotation;
    /**
     * From a rotation vector: direction = axis, length = angle (radians,
     * or degrees with `{ degrees: true }`). Tiny vectors keep full
     * relative precision.
     *
     * Throws `TypeError` unless `v` is 3 numbers, `RangeError` for
     * non-finite values.
     *
     * @example Rotation.fromRotationVector([Math.PI / 2, 0, 0]) // 90° about x
     */
    static fromRotationVector(v: ArrayLike<number>, opts?: { degrees?: boolean }): Rotation;
    /**
     * The rotation that changes nothing.
     */
    static identity(): Rotation;
    /**
     * The rotation that undoes this one.
     */
    inverse(): Rotation;
    /**
     * `this · other`: applies `other` first, then `this` (the matrix
     * product `R_this R_other`).
     */
    multiply(other: Rotation): Rotation;
    /**
     * Spherical linear interpolation along the shorter arc: `t = 0` gives
     * `this`, `t = 1` gives `other`.
     *
     * Throws `TypeError` for a non-number `t`, `RangeError` for a
     * non-finite one.
     */
    slerp(other: Rotation, t: number): Rotation;
    /**
     * Unit axis and angle in [0, π]; the identity gives axis [1, 0, 0],
     * angle 0.
     */
    toAxisAngle(opts?: { degrees?: boolean }): { axis: [number, number, number], angle: number };
    /**
     * Euler angles in sequence `seq` (see `fromEuler`), in sequence order.
     * First and third in [-π, π], middle in [-π/2, π/2] (Tait-Bryan) or
     * [0, π] (proper). Within 1e-7 rad of gimbal lock the third angle is
     * set to 0, the whole remaining rotation goes into the first, and
     * `gimbalLock` is true. Computed directly from the quaternion
     * (Bernardes & Viollet 2022), accurate to ~1e-15 rad up to the lock.
     *
     * Throws `TypeError` for a non-string `seq`, `RangeError` for an
     * unknown or mixed-case sequence.
     *
     * @example Rotation.fromQuaternion([-0.271, 0.653, 0.271, 0.653]).toEuler('ZYX', { degrees: true })
     * // { angles: [45.078…, 90, 0], gimbalLock: true }
     */
    toEuler(seq: string, opts?: { degrees?: boolean }): { angles: [number, number, number], gimbalLock: boolean };
    /**
     * The rotation matrix for column vectors, 9 numbers row-major: a new
     * Float64Array, or written into `out` (9 numbers, returned). In a hot
     * loop pass `out`: V8 allocates typed arrays over 64 bytes outside its
     * heap, so a new 9-number Float64Array costs about 0.7 µs, filling
     * `out` about 20 ns.
     *
     * Throws `TypeError` unless `out` is an array or typed array of 9.
     *
     * @example const m = new Float64Array(9); r.toMatrix(m);
     */
    toMatrix<T extends Float64Array | Float32Array | number[] = Float64Array>(out?: T): T;
    /**
     * The canonical unit quaternion `[x, y, z, w]` (`[w, x, y, z]` with
     * `{ scalarFirst: true }`): w > 0, or where w = 0 the first non-zero
     * of x, y, z positive.
     */
    toQuaternion(opts?: { scalarFirst?: boolean }): Float64Array;
    /**
     * Axis times angle (angle in [0, π]), radians or `{ degrees: true }`.
     */
    toRotationVector(opts?: { degrees?: boolean }): Float64Array;
}

/**
 * How far a 3×3 matrix (9 numbers row-major or 3 rows) is from a
 * rotation: `determinant` (+1 for a rotation, −1 for a reflection),
 * `orthonormalityError` = ‖MᵀM − I‖_F, and `distance`, the Frobenius
 * distance to the nearest rotation (NaN when det ≤ 0).
 *
 * Throws `TypeError` for a wrong shape, `RangeError` for non-finite
 * entries.
 *
 * @example analyzeMatrix([2, 0, 0, 0, 1, 0, 0, 0, 1]) // { determinant: 2, orthonormalityError: 3, distance: 1 }
 */
export function analyzeMatrix(m: ArrayLike<number> | ArrayLike<number>[]): { determinant: number, orthonormalityError: number, distance: number };

/**
 * Rotates many 3-vectors: `vectors` (3 numbers each) by `quaternions` (4
 * each; one quaternion rotates them all). Returns a new Float64Array or
 * fills `opts.out`. Options `scalarFirst`, `invalid` ('throw' | 'nan'),
 * `out`.
 *
 * Throws as `convert`.
 */
export function applyRotations(quaternions: Float64Array | Float32Array, vectors: Float64Array | Float32Array, opts?: { scalarFirst?: boolean, invalid?: 'throw' | 'nan', out?: Float64Array }): Float64Array;

/**
 * The products `a[i]·b[i]` (b applied first) of two Float64Arrays of
 * quaternions, either of which may hold a single one; canonical unit
 * quaternions. Options `scalarFirst`, `invalid`, `out`.
 *
 * Throws as `convert`.
 */
export function composeRotations(a: Float64Array | Float32Array, b: Float64Array | Float32Array, opts?: { scalarFirst?: boolean, invalid?: 'throw' | 'nan', out?: Float64Array }): Float64Array;

/**
 * Converts many rotations at once. `input` is a Float64Array (or
 * Float32Array) of items laid end to end: quaternion 4 numbers
 * (`[x, y, z, w]`, or `[w, x, y, z]` with `scalarFirst`), euler 3 (in
 * sequence order), matrix 9 (row-major), axisAngle 4 (axis then angle),
 * rotationVector 3. The result is a new Float64Array, or `opts.out` filled
 * in place. Conventions and checks are those of `Rotation`.
 *
 * Options: `from`, `to` (required: 'quaternion', 'euler', 'matrix',
 * 'axisAngle', 'rotationVector'); `seq` for Euler angles (or `fromSeq`,
 * `toSeq` when both sides are Euler); `degrees`; `scalarFirst`;
 * `orthonormalize`; `invalid`: 'throw' (default) or 'nan' (an item that
 * cannot be converted becomes NaNs); `out`: a Float64Array of exactly the
 * output length; `gimbalLock`: a Uint8Array with one entry per item,
 * set to 1 where an Euler result is at gimbal lock.
 *
 * Throws `TypeError` for wrong types, `RangeError` for a length that is
 * not a whole number of items (naming `input`), a wrong `out` or
 * `gimbalLock` length, or an item that cannot be converted (naming its
 * index, e.g. `input item 3: q: is zero …`).
 *
 * @example convert(new Float64Array([0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2]), { from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true })
 * // Float64Array [0, 0, 0, 90, 0, 0]
 */
export function convert(input: Float64Array | Float32Array, opts: { from: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', to: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', seq?: string, fromSeq?: string, toSeq?: string, degrees?: boolean, scalarFirst?: boolean, orthonormalize?: boolean, invalid?: 'throw' | 'nan', out?: Float64Array, gimbalLock?: Uint8Array }): Float64Array;

/**
 * DirectXMath's rotation functions with DirectXMath's conventions:
 * quaternions `[x, y, z, w]`; matrices are `XMMATRIX`, 16 numbers
 * row-major acting on row vectors (`v' = v M`, the transpose of rotkit's);
 * `quaternionMultiply(q1, q2)` returns `q2 · q1`; roll-pitch-yaw takes
 * pitch (about x), yaw (about y), roll (about z), applying roll, then
 * pitch, then yaw. Radians.
 */
export class directx {
    private constructor();
    /**
     * `XMMatrixRotationAxis(axis, angle)`: 16 numbers.
     */
    static matrixRotationAxis(axis: ArrayLike<number>, angle: number): Float64Array;
    /**
     * `XMMatrixRotationQuaternion(q)`: 16 numbers.
     */
    static matrixRotationQuaternion(q: ArrayLike<number>): Float64Array;
    /**
     * `XMMatrixRotationRollPitchYaw(pitch, yaw, roll)`: 16 numbers.
     */
    static matrixRotationRollPitchYaw(pitch: number, yaw: number, roll: number): Float64Array;
    /**
     * `XMMatrixRotationX(angle)`: 16 numbers.
     */
    static matrixRotationX(angle: number): Float64Array;
    /**
     * `XMMatrixRotationY(angle)`: 16 numbers.
     */
    static matrixRotationY(angle: number): Float64Array;
    /**
     * `XMMatrixRotationZ(angle)`: 16 numbers.
     */
    static matrixRotationZ(angle: number): Float64Array;
    /**
     * `XMQuaternionMultiply(q1, q2)` = `q2 · q1`: `q1` applied first.
     *
     * @example directx.quaternionMultiply(directx.quaternionMultiply(q3, q2), q1) // q1·q2·q3
     */
    static quaternionMultiply(q1: ArrayLike<number>, q2: ArrayLike<number>): Float64Array;
    /**
     * `XMQuaternionRotationMatrix(m)`: unit quaternion of an `XMMATRIX` (16
     * numbers, only the upper 3×3 is used) or of its 3×3 (9 numbers).
     * Refuses matrices that are not rotations (`RangeError`).
     */
    static quaternionRotationMatrix(m: ArrayLike<number>): Float64Array;
    /**
     * `XMQuaternionRotationRollPitchYaw(pitch, yaw, roll)`.
     *
     * @example directx.quaternionRotationRollPitchYaw(Math.PI / 2, 0, 0) // [0.7071…, 0, 0, 0.7071…]
     */
    static quaternionRotationRollPitchYaw(pitch: number, yaw: number, roll: number): Float64Array;
    /**
     * `XMQuaternionToAxisAngle(q)`, with the axis normalized and the angle
     * in [0, π] computed accurately.
     */
    static quaternionToAxisAngle(q: ArrayLike<number>): { axis: [number, number, number], angle: number };
}
