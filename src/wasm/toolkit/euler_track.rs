//! The export behind the toolkit's `unwrapEuler` and `Rotations.prototype.toEuler`'s
//! `{ continuous: true }` (see [`crate::euler_track`]).

use wasm_bindgen::prelude::*;

use crate::euler_track;
use crate::wasm::batch::{input_output, status, Buffers};
use crate::wasm::sequence;

#[wasm_bindgen]
impl Buffers {
    /// [`euler_track::unwrap_euler`] of the first `count` frames of the
    /// input (triples of angles in the sequence with code `seq`, degrees
    /// where `degrees`) into the output: the whole track in one call, since
    /// each frame depends on the one before. A frame's refusal (a non-finite
    /// angle) names it.
    pub fn unwrap_euler(&mut self, seq: u32, count: usize, degrees: bool) -> i32 {
        let len = count.saturating_mul(3);
        let (input, output) = match input_output(self, len, len) {
            Ok(io) => io,
            Err(e) => return e,
        };
        output.copy_from_slice(input);
        status(euler_track::unwrap_euler(sequence(seq), output, degrees))
    }
}
