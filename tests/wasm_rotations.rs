//! The raw exports under the toolkit's `Rotations` (`src/wasm/toolkit/
//! rotations.rs`), called inside wasm as the façade calls them: batch
//! inverses and angles through `Buffers`, the same numbers as the core's
//! batch functions, and refusals (a count past a buffer, a bad item) as
//! statuses, never a panic.
#![cfg(all(target_arch = "wasm32", feature = "toolkit"))]

use rotkit::batch::{invert_rotations, rotation_magnitudes, BatchOptions};
use rotkit::wasm::batch::Buffers;
use rotkit::wasm::{take_error, FAILED};
use wasm_bindgen_test::wasm_bindgen_test;

mod common;
use common::field;

const OPTS: BatchOptions = BatchOptions {
    degrees: false,
    scalar_first: false,
    orthonormalize: false,
    invalid_as_nan: false,
};

fn output(b: &mut Buffers, len: usize) -> Vec<f64> {
    let mut v = vec![0.0; len];
    b.output().subarray(0, len as u32).copy_to(&mut v);
    v
}

/// Quaternions that are not canonical or unit: a 90° turn with w < 0, a
/// half turn, a scaled quarter turn about x.
const Q: [f64; 12] = [0.0, 0.0, -1.0, -1.0, 0.0, -1.0, 0.0, 0.0, 3.0, 0.0, 0.0, 3.0];

#[wasm_bindgen_test]
fn inverses_and_angles_are_the_cores() {
    let mut b = Buffers::allocate(12, 12, 0).unwrap();
    b.input().copy_from(&Q);
    assert_eq!(b.invert_rotations(3, false), 0);
    let mut want = [0.0; 12];
    invert_rotations(&Q, &mut want, OPTS).unwrap();
    assert_eq!(output(&mut b, 12), want);

    assert_eq!(b.rotation_magnitudes(3, false, true), 0);
    let mut angles = [0.0; 3];
    rotation_magnitudes(
        &Q,
        &mut angles,
        BatchOptions {
            degrees: true,
            ..OPTS
        },
    )
    .unwrap();
    assert_eq!(output(&mut b, 3), angles);
    assert!((angles[0] - 90.0).abs() < 1e-13 && (angles[1] - 180.0).abs() < 1e-13);

    // Scalar first: the same rotations, read and written as [w, x, y, z].
    let first: Vec<f64> = Q.chunks(4).flat_map(|q| [q[3], q[0], q[1], q[2]]).collect();
    b.input().copy_from(&first);
    assert_eq!(b.invert_rotations(3, true), 0);
    let got = output(&mut b, 12);
    for i in 0..3 {
        assert_eq!(
            [got[4 * i + 1], got[4 * i + 2], got[4 * i + 3], got[4 * i]],
            want[4 * i..4 * i + 4]
        );
    }
}

#[wasm_bindgen_test]
fn refusals_are_statuses() {
    let mut b = Buffers::allocate(8, 8, 0).unwrap();
    b.input().copy_from(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(b.invert_rotations(2, false), FAILED);
    let e = take_error();
    assert_eq!(field(&e, "kind").as_string().unwrap(), "zeroNorm");
    assert_eq!(field(&e, "param").as_string().unwrap(), "quaternions");
    assert_eq!(field(&e, "item").as_f64(), Some(1.0));
    // A count past the buffers, and one that overflows: length refusals.
    for count in [3, usize::MAX] {
        assert_eq!(b.invert_rotations(count, false), FAILED);
        assert_eq!(field(&take_error(), "kind").as_string().unwrap(), "length");
        assert_eq!(b.rotation_magnitudes(count, false, false), FAILED);
        assert_eq!(field(&take_error(), "param").as_string().unwrap(), "input");
    }
    assert_eq!(b.rotation_magnitudes(0, false, false), 0);
}
