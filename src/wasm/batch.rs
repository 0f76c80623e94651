//! The JavaScript batch API: `convert` (typed arrays in, typed array out)
//! and `Batch` (a prepared conversion whose input and output live in wasm
//! memory, filled and read through views without copies), plus
//! `applyRotations` and `composeRotations`.

use js_sys::{Float32Array, Float64Array, Uint8Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::args::{core_error, flag, number, option, range_error, type_error};
use crate::batch::{self, BatchError, BatchOptions, Representation};
use crate::EulerSequence;

/// The largest `Batch` capacity (items); 2^24 items of 9 + 9 numbers is
/// 2.4 GiB, about what wasm32 memory allows.
const MAX_CAPACITY: f64 = 16_777_216.0;

fn batch_error(param: &str, e: BatchError) -> JsValue {
    if e.index == usize::MAX {
        core_error(e.error)
    } else {
        range_error(format!("{param} item {}: {}", e.index, e.error))
    }
}

/// `opts[key]` as a string, or `None` when absent.
fn text_option(opts: &JsValue, key: &str) -> Result<Option<String>, JsValue> {
    option(opts, key)?
        .map(|v| {
            v.as_string()
                .ok_or_else(|| type_error(format!("opts.{key} must be a string")))
        })
        .transpose()
}

/// `opts.from` or `opts.to`, with the Euler sequence from `opts.fromSeq` /
/// `opts.toSeq` or else `opts.seq`.
fn representation(
    opts: &JsValue,
    key: &'static str,
    seq_key: &'static str,
) -> Result<Representation, JsValue> {
    let name = text_option(opts, key)?.ok_or_else(|| {
        type_error(format!(
            "opts.{key} is required: 'quaternion', 'euler', 'matrix', 'axisAngle' or 'rotationVector'"
        ))
    })?;
    Ok(match name.as_str() {
        "quaternion" => Representation::Quaternion,
        "matrix" => Representation::Matrix,
        "axisAngle" => Representation::AxisAngle,
        "rotationVector" => Representation::RotationVector,
        "euler" => {
            let seq = match text_option(opts, seq_key)? {
                Some(s) => s,
                None => text_option(opts, "seq")?
                    .ok_or_else(|| type_error(format!("opts.seq (or opts.{seq_key}) is required for Euler angles")))?,
            };
            Representation::Euler(EulerSequence::parse("seq", &seq).map_err(core_error)?)
        }
        _ => {
            return Err(range_error(format!(
                "opts.{key}: '{name}' is not one of 'quaternion', 'euler', 'matrix', 'axisAngle', 'rotationVector'"
            )))
        }
    })
}

/// Everything a conversion needs from `opts`.
/// `opts.invalid`: 'throw' (the default) or 'nan'.
fn invalid_as_nan(opts: &JsValue) -> Result<bool, JsValue> {
    match text_option(opts, "invalid")?.as_deref() {
        None | Some("throw") => Ok(false),
        Some("nan") => Ok(true),
        Some(other) => Err(range_error(format!(
            "opts.invalid: '{other}' is not 'throw' or 'nan'"
        ))),
    }
}

fn conversion(opts: &JsValue) -> Result<(Representation, Representation, BatchOptions), JsValue> {
    let invalid_as_nan = invalid_as_nan(opts)?;
    Ok((
        representation(opts, "from", "fromSeq")?,
        representation(opts, "to", "toSeq")?,
        BatchOptions {
            degrees: flag(opts, "degrees")?,
            scalar_first: flag(opts, "scalarFirst")?,
            orthonormalize: flag(opts, "orthonormalize")?,
            invalid_as_nan,
        },
    ))
}

/// The numbers of a Float64Array or Float32Array.
fn typed_numbers(v: &JsValue, param: &str) -> Result<Vec<f64>, JsValue> {
    if let Some(a) = v.dyn_ref::<Float64Array>() {
        Ok(a.to_vec())
    } else if let Some(a) = v.dyn_ref::<Float32Array>() {
        Ok(a.to_vec().into_iter().map(f64::from).collect())
    } else {
        Err(type_error(format!(
            "{param} must be a Float64Array or Float32Array"
        )))
    }
}

/// `opts[key]` if it is given: it must be a typed array of the given type.
fn out_option<T: JsCast>(opts: &JsValue, key: &str, what: &str) -> Result<Option<T>, JsValue> {
    option(opts, key)?
        .map(|v| {
            v.dyn_into::<T>()
                .map_err(|_| type_error(format!("opts.{key} must be a {what}")))
        })
        .transpose()
}

/// Converts many rotations at once. `input` is a Float64Array (or
/// Float32Array) of items laid end to end: quaternion 4 numbers
/// (`[x, y, z, w]`, or `[w, x, y, z]` with `scalarFirst`), euler 3 (in
/// sequence order), matrix 9 (row-major), axisAngle 4 (axis then angle),
/// rotationVector 3. The result is a new Float64Array, or `opts.out` filled
/// in place. Conventions and checks are those of `Rotation`.
///
/// Options: `from`, `to` (required: 'quaternion', 'euler', 'matrix',
/// 'axisAngle', 'rotationVector'); `seq` for Euler angles (or `fromSeq`,
/// `toSeq` when both sides are Euler); `degrees`; `scalarFirst`;
/// `orthonormalize`; `invalid`: 'throw' (default) or 'nan' (an item that
/// cannot be converted becomes NaNs); `out`: a Float64Array of exactly the
/// output length; `gimbalLock`: a Uint8Array with one entry per item,
/// set to 1 where an Euler result is at gimbal lock.
///
/// Throws `TypeError` for wrong types, `RangeError` for a length that is
/// not a whole number of items (naming `input`), a wrong `out` or
/// `gimbalLock` length, or an item that cannot be converted (naming its
/// index, e.g. `input item 3: q: is zero …`).
///
/// @example convert(new Float64Array([0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2]), { from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true })
/// // Float64Array [0, 0, 0, 90, 0, 0]
#[wasm_bindgen(js_name = convert)]
pub fn convert_js(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] input: &JsValue,
    #[wasm_bindgen(
        unchecked_param_type = "{ from: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', to: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', seq?: string, fromSeq?: string, toSeq?: string, degrees?: boolean, scalarFirst?: boolean, orthonormalize?: boolean, invalid?: 'throw' | 'nan', out?: Float64Array, gimbalLock?: Uint8Array }"
    )]
    opts: &JsValue,
) -> Result<Float64Array, JsValue> {
    let (from, to, options) = conversion(opts)?;
    let data = typed_numbers(input, "input")?;
    let n = data.len() / from.stride();
    let lock: Option<Uint8Array> = out_option(opts, "gimbalLock", "Uint8Array")?;
    let mut result = vec![0.0; n * to.stride()];
    let mut flags = lock.as_ref().map(|l| vec![0u8; l.length() as usize]);
    batch::convert(from, to, &data, &mut result, flags.as_deref_mut(), options)
        .map_err(|e| batch_error("input", e))?;
    let result = into_out(opts, result)?;
    if let (Some(l), Some(f)) = (&lock, &flags) {
        l.copy_from(f);
    }
    Ok(result)
}

