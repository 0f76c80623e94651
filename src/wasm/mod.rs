//! The wasm side of the JavaScript binding: plain functions of numbers,
//! exported from the module, that the hand-written JavaScript layer
//! (`js/rotkit.js`) calls. JavaScript checks argument types and shapes and
//! builds the objects users see; these functions run the pure core and
//! report its errors.
//!
//! Why numbers only: every export that takes or returns JavaScript values
//! costs wasm-bindgen a shim of about 750 bytes and a boundary crossing of
//! about 100 ns, which made rotkit's wasm twice the size goal and its
//! single-rotation calls slower than three.js. Here a call is a plain wasm
//! call (a few ns), and the module needs no imports at all.
//!
//! The protocol:
//! - Small inputs and outputs go through a shared scratch area of
//!   [`SCRATCH_LEN`] f64s ([`rk_scratch`]); each function documents which
//!   slots it reads and writes. Outputs start at slot 0 unless stated.
//! - Strings (an Euler sequence to parse) go through a byte area
//!   ([`rk_text`], [`TEXT_LEN`] bytes).
//! - Euler sequences are passed as [`EulerSequence::index`] codes, from
//!   [`rk_parse_sequence`].
//! - A function returns a non-negative status (0, or a result such as the
//!   gimbal-lock flag) on success and [`FAILED`] when the core refused its
//!   input; the message, which names the parameter, is then at
//!   [`rk_message`] ([`rk_message_len`] bytes of UTF-8) and JavaScript
//!   throws it as a `RangeError`.
//! - Batch buffers are allocated with [`rk_alloc`] and released with
//!   [`rk_free`].
//!
//! Nothing here may panic (a panic is an opaque "RuntimeError:
//! unreachable" in JavaScript): codes are checked, buffers are bounded.

pub mod batch;
pub mod directx;
pub mod quaternion;
pub mod rotation;

use std::alloc::{alloc_zeroed, dealloc, Layout};
use std::cell::UnsafeCell;
use std::fmt::Write;

use crate::euler::EulerSequence;

/// Numbers in the scratch area: enough for the largest call, a DirectX
/// 4×4 matrix result or two 3×3 matrices.
pub const SCRATCH_LEN: usize = 32;
/// Bytes in the text area.
pub const TEXT_LEN: usize = 256;
/// The status of a call whose input the core refused.
pub const FAILED: i32 = -1;

/// A static that wasm code may change: a wasm instance runs one thread, and
/// no export holds a reference across a call.
struct Shared<T>(UnsafeCell<T>);
// SAFETY: wasm32-unknown-unknown without the atomics feature has one thread.
unsafe impl<T> Sync for Shared<T> {}

static SCRATCH: Shared<[f64; SCRATCH_LEN]> = Shared(UnsafeCell::new([0.0; SCRATCH_LEN]));
static TEXT: Shared<[u8; TEXT_LEN]> = Shared(UnsafeCell::new([0; TEXT_LEN]));
static MESSAGE: Shared<String> = Shared(UnsafeCell::new(String::new()));

/// The scratch area, for the duration of one export call.
fn scratch() -> &'static mut [f64; SCRATCH_LEN] {
    // SAFETY: one thread, and each export takes this once and drops it
    // before returning.
    unsafe { &mut *SCRATCH.0.get() }
}

/// `N` numbers from the scratch area, starting at slot `at`.
fn read<const N: usize>(at: usize) -> [f64; N] {
    let mut out = [0.0; N];
    out.copy_from_slice(&scratch()[at..at + N]);
    out
}

/// Writes `values` to the scratch area from slot 0.
fn write(values: &[f64]) {
    scratch()[..values.len()].copy_from_slice(values);
}

/// Records `error` as the message JavaScript will throw; returns [`FAILED`].
fn fail(error: impl std::fmt::Display) -> i32 {
    // SAFETY: as for `scratch`.
    let message = unsafe { &mut *MESSAGE.0.get() };
    message.clear();
    // Writing into a String cannot fail.
    let _ = write!(message, "{error}");
    FAILED
}

