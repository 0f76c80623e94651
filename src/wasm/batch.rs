//! Exports behind the façade's `convert`, `applyRotations`,
//! `composeRotations` and `Batch`: [`Buffers`], Rust-owned memory for a
//! batch's input, output and gimbal-lock flags, seen from JavaScript
//! through typed-array views, and the conversions over them.
//!
//! Representations are codes (their place in
//! [`super::tables::REPRESENTATIONS`]), Euler sequences
//! [`super::parse_sequence`] codes.

use js_sys::{Float64Array, Uint8Array};
use wasm_bindgen::prelude::*;

use super::tables::representation;
use super::{fail, sequence};
use crate::batch::{self, BatchError, BatchOptions, Representation};
use crate::error::Error;
use crate::random::{random_quaternions, SplitMix64};

/// A zeroed vector of `n` items, or `None` where memory is exhausted (or
/// `n` items do not fit in the address space): never an abort.
fn zeroed<T: Copy + Default>(n: usize) -> Option<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).ok()?;
    // Not `resize`, whose own capacity check is a panic path.
    for slot in v.spare_capacity_mut().iter_mut().take(n) {
        slot.write(T::default());
    }
    // SAFETY: the first `n` items were just initialized, and the capacity
    // is at least `n`.
    unsafe { v.set_len(n) };
    Some(v)
}

pub(super) fn options(
    degrees: bool,
    scalar_first: bool,
    orthonormalize: bool,
    invalid_as_nan: bool,
) -> BatchOptions {
    BatchOptions {
        degrees,
        scalar_first,
        orthonormalize,
        invalid_as_nan,
    }
}

fn rep(code: u32, seq: u32) -> Representation {
    representation(code, sequence(seq)).unwrap_or(Representation::Quaternion)
}

/// Records a batch error (about the whole batch, or one item).
fn batch_failed(e: BatchError) -> i32 {
    fail(e.error, (e.index != usize::MAX).then_some(e.index))
}

pub(super) fn status(result: Result<(), BatchError>) -> i32 {
    result.map_or_else(batch_failed, |()| 0)
}

/// The first `len` numbers of `data`, or a length refusal naming `param`
/// (the buffer's length, and the `len` the call needs).
pub(super) fn prefix<'a, T>(data: &'a mut [T], len: usize, param: &'static str) -> Result<&'a mut [T], i32> {
    let have = data.len();
    data.get_mut(..len).ok_or_else(|| {
        fail(
            Error::Length {
                param,
                len: have,
                expected: len,
                multiple: false,
            },
            None,
        )
    })
}

/// The first `input` numbers of `b`'s input and `output` of its output, or
/// the status refusing the first that is too short (the toolkit's batch
/// exports all start so).
#[cfg(feature = "toolkit")]
pub(super) fn input_output(
    b: &mut Buffers,
    input: usize,
    output: usize,
) -> Result<(&mut [f64], &mut [f64]), i32> {
    Ok((
        prefix(&mut b.input, input, "input")?,
        prefix(&mut b.output, output, "out")?,
    ))
}

/// The first `count` items of `input` (as `from`) and of `output` (as
/// `to`), or the length refusal naming the buffer that is too short.
fn items<'a>(
    input: &'a mut [f64],
    output: &'a mut [f64],
    from: Representation,
    to: Representation,
    count: usize,
) -> Result<(&'a mut [f64], &'a mut [f64]), i32> {
    let input = prefix(input, count.saturating_mul(from.stride()), "input")?;
    let output = prefix(output, count.saturating_mul(to.stride()), "out")?;
    Ok((input, output))
}

/// A batch's memory: input numbers, output numbers and one gimbal-lock
/// byte per item, allocated once, zeroed, and owned by Rust.
#[wasm_bindgen]
pub struct Buffers {
    pub(super) input: Vec<f64>,
    pub(super) output: Vec<f64>,
    lock: Vec<u8>,
}

#[wasm_bindgen]
impl Buffers {
    /// Buffers of the given lengths, or `undefined` where the wasm memory
    /// cannot hold them.
    pub fn allocate(input: usize, output: usize, lock: usize) -> Option<Buffers> {
        Some(Buffers {
            input: zeroed(input)?,
            output: zeroed(output)?,
            lock: zeroed(lock)?,
        })
    }

    /// Nothing, through `&mut self`: the glue refuses that (it throws)
    /// while another call holds these buffers, and a call that never
    /// returned holds them for good (the stack ran out inside wasm: a trap,
    /// which skips the release). The façade checks its shared chunk buffers
    /// so before each use, and takes new ones where they are held.
    pub fn check(&mut self) {}

    /// A view of the input numbers. Like every view of wasm memory, it is
    /// emptied (detached) when that memory grows.
    pub fn input(&mut self) -> Float64Array {
        // SAFETY: the view lives in JavaScript, where the façade keeps these
        // buffers alive as long as any view of them is reachable.
        unsafe { Float64Array::view_mut_raw(self.input.as_mut_ptr(), self.input.len()) }
    }

