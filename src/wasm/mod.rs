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
//!   input. The refusal is then described in the scratch area (see
//!   [`fail`]: the [`Error`] variant, the batch item, the numbers) and the
//!   text area (the parameter's name, the reason), and JavaScript writes
//!   the message and throws it as a `RangeError`. Formatting messages in
//!   JavaScript keeps Rust's formatting machinery (about 4 KB gzip) out of
//!   the wasm.
//! - Batch buffers are allocated with [`rk_alloc`] and released with
//!   [`rk_free`].
//!
//! Nothing here may panic (a panic is an opaque "RuntimeError:
//! unreachable" in JavaScript): codes are checked, buffers are bounded.

pub mod batch;
pub mod directx;
pub mod quaternion;
pub mod rotation;

use std::cell::UnsafeCell;

use crate::error::Error;
use crate::euler::EulerSequence;
use crate::heap::{Heap, PAGE};
use crate::matrix::ORTHONORMALITY_TOLERANCE;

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
/// The batch buffers' heap, on pages of its own from `memory.grow`; also
/// the global allocator (nothing else in rotkit allocates today), so that
/// std's dlmalloc (7 KB) is not linked.
static HEAP: Shared<Heap<Grow>> = Shared(UnsafeCell::new(Heap::new(grow)));

type Grow = fn(usize) -> Option<usize>;

struct GlobalHeap;

// SAFETY: one thread; `alloc` returns 8-aligned blocks of at least the
// size asked for, and refuses stricter alignments (nothing in rotkit asks).
unsafe impl std::alloc::GlobalAlloc for GlobalHeap {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        if layout.align() > 8 {
            return std::ptr::null_mut();
        }
        rk_alloc(layout.size())
    }

    unsafe fn dealloc(&self, ptr: *mut u8, _: std::alloc::Layout) {
        // SAFETY: `ptr` came from `alloc`.
        unsafe { rk_free(ptr) }
    }
}

#[global_allocator]
static GLOBAL: GlobalHeap = GlobalHeap;

fn grow(pages: usize) -> Option<usize> {
    let old = core::arch::wasm32::memory_grow(0, pages);
    (old != usize::MAX).then(|| old * PAGE)
}

/// The scratch area, for the duration of one export call.
fn scratch() -> &'static mut [f64; SCRATCH_LEN] {
    // SAFETY: one thread, and each export takes this once and drops it
    // before returning.
    unsafe { &mut *SCRATCH.0.get() }
}

/// `N` numbers from the scratch area, starting at slot `at`.
fn read<const N: usize>(at: usize) -> [f64; N] {
    crate::batch::read(scratch(), at)
}

/// Writes `values` to the scratch area from slot 0.
fn write(values: &[f64]) {
    crate::batch::write(scratch(), 0, values);
}

/// Describes a refusal for JavaScript and returns [`FAILED`]. Scratch slots:
/// 0 the kind (0 non-finite, 1 length, 2 overflow, 3 zero norm, 4 zero
/// axis, 5 not a sequence, 6 not a rotation, 7 internal), 1 the batch item
/// or −1, 2 and 3 the byte lengths of the parameter's name and of the
/// reason, written one after the other to the text area, then the numbers:
/// for a length, the length, the numbers expected and 1 where a multiple
/// is expected; for a matrix, its determinant, its orthonormality error,
/// 1 where the determinant is positive, and the tolerance.
#[inline(never)]
fn fail(error: &Error, item: Option<usize>) -> i32 {
    let (kind, reason, numbers) = match *error {
        Error::NonFinite { .. } => (0, "", [0.0; 4]),
        Error::Length {
            len,
            expected,
            multiple,
            ..
        } => (
            1,
            "",
            [len as f64, expected as f64, f64::from(u8::from(multiple)), 0.0],
        ),
        Error::Overflow { .. } => (2, "", [0.0; 4]),
        Error::ZeroNorm { .. } => (3, "", [0.0; 4]),
        Error::ZeroAxis { .. } => (4, "", [0.0; 4]),
        Error::InvalidSequence { reason, .. } => (5, reason, [0.0; 4]),
        Error::NotRotation {
            determinant,
            orthonormality_error,
            positive_determinant,
            ..
        } => (
            6,
            "",
            [
                determinant,
                orthonormality_error,
                f64::from(u8::from(positive_determinant)),
                ORTHONORMALITY_TOLERANCE,
            ],
        ),
    };
    describe(kind, item, error.param(), reason, numbers)
}

/// A refusal that only a caller other than rotkit's JavaScript layer can
/// cause (an unknown operation code): kind 7, `what` as the message.
fn fail_internal(what: &'static str) -> i32 {
    describe(7, None, what, "", [0.0; 4])
}

#[inline(never)]
fn describe(kind: u8, item: Option<usize>, param: &str, reason: &str, numbers: [f64; 4]) -> i32 {
    // SAFETY: as for `scratch`.
    let text = unsafe { &mut *TEXT.0.get() };
    let p = param.len().min(TEXT_LEN);
    let r = reason.len().min(TEXT_LEN - p);
    text[..p].copy_from_slice(&param.as_bytes()[..p]);
    text[p..p + r].copy_from_slice(&reason.as_bytes()[..r]);
    let s = scratch();
    s[0] = f64::from(kind);
    s[1] = item.map_or(-1.0, |i| i as f64);
    s[2] = p as f64;
    s[3] = r as f64;
    crate::batch::write(s, 4, &numbers);
    FAILED
}

/// Writes an `Ok` result's numbers to the scratch area (status 0), or
/// describes the error.
fn report<const N: usize>(result: Result<[f64; N], Error>) -> i32 {
    match result {
        Ok(values) => {
            write(&values);
            0
        }
        Err(e) => fail(&e, None),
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

/// Parses the `len` bytes of the text area (UTF-8) as an Euler sequence
/// (see [`EulerSequence::parse`]): returns its code, or [`FAILED`] naming
/// `seq`.
#[no_mangle]
pub extern "C" fn rk_parse_sequence(len: usize) -> i32 {
    // SAFETY: as for `scratch`.
    let bytes = unsafe { &(&*TEXT.0.get())[..len.min(TEXT_LEN)] };
    match EulerSequence::parse_bytes("seq", bytes) {
        Ok(seq) => seq.index() as i32,
        Err(e) => fail(&e, None),
    }
}

/// A zeroed, 8-aligned buffer of `bytes` bytes, or 0 where memory is
/// exhausted (JavaScript reports that as a `RangeError`).
#[no_mangle]
pub extern "C" fn rk_alloc(bytes: usize) -> *mut u8 {
    // SAFETY: one thread; the heap owns the pages it grew.
    match unsafe { (*HEAP.0.get()).alloc(bytes) } {
        Some(p) => p as *mut u8,
        None => std::ptr::null_mut(),
    }
}

/// Releases a buffer from [`rk_alloc`].
///
/// # Safety
/// `ptr` must come from `rk_alloc` and not have been freed.
#[no_mangle]
pub unsafe extern "C" fn rk_free(ptr: *mut u8) {
    if !ptr.is_null() {
        // SAFETY: the caller's contract.
        unsafe { (*HEAP.0.get()).free(ptr as usize) }
    }
}
