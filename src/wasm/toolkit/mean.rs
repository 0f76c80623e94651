//! The export behind the façade's `mean` and `Rotations.prototype.mean`
//! ([`crate::mean::mean_of_quaternions`], SciPy's `Rotation.mean`), fed a
//! chunk at a time through the façade's reused batch buffers: copying a
//! million quaternions into a fresh wasm buffer took longer than summing
//! them.

use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::mean::{largest_weight, quaternion_count, scale_for, QuaternionSums};
use crate::wasm::batch::{prefix, Buffers};
use crate::wasm::rotation::rotation;
use crate::wasm::{fail, fail_item};

/// The running mean of one call: every weight first ([`MeanSums::weigh`],
/// then [`MeanSums::scale_weights`]), then the quaternions with their
/// weights ([`MeanSums::add`]), then [`MeanSums::mean`]. Refusals name
/// `rotations` and `opts.weights`, the façade's names, where the core
/// names its `q` and `weights`.
#[wasm_bindgen]
pub struct MeanSums {
    weighted: bool,
    largest: f64,
    sums: QuaternionSums,
}

#[wasm_bindgen]
impl MeanSums {
    /// The sums for `count` quaternions with `nw` weights where
    /// `weighted`, or `undefined` when those counts are refused.
    pub fn start(count: usize, nw: usize, weighted: bool) -> Option<MeanSums> {
        match quaternion_count(count.saturating_mul(4), weighted.then_some(nw)) {
            Ok(_) => Some(MeanSums {
                weighted,
                largest: 0.0,
                sums: QuaternionSums::new(1.0),
            }),
            Err(e) => {
                fail(facade_names(e), None);
                None
            }
        }
    }

    /// Checks the first `count` weights of the input of `buffers`.
    pub fn weigh(&mut self, buffers: &mut Buffers, count: usize) -> i32 {
        let w = match prefix(&mut buffers.input, count, "input") {
            Ok(w) => &*w,
            Err(e) => return e,
        };
        match largest_weight(w) {
            Ok(m) => {
                self.largest = self.largest.max(m);
                0
            }
            Err(e) => fail(facade_names(e), None),
        }
    }

    /// Scales the weights by the largest weighed (refused if every one
    /// was 0).
    pub fn scale_weights(&mut self) -> i32 {
        match scale_for(self.largest) {
            Ok(scale) => {
                self.sums = QuaternionSums::new(scale);
                0
            }
            Err(e) => fail(facade_names(e), None),
        }
    }

    /// Adds the `count` quaternions at the start of the input of
    /// `buffers`, followed by their `count` weights where weighted.
    pub fn add(&mut self, buffers: &mut Buffers, count: usize) -> i32 {
        let len = count.saturating_mul(4);
        let total = len.saturating_add(if self.weighted { count } else { 0 });
        let input = match prefix(&mut buffers.input, total, "input") {
            Ok(i) => &*i,
            Err(e) => return e,
        };
        let (q, w) = input.split_at(len);
        match self.sums.add(q, self.weighted.then_some(w)) {
            Ok(()) => 0,
            // An item's refusal keeps the core's name for it (`q`), as
            // convert's do: the façade names the batch and the item.
            Err(e) => fail_item(e, q, 4),
        }
    }

    /// The mean of the quaternions added (`[x, y, z, w]`, or `[w, x, y, z]`
    /// where `scalar_first`), canonical, to the output area.
    pub fn mean(&self, scalar_first: bool) -> i32 {
        rotation(self.sums.mean(scalar_first))
    }
}

/// `e` naming the façade's parameters: `rotations` for the core's `q`,
/// `opts.weights` for its `weights`.
fn facade_names(e: Error) -> Error {
    match e.param() {
        "q" => e.renamed("rotations"),
        "weights" => e.renamed("opts.weights"),
        _ => e,
    }
}