    /// A view of the output numbers (see [`Buffers::input`]).
    pub fn output(&mut self) -> Float64Array {
        // SAFETY: as for `input`.
        unsafe { Float64Array::view_mut_raw(self.output.as_mut_ptr(), self.output.len()) }
    }

    /// A view of the gimbal-lock bytes (see [`Buffers::input`]).
    pub fn lock(&mut self) -> Uint8Array {
        // SAFETY: as for `input`.
        unsafe { Uint8Array::view_mut_raw(self.lock.as_mut_ptr(), self.lock.len()) }
    }

    /// Converts the first `count` items of the input from representation
    /// `from` to `to` into the output (see [`batch::convert`]), with
    /// gimbal-lock flags where `flags` asks for them and the lock buffer
    /// has room (the flags cost the loops time: they are written only when
    /// asked).
    #[allow(clippy::too_many_arguments)]
    pub fn convert(
        &mut self,
        from: u32,
        from_seq: u32,
        to: u32,
        to_seq: u32,
        degrees: bool,
        scalar_first: bool,
        orthonormalize: bool,
        invalid_as_nan: bool,
        count: usize,
        flags: bool,
    ) -> i32 {
        let (from, to) = (rep(from, from_seq), rep(to, to_seq));
        let (input, output) = match items(&mut self.input, &mut self.output, from, to, count) {
            Ok(io) => io,
            Err(e) => return e,
        };
        let lock = if !flags || self.lock.is_empty() {
            None
        } else {
            match prefix(&mut self.lock, count, "gimbalLock") {
                Ok(l) => Some(l),
                Err(e) => return e,
            }
        };
        let opts = options(degrees, scalar_first, orthonormalize, invalid_as_nan);
        status(batch::convert(from, to, input, output, lock, opts))
    }

    /// Converts the first item (see [`batch::convert_one`]); returns its
    /// gimbal-lock flag, also written to the first lock byte.
    #[allow(clippy::too_many_arguments)]
    pub fn convert_one(
        &mut self,
        from: u32,
        from_seq: u32,
        to: u32,
        to_seq: u32,
        degrees: bool,
        scalar_first: bool,
        orthonormalize: bool,
        invalid_as_nan: bool,
    ) -> i32 {
        let (from, to) = (rep(from, from_seq), rep(to, to_seq));
        let (input, output) = match items(&mut self.input, &mut self.output, from, to, 1) {
            Ok(io) => io,
            Err(e) => return e,
        };
        let opts = options(degrees, scalar_first, orthonormalize, invalid_as_nan);
        match batch::convert_one(from, to, input, output, opts) {
            Ok(locked) => {
                if let Some(f) = self.lock.first_mut() {
                    *f = u8::from(locked);
                }
                i32::from(locked)
            }
            Err(e) => batch_failed(e),
        }
    }

    /// Rotates vectors by quaternions (see [`batch::apply_rotations`]):
    /// the input holds `quaternions` numbers of quaternions, then the
    /// vectors.
    pub fn apply_rotations(&mut self, quaternions: usize, scalar_first: bool, invalid_as_nan: bool) -> i32 {
        let Some((q, v)) = self.input.split_at_checked(quaternions) else {
            return fail(Error::Overflow { param: "quaternions" }, None);
        };
        status(batch::apply_rotations(
            q,
            v,
            &mut self.output,
            options(false, scalar_first, false, invalid_as_nan),
        ))
    }

    /// The products `a[i] · b[i]` (see [`batch::compose_rotations`]): the
    /// input holds `a_len` numbers of `a`, then `b`.
    pub fn compose_rotations(&mut self, a_len: usize, scalar_first: bool, invalid_as_nan: bool) -> i32 {
        let Some((a, b)) = self.input.split_at_checked(a_len) else {
            return fail(Error::Overflow { param: "a" }, None);
        };
        status(batch::compose_rotations(
            a,
            b,
            &mut self.output,
            options(false, scalar_first, false, invalid_as_nan),
        ))
    }
}

/// A stream of uniform random rotations (see [`crate::random`]): a seeded
/// generator that fills batch buffers a chunk at a time, so that a long
/// series needs no buffer as long as itself and is the same series however
/// it is cut.
#[wasm_bindgen]
pub struct RandomStream {
    generator: SplitMix64,
}

#[wasm_bindgen]
impl RandomStream {
    /// The stream of the generator seeded with `seed` (a whole number below
    /// 2^53, which the façade checks).
    pub fn seeded(seed: f64) -> RandomStream {
        RandomStream {
            generator: SplitMix64::new(seed as u64),
        }
    }

    /// The next `count` rotations into the output of `buffers`, as
    /// `[x, y, z, w]` or, where `scalar_first`, `[w, x, y, z]`; the status
    /// refuses a count the output cannot hold.
    pub fn fill(&mut self, buffers: &mut Buffers, count: usize, scalar_first: bool) -> i32 {
        let output = match prefix(&mut buffers.output, count.saturating_mul(4), "out") {
            Ok(o) => o,
            Err(e) => return e,
        };
        random_quaternions(&mut self.generator, output);
        if scalar_first {
            for q in output.chunks_exact_mut(4) {
                q.rotate_right(1);
            }
        }
        0
    }
}