/// Rotates many 3-vectors: `vectors` (3 numbers each) by `quaternions` (4
/// each; one quaternion rotates them all). Returns a new Float64Array or
/// fills `opts.out`. Options `scalarFirst`, `invalid` ('throw' | 'nan'),
/// `out`.
///
/// Throws as `convert`.
#[wasm_bindgen(js_name = applyRotations)]
pub fn apply_rotations_js(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] quaternions: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] vectors: &JsValue,
    #[wasm_bindgen(
        unchecked_param_type = "{ scalarFirst?: boolean, invalid?: 'throw' | 'nan', out?: Float64Array }"
    )]
    opts: &JsValue,
) -> Result<Float64Array, JsValue> {
    let options = simple_options(opts)?;
    let q = typed_numbers(quaternions, "quaternions")?;
    let v = typed_numbers(vectors, "vectors")?;
    let mut result = vec![0.0; v.len() - v.len() % 3];
    batch::apply_rotations(&q, &v, &mut result, options).map_err(|e| batch_error("vectors", e))?;
    into_out(opts, result)
}

/// The products `a[i]·b[i]` (b applied first) of two Float64Arrays of
/// quaternions, either of which may hold a single one; canonical unit
/// quaternions. Options `scalarFirst`, `invalid`, `out`.
///
/// Throws as `convert`.
#[wasm_bindgen(js_name = composeRotations)]
pub fn compose_rotations_js(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] a: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] b: &JsValue,
    #[wasm_bindgen(
        unchecked_param_type = "{ scalarFirst?: boolean, invalid?: 'throw' | 'nan', out?: Float64Array }"
    )]
    opts: &JsValue,
) -> Result<Float64Array, JsValue> {
    let options = simple_options(opts)?;
    let (a, b) = (typed_numbers(a, "a")?, typed_numbers(b, "b")?);
    let mut result = vec![0.0; 4 * (a.len() / 4).max(b.len() / 4)];
    batch::compose_rotations(&a, &b, &mut result, options).map_err(|e| batch_error("a·b", e))?;
    into_out(opts, result)
}