/// Writes an `Ok` result's numbers to the scratch area (status 0), or
/// records the error.
fn report<const N: usize, E: std::fmt::Display>(result: Result<[f64; N], E>) -> i32 {
    match result {
        Ok(values) => {
            write(&values);
            0
        }
        Err(e) => fail(e),
    }
}

/// The sequence with `code` from [`rk_parse_sequence`]; an unknown code
/// (which the JavaScript layer never passes) falls back to intrinsic XYZ.
fn sequence(code: u32) -> EulerSequence {
    EulerSequence::from_index(code as usize).unwrap_or(EulerSequence::from_valid_axes([0, 1, 2], true))
}

/// Radians from degrees where `degrees` is set.
fn radians(x: f64, degrees: u32) -> f64 {
    if degrees != 0 {
        x.to_radians()
    } else {
        x
    }
}

/// Degrees from radians where `degrees` is set.
fn degrees_of(x: f64, degrees: u32) -> f64 {
    if degrees != 0 {
        x.to_degrees()
    } else {
        x
    }
}

/// The address of the scratch area ([`SCRATCH_LEN`] f64s).
#[no_mangle]
pub extern "C" fn rk_scratch() -> *mut f64 {
    SCRATCH.0.get().cast()
}

/// The address of the text area ([`TEXT_LEN`] bytes).
#[no_mangle]
pub extern "C" fn rk_text() -> *mut u8 {
    TEXT.0.get().cast()
}

/// The address of the last error message (UTF-8).
#[no_mangle]
pub extern "C" fn rk_message() -> *const u8 {
    // SAFETY: as for `scratch`.
    unsafe { (&*MESSAGE.0.get()).as_ptr() }
}

/// The length in bytes of the last error message.
#[no_mangle]
pub extern "C" fn rk_message_len() -> usize {
    // SAFETY: as for `scratch`.
    unsafe { (&*MESSAGE.0.get()).len() }
}

/// Parses the `len` bytes of the text area as an Euler sequence (see
/// [`EulerSequence::parse`]): returns its code, or [`FAILED`] with a
/// message naming `seq`.
#[no_mangle]
pub extern "C" fn rk_parse_sequence(len: usize) -> i32 {
    // SAFETY: as for `scratch`.
    let bytes = unsafe { &(&*TEXT.0.get())[..len.min(TEXT_LEN)] };
    let text = String::from_utf8_lossy(bytes);
    match EulerSequence::parse("seq", &text) {
        Ok(seq) => seq.index() as i32,
        Err(e) => fail(e),
    }
}

/// The layout of a buffer of `bytes` bytes, 8-aligned for f64s; `None` for
/// a size wasm32 cannot hold.
fn layout(bytes: usize) -> Option<Layout> {
    Layout::from_size_align(bytes.max(8), 8).ok()
}

/// A zeroed buffer of `bytes` bytes, 8-aligned, or 0 where memory is
/// exhausted (JavaScript reports that as a `RangeError`).
#[no_mangle]
pub extern "C" fn rk_alloc(bytes: usize) -> *mut u8 {
    match layout(bytes) {
        // SAFETY: the layout has a non-zero size.
        Some(l) => unsafe { alloc_zeroed(l) },
        None => std::ptr::null_mut(),
    }
}

/// Releases a buffer from [`rk_alloc`] of the same size.
///
/// # Safety
/// `ptr` must come from `rk_alloc(bytes)` and not have been freed.
#[no_mangle]
pub unsafe extern "C" fn rk_free(ptr: *mut u8, bytes: usize) {
    if let (false, Some(l)) = (ptr.is_null(), layout(bytes)) {
        // SAFETY: the caller's contract.
        unsafe { dealloc(ptr, l) }
    }
}
