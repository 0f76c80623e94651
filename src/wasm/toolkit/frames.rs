//! Exports behind the façade's `changeFrame`, `changeFrameVector`,
//! `changeFrames` and `changeFrameVectors` (see [`crate::frame`]).
//!
//! A frame crosses the boundary as a code ([`frame_code`]): the façade has
//! the core parse each frame text once ([`parse_frame`]) and caches the
//! code, so the per-rotation calls take plain numbers.

use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::frame::{self, Frame};
use crate::presets;
use crate::wasm::batch::{input_output, Buffers};
use crate::wasm::rotation::{give, held};
use crate::wasm::{fail, fail_item, report};

/// Why a preset id is not a frame: its tool has no world axes.
pub const NO_WORLD: &str = "a preset without world axes, as math libraries have none";

/// The code of `f`: for its x, y and z axes in turn, 3 bits each (bits
/// `3k..3k+3`), the reference axis it lies along times 2, plus 1 where it
/// points the negative way.
pub fn frame_code(f: Frame) -> u32 {
    f.signed_axes().iter().enumerate().fold(0, |code, (k, &s)| {
        let bits = (u32::from(s.unsigned_abs()) - 1) * 2 + u32::from(s < 0);
        code | bits << (3 * k)
    })
}

/// The frame with [`frame_code`] `code`; any other number (which the
/// façade never passes) is the reference frame.
pub fn frame_of(code: u32) -> Frame {
    let mut text = [0u8; 6];
    for k in 0..3 {
        let bits = code >> (3 * k) & 7;
        text[2 * k] = if bits & 1 == 1 { b'-' } else { b'+' };
        // An axis number of 3 gives '[', which the parser refuses.
        text[2 * k + 1] = b'X' + (bits >> 1) as u8;
    }
    match std::str::from_utf8(&text) {
        Ok(t) if code < 1 << 9 => Frame::parse("frame", t).unwrap_or(Frame::REFERENCE),
        _ => Frame::REFERENCE,
    }
}

/// The frame `text` names: a preset id (exact: `"unity"`, `"ros"`, …, its
/// tool's world frame) or else a frame text (`"FLU"`, `"+X-Z+Y"`, see
/// [`Frame::parse`]). No preset id is also a frame text (the wasm tests
/// check it), so the order of the two looks decides nothing. Returns the
/// [`frame_code`], or [`crate::wasm::FAILED`] with
/// [`Error::InvalidFrame`] naming `frame` (a preset without a world frame
/// included), which the façade renames.
#[wasm_bindgen]
pub fn parse_frame(text: &str) -> i32 {
    let frame = match presets::find(text) {
        Some(p) => p.world.ok_or(Error::InvalidFrame {
            param: "frame",
            reason: NO_WORLD,
        }),
        None => Frame::parse("frame", text),
    };
    match frame {
        Ok(f) => frame_code(f) as i32,
        Err(e) => fail(e, None),
    }
}

/// The rotation `[x, y, z, w]` (canonical) written in frame `to` instead of
/// `from` ([`frame::change_frame`]: exact), to the output area.
#[wasm_bindgen]
pub fn change_frame(x: f64, y: f64, z: f64, w: f64, from: u32, to: u32) {
    give(frame::change_frame(
        held(x, y, z, w),
        frame_of(from),
        frame_of(to),
    ));
}

/// The coordinates in `to` of the vector with coordinates `(x, y, z)` in
/// `from` ([`frame::change_frame_vector`]), to the output area.
#[wasm_bindgen]
pub fn change_frame_vector(x: f64, y: f64, z: f64, from: u32, to: u32) -> i32 {
    report(frame::change_frame_vector(
        [x, y, z],
        frame_of(from),
        frame_of(to),
    ))
}

#[wasm_bindgen]
impl Buffers {
    /// [`frame::change_frame_quaternions`] of the first `count` quaternions
    /// of the input (`[x, y, z, w]`, or `[w, x, y, z]` where
    /// `scalar_first`) into the output, same layout.
    pub fn change_frames(&mut self, count: usize, from: u32, to: u32, scalar_first: bool) -> i32 {
        let len = count.saturating_mul(4);
        let (input, output) = match input_output(self, len, len) {
            Ok(io) => io,
            Err(e) => return e,
        };
        let result =
            frame::change_frame_quaternions(input, scalar_first, frame_of(from), frame_of(to), output);
        result.map_or_else(|e| fail_item(e, input, 4), |()| 0)
    }

    /// [`frame::change_frame_vectors`] of the first `count` vectors of the
    /// input into the output.
    pub fn change_frame_vectors(&mut self, count: usize, from: u32, to: u32) -> i32 {
        let len = count.saturating_mul(3);
        let (input, output) = match input_output(self, len, len) {
            Ok(io) => io,
            Err(e) => return e,
        };
        let result = frame::change_frame_vectors(input, frame_of(from), frame_of(to), output);
        result.map_or_else(|e| fail_item(e, input, 3), |()| 0)
    }
}