fn simple_options(opts: &JsValue) -> Result<BatchOptions, JsValue> {
    Ok(BatchOptions {
        scalar_first: flag(opts, "scalarFirst")?,
        invalid_as_nan: invalid_as_nan(opts)?,
        ..BatchOptions::default()
    })
}

fn into_out(opts: &JsValue, result: Vec<f64>) -> Result<Float64Array, JsValue> {
    match out_option::<Float64Array>(opts, "out", "Float64Array")? {
        Some(o) if o.length() as usize == result.len() => {
            o.copy_from(&result);
            Ok(o)
        }
        Some(o) => Err(range_error(format!(
            "opts.out: length must be {}, got {}",
            result.len(),
            o.length()
        ))),
        None => Ok(Float64Array::from(&result[..])),
    }
}

/// A prepared batch conversion whose input and output buffers live in wasm
/// memory: fill `batch.input`, call `batch.run(count)`, read
/// `batch.output` (and `batch.gimbalLock`), with no copies across the
/// boundary. With capacity 1 it is also the cheapest way to convert one
/// rotation at a time in a hot loop.
///
/// `input`, `output` and `gimbalLock` are views on wasm memory: get them
/// again after anything that may allocate in wasm (creating rotkit objects,
/// other conversions), because growing the memory detaches old views (they
/// then have length 0). Call `free()` when done; a FinalizationRegistry
/// frees a forgotten batch eventually.
///
/// @example
/// const b = new Batch(1000, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
/// b.input.set(myQuaternions);      // 4 numbers per item
/// b.run(1000);
/// const angles = b.output;         // 3 numbers per item
#[wasm_bindgen(js_name = Batch)]
pub struct JsBatch {
    from: Representation,
    to: Representation,
    options: BatchOptions,
    input: Vec<f64>,
    output: Vec<f64>,
    flags: Vec<u8>,
}

