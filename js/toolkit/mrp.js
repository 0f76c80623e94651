// Modified Rodrigues parameters (SciPy's `from_mrp` / `as_mrp`) and
// powers of a rotation (SciPy's `r ** t`), over src/mrp.rs and
// `Rotation::pow`. `pow` is a function here rather than a `Rotation`
// method because the conversions' entry is at its size cap.

import { numbers, number, ok, outArea, raw, rotationParts } from '../arguments.js';

/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {import('../index.js').Vector3Input} Vector3Input */
/** @typedef {import('../index.js').Vector3} Vector3 */

/** A rotation's quaternion, read from the rotation (no user code runs). */
const held = new Float64Array(4);

/**
 * The rotation of the modified Rodrigues parameters `p = axis · tan(θ/4)`
 * (SciPy's `Rotation.from_mrp`), for any finite `p`: `|p| ≤ 1` for angles
 * up to π, the shadow set `|p| > 1` (the same rotation as `−p/|p|²`), and
 * huge `|p|`, which tends to the identity without overflowing.
 *
 * Throws `TypeError` unless `p` is 3 numbers, `RangeError` for a
 * non-finite one.
 *
 * @example fromMrp([0, 0, Math.tan(Math.PI / 8)]).toAxisAngle({ degrees: true }) // → { axis: [0, 0, 1], angle: 90 }
 * @example fromMrp([0, 0, -1 / Math.tan(Math.PI / 8)]).equals(fromMrp([0, 0, Math.tan(Math.PI / 8)])) // → true // the shadow
 * @param {Vector3Input} p
 * @returns {Rotation}
 */
export function fromMrp(p) {
  const n = numbers(p, 3, 'p');
  const x = n[0], y = n[1], z = n[2];
  const area = outArea();
  ok(raw.from_mrp(x, y, z));
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}

/**
 * The modified Rodrigues parameters of `r` with `|p| ≤ 1` (angle in
 * [0, π]; SciPy's `as_mrp`): `[x, y, z] / (1 + w)` of the canonical
 * quaternion. At exactly a half turn both `±axis` have norm 1: the one
 * returned is the canonical quaternion's (first non-zero component
 * positive), where SciPy's depends on the sign it stored.
 *
 * Throws `TypeError` unless `r` is a `Rotation`.
 *
 * @example toMrp(Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2)) // → [0, 0, 0.4142136] // tan(π/8)
 * @param {Rotation} r
 * @returns {Vector3}
 */
export function toMrp(r) {
  rotationParts.write(r, 'r', held, 0);
  const area = outArea();
  raw.to_mrp(held[0], held[1], held[2], held[3]);
  return [area[0], area[1], area[2]];
}

/**
 * `r` to the power `t` (SciPy's `r ** t`): the rotation about the same
 * axis by `t` times the angle, along the shortest path (angle in [0, π]).
 * `t = 0` gives the identity, `1` `r` and `−1` its inverse, exactly;
 * `0.5` the square root; `|t| > 1` turns more than once, so
 * `pow(pow(r, t), 1 / t)` is `r` only while `|t|·θ ≤ π`. At a half turn
 * the axis is the canonical quaternion's. The angle θ is rounded to f64
 * before it is multiplied, so the result is within about
 * `2.4·2^-53·|t|·θ` rad (measured; plus one rounding) of the exact power:
 * 1e-10 rad at `|t|·θ = 4e5`, a radian at `2^51`.
 *
 * Throws `TypeError` unless `r` is a `Rotation` and `t` a number,
 * `RangeError` for a non-finite `t`, or where `|t|·θ` exceeds 2^51 rad
 * (about 2.3e15: no digit of the result would be right; SciPy returns
 * such a result, and NaN for `t = 1e300`).
 *
 * @example pow(Rotation.fromAxisAngle([0, 0, 1], 0.6), 3).toAxisAngle() // → { axis: [0, 0, 1], angle: 1.8 }
 * @example pow(Rotation.fromAxisAngle([1, 0, 0], 1), -0.5).toRotationVector() // → [-0.5, 0, 0]
 * @param {Rotation} r
 * @param {number} t
 * @returns {Rotation}
 */
export function pow(r, t) {
  rotationParts.write(r, 'r', held, 0);
  const s = number(t, 't');
  const area = outArea();
  ok(raw.rotation_pow(held[0], held[1], held[2], held[3], s));
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}
