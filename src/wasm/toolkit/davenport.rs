//! Exports behind the façade's `fromDavenport`, `toDavenport` and
//! `DavenportAxes` (see [`crate::davenport`]): the axes as 9 numbers, the
//! three given one after another, and the order as a flag (`intrinsic`).
//! The core checks the axes at every call (3 normalizations and 2 dot
//! products, a few ns); the batch forms check them once per call.

use wasm_bindgen::prelude::*;

use crate::davenport::{from_davenport_in as from, to_davenport as to, DavenportOrder};
use crate::wasm::batch::{input_output, prefix, Buffers};
use crate::wasm::rotation::{held, rotation};
use crate::wasm::{degrees_of, fail, write};
use crate::Rotation;

fn order(intrinsic: bool) -> DavenportOrder {
    if intrinsic {
        DavenportOrder::Intrinsic
    } else {
        DavenportOrder::Extrinsic
    }
}

fn axes(a: [f64; 9]) -> [[f64; 3]; 3] {
    [[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]]
}

/// Whether `axes` (9 numbers) may be Davenport axes: status 0, or the
/// refusal naming `axes` (non-finite, a zero axis, consecutive axes not
/// orthogonal).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn davenport_axes_check(
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    a6: f64,
    a7: f64,
    a8: f64,
) -> i32 {
    let a = axes([a0, a1, a2, a3, a4, a5, a6, a7, a8]);
    match from(a, DavenportOrder::Extrinsic, [0.0; 3], false) {
        Ok(_) => 0,
        Err(e) => fail(e, None),
    }
}

/// The rotation of the Davenport angles `b0, b1, b2` (axis order, degrees
/// where `degrees`) about `axes` in `order` (see
/// [`crate::davenport::from_davenport`]), its quaternion to the output area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn from_davenport(
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    a6: f64,
    a7: f64,
    a8: f64,
    intrinsic: bool,
    b0: f64,
    b1: f64,
    b2: f64,
    degrees: bool,
) -> i32 {
    rotation(from(
        axes([a0, a1, a2, a3, a4, a5, a6, a7, a8]),
        order(intrinsic),
        [b0, b1, b2],
        degrees,
    ))
}

/// The Davenport angles of the rotation `[x, y, z, w]` (a canonical
/// quaternion the façade holds) about `axes` in `order` (see
/// [`crate::davenport::to_davenport`]), to the output area; returns the
/// gimbal-lock flag (0 or 1), or the refusal naming `axes`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn to_davenport(
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    a6: f64,
    a7: f64,
    a8: f64,
    intrinsic: bool,
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    degrees: bool,
) -> i32 {
    let a = axes([a0, a1, a2, a3, a4, a5, a6, a7, a8]);
    match to(held(x, y, z, w), a, order(intrinsic)) {
        Ok(d) => {
            write(&d.angles.map(|t| degrees_of(t, degrees)));
            i32::from(d.gimbal_lock)
        }
        Err(e) => fail(e, None),
    }
}

/// A batch's axes, the input's items after them and the output's items.
type Batch<'a> = ([[f64; 3]; 3], &'a [f64], &'a mut [f64]);

/// A batch's axes, checked (the input's first 9 numbers), the `count` items
/// of `per_item` numbers after them and the first `count · per_result`
/// numbers of the output; or the refusal.
fn axes_and_items(
    b: &mut Buffers,
    count: usize,
    per_item: usize,
    per_result: usize,
) -> Result<Batch<'_>, i32> {
    let a = prefix(&mut b.input, 9, "input")?;
    let a = axes([a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]]);
    if let Err(e) = from(a, DavenportOrder::Extrinsic, [0.0; 3], false) {
        return Err(fail(e, None));
    }
    let (input, output) = input_output(
        b,
        count.saturating_mul(per_item).saturating_add(9),
        count.saturating_mul(per_result),
    )?;
    Ok((a, &input[9..], output))
}

/// Writes a quaternion `[x, y, z, w]` at `out`, or `[w, x, y, z]` where
/// `scalar_first`.
fn put_quaternion(out: &mut [f64], q: [f64; 4], scalar_first: bool) {
    let q = if scalar_first { [q[3], q[0], q[1], q[2]] } else { q };
    out.copy_from_slice(&q);
}

#[wasm_bindgen]
impl Buffers {
    /// Davenport angles → quaternions: the input holds the axes (9
    /// numbers) then `count` triples of angles (axis order, degrees where
    /// `degrees`); the output gets `count` canonical quaternions. An item's
    /// refusal (a non-finite angle) names it.
    pub fn davenport_quaternions(
        &mut self,
        intrinsic: bool,
        count: usize,
        degrees: bool,
        scalar_first: bool,
    ) -> i32 {
        let (a, input, output) = match axes_and_items(self, count, 3, 4) {
            Ok(parts) => parts,
            Err(e) => return e,
        };
        let order = order(intrinsic);
        for (i, (t, q)) in input.chunks_exact(3).zip(output.chunks_exact_mut(4)).enumerate() {
            match from(a, order, [t[0], t[1], t[2]], degrees) {
                Ok(r) => put_quaternion(q, r.to_quaternion(false), scalar_first),
                Err(e) => return fail(e, Some(i)),
            }
        }
        0
    }

    /// Quaternions → Davenport angles: the input holds the axes (9
    /// numbers) then `count` quaternions (`[x, y, z, w]`, or `[w, x, y, z]`
    /// where `scalar_first`; any non-zero length); the output gets `count`
    /// triples of angles (degrees where `degrees`) followed by `count`
    /// gimbal-lock flags (0 or 1). An item's refusal (a zero or non-finite
    /// quaternion) names it.
    pub fn davenport_angles(
        &mut self,
        intrinsic: bool,
        count: usize,
        degrees: bool,
        scalar_first: bool,
    ) -> i32 {
        let (a, input, output) = match axes_and_items(self, count, 4, 4) {
            Ok(parts) => parts,
            Err(e) => return e,
        };
        let Some((angles, flags)) = output.split_at_mut_checked(3 * count) else {
            return 0;
        };
        let order = order(intrinsic);
        let items = input.chunks_exact(4).zip(angles.chunks_exact_mut(3)).zip(flags);
        for (i, ((q, out), flag)) in items.enumerate() {
            let r = match Rotation::from_quaternion([q[0], q[1], q[2], q[3]], scalar_first) {
                Ok(r) => r,
                Err(e) => return fail(e, Some(i)),
            };
            match to(r, a, order) {
                Ok(d) => {
                    out.copy_from_slice(&d.angles.map(|t| degrees_of(t, degrees)));
                    *flag = f64::from(u8::from(d.gimbal_lock));
                }
                Err(e) => return fail(e, Some(i)),
            }
        }
        0
    }
}
