//! Exports behind JavaScript's `convert`, `applyRotations`,
//! `composeRotations` and `Batch`: conversions over buffers from
//! [`super::rk_alloc`], given as address and length in numbers.

use std::slice;

use super::{fail, sequence};
use crate::batch::{self, BatchError, BatchOptions, Representation};

/// Bits of the `options` argument.
const DEGREES: u32 = 1;
const SCALAR_FIRST: u32 = 2;
const ORTHONORMALIZE: u32 = 4;
const INVALID_AS_NAN: u32 = 8;

fn options(bits: u32) -> BatchOptions {
    BatchOptions {
        degrees: bits & DEGREES != 0,
        scalar_first: bits & SCALAR_FIRST != 0,
        orthonormalize: bits & ORTHONORMALIZE != 0,
        invalid_as_nan: bits & INVALID_AS_NAN != 0,
    }
}

/// Representation `code` (0 quaternion, 1 Euler angles in sequence `seq`,
/// 2 matrix, 3 axis-angle, 4 rotation vector).
fn representation(code: u32, seq: u32) -> Representation {
    match code {
        1 => Representation::Euler(sequence(seq)),
        2 => Representation::Matrix,
        3 => Representation::AxisAngle,
        4 => Representation::RotationVector,
        _ => Representation::Quaternion,
    }
}

/// The slice at `ptr` of `len` elements; empty for a null `ptr`.
///
/// # Safety
/// A non-null `ptr` must point at `len` initialized elements that nothing
/// else uses during the call.
unsafe fn view<'a, T>(ptr: *const T, len: usize) -> &'a [T] {
    if ptr.is_null() {
        &[]
    } else {
        // SAFETY: the caller's contract.
        unsafe { slice::from_raw_parts(ptr, len) }
    }
}

/// As [`view`], mutable.
///
/// # Safety
/// As [`view`].
unsafe fn view_mut<'a, T>(ptr: *mut T, len: usize) -> &'a mut [T] {
    if ptr.is_null() {
        &mut []
    } else {
        // SAFETY: the caller's contract.
        unsafe { slice::from_raw_parts_mut(ptr, len) }
    }
}

/// Describes a batch error: about the whole batch, or about one item.
fn batch_failed(e: BatchError) -> i32 {
    fail(&e.error, (e.index != usize::MAX).then_some(e.index))
}

fn status(result: Result<(), BatchError>) -> i32 {
    result.map_or_else(batch_failed, |()| 0)
}

/// Converts `input_len` numbers at `input` from representation `from` to
/// `to` into `output_len` numbers at `output`, with gimbal-lock flags to
/// `lock` (`lock_len` bytes; null for none). See [`batch::convert`].
///
/// # Safety
/// Every pointer is null or a live [`super::rk_alloc`] buffer of at least
/// the given length, and they do not overlap.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn rk_convert(
    from: u32,
    from_seq: u32,
    to: u32,
    to_seq: u32,
    bits: u32,
    input: *const f64,
    input_len: usize,
    output: *mut f64,
    output_len: usize,
    lock: *mut u8,
    lock_len: usize,
) -> i32 {
    // SAFETY: the caller's contract.
    let (input, output) = unsafe { (view(input, input_len), view_mut(output, output_len)) };
    let lock = (!lock.is_null()).then(|| unsafe { view_mut(lock, lock_len) });
    let (from, to) = (representation(from, from_seq), representation(to, to_seq));
    status(batch::convert(from, to, input, output, lock, options(bits)))
}

/// Converts the one item at `input` into `output` (see
/// [`batch::convert_one`]); returns its gimbal-lock flag, also written to
/// the byte at `lock`.
///
/// # Safety
/// As [`rk_convert`].
#[no_mangle]
pub unsafe extern "C" fn rk_convert_one(
    from: u32,
    from_seq: u32,
    to: u32,
    to_seq: u32,
    bits: u32,
    input: *const f64,
    output: *mut f64,
    lock: *mut u8,
) -> i32 {
    let (from, to) = (representation(from, from_seq), representation(to, to_seq));
    // SAFETY: the caller's contract, with the strides of one item.
    let (input, output, flag) = unsafe {
        (
            view(input, from.stride()),
            view_mut(output, to.stride()),
            view_mut(lock, 1),
        )
    };
    match batch::convert_one(from, to, input, output, options(bits)) {
        Ok(locked) => {
            // Not `fill`: on a slice of run-time length that is a
            // `memory.fill`, which V8 runs out of line (10 ns a call).
            if let Some(f) = flag.first_mut() {
                *f = u8::from(locked);
            }
            i32::from(locked)
        }
        Err(e) => batch_failed(e),
    }
}

/// Rotates `vectors` by `quaternions` into `output` (see
/// [`batch::apply_rotations`]).
///
/// # Safety
/// As [`rk_convert`].
#[no_mangle]
pub unsafe extern "C" fn rk_apply_rotations(
    bits: u32,
    quaternions: *const f64,
    quaternions_len: usize,
    vectors: *const f64,
    vectors_len: usize,
    output: *mut f64,
    output_len: usize,
) -> i32 {
    // SAFETY: the caller's contract.
    let (q, v, out) = unsafe {
        (
            view(quaternions, quaternions_len),
            view(vectors, vectors_len),
            view_mut(output, output_len),
        )
    };
    status(batch::apply_rotations(q, v, out, options(bits)))
}

/// The products `a[i] · b[i]` into `output` (see
/// [`batch::compose_rotations`]).
///
/// # Safety
/// As [`rk_convert`].
#[no_mangle]
pub unsafe extern "C" fn rk_compose_rotations(
    bits: u32,
    a: *const f64,
    a_len: usize,
    b: *const f64,
    b_len: usize,
    output: *mut f64,
    output_len: usize,
) -> i32 {
    // SAFETY: the caller's contract.
    let (a, b, out) = unsafe { (view(a, a_len), view(b, b_len), view_mut(output, output_len)) };
    status(batch::compose_rotations(a, b, out, options(bits)))
}