#[wasm_bindgen(js_class = Batch)]
impl JsBatch {
    /// A conversion of up to `capacity` items, with the options of
    /// `convert` (except `out` and `gimbalLock`, which are the batch's own
    /// buffers).
    ///
    /// Throws `TypeError` for wrong types, `RangeError` for a capacity that
    /// is not a whole number from 0 to 2^24.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "number")] capacity: &JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "{ from: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', to: 'quaternion' | 'euler' | 'matrix' | 'axisAngle' | 'rotationVector', seq?: string, fromSeq?: string, toSeq?: string, degrees?: boolean, scalarFirst?: boolean, orthonormalize?: boolean, invalid?: 'throw' | 'nan' }"
        )]
        opts: &JsValue,
    ) -> Result<JsBatch, JsValue> {
        let c = number(capacity, "capacity")?;
        if !(c.fract() == 0.0 && (0.0..=MAX_CAPACITY).contains(&c)) {
            return Err(range_error(
                "capacity must be a whole number from 0 to 16777216".into(),
            ));
        }
        let (from, to, options) = conversion(opts)?;
        let n = c as usize;
        Ok(JsBatch {
            from,
            to,
            options,
            input: vec![0.0; n * from.stride()],
            output: vec![0.0; n * to.stride()],
            flags: vec![0; n],
        })
    }

    /// How many items the buffers hold.
    #[wasm_bindgen(getter)]
    pub fn capacity(&self) -> usize {
        self.flags.len()
    }

    /// The input buffer (capacity × numbers per input item), a view on wasm
    /// memory.
    #[wasm_bindgen(getter)]
    pub fn input(&mut self) -> Float64Array {
        // SAFETY: the view aliases `self.input`, which lives as long as the
        // batch; JS may only use it until the wasm memory grows (documented).
        unsafe { Float64Array::view_mut_raw(self.input.as_mut_ptr(), self.input.len()) }
    }

    /// The output buffer (capacity × numbers per output item), a view.
    #[wasm_bindgen(getter)]
    pub fn output(&mut self) -> Float64Array {
        // SAFETY: as for `input`.
        unsafe { Float64Array::view_mut_raw(self.output.as_mut_ptr(), self.output.len()) }
    }

    /// One entry per item: 1 where the Euler result is at gimbal lock.
    #[wasm_bindgen(getter, js_name = gimbalLock)]
    pub fn gimbal_lock(&mut self) -> Uint8Array {
        // SAFETY: as for `input`.
        unsafe { Uint8Array::view_mut_raw(self.flags.as_mut_ptr(), self.flags.len()) }
    }

    /// Converts item 0 only and returns its gimbal-lock flag: the cheapest
    /// call there is (no arguments to check), for converting one rotation
    /// at a time through a capacity-1 batch in a hot loop.
    ///
    /// Throws `RangeError` for a batch of capacity 0 or an item that cannot
    /// be converted (unless `invalid: 'nan'`).
    ///
    /// @example
    /// const one = new Batch(1, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
    /// const input = one.input, output = one.output;   // take the views once
    /// for (const q of quaternions) { input.set(q); one.runOne(); use(output[0], output[1], output[2]); }
    #[wasm_bindgen(js_name = runOne)]
    pub fn run_one(&mut self) -> Result<bool, JsValue> {
        if self.flags.is_empty() {
            return Err(range_error("runOne needs a batch of capacity 1 or more".into()));
        }
        let (si, so) = (self.from.stride(), self.to.stride());
        let lock = batch::convert_one(
            self.from,
            self.to,
            &self.input[..si],
            &mut self.output[..so],
            self.options,
        )
        .map_err(|e| batch_error("input", e))?;
        self.flags[0] = u8::from(lock);
        Ok(lock)
    }

    /// Converts the first `count` items (default: all) from `input` into
    /// `output`. Throws `RangeError` for a count beyond the capacity or an
    /// item that cannot be converted (unless `invalid: 'nan'`).
    pub fn run(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] count: &JsValue,
    ) -> Result<(), JsValue> {
        let n = if count.is_undefined() {
            self.flags.len()
        } else {
            let c = number(count, "count")?;
            if !(c.fract() == 0.0 && c >= 0.0 && c <= self.flags.len() as f64) {
                return Err(range_error(format!(
                    "count must be a whole number from 0 to the capacity {}",
                    self.flags.len()
                )));
            }
            c as usize
        };
        let (si, so) = (self.from.stride(), self.to.stride());
        batch::convert(
            self.from,
            self.to,
            &self.input[..n * si],
            &mut self.output[..n * so],
            Some(&mut self.flags[..n]),
            self.options,
        )
        .map_err(|e| batch_error("input", e))
    }
}
