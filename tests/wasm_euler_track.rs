//! The toolkit's `unwrap_euler` export (`src/wasm/toolkit/euler_track.rs`),
//! called inside wasm as the façade calls it (`wasm-pack test --node --
//! --features toolkit`): the same bits as the pure core, in radians and
//! degrees for every sequence, and each refusal with the parameter and
//! the item it names; no count may panic.
#![cfg(target_arch = "wasm32")]
#![cfg(feature = "toolkit")]

use rotkit::random::{random_rotation, SplitMix64};
use rotkit::wasm::batch::Buffers;
use rotkit::wasm::FAILED;
use rotkit::{to_euler, unwrap_euler, EulerSequence};
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::{bits, field, refusal};

#[test]
fn unwrap_is_the_cores_bit_for_bit() {
    let mut rng = SplitMix64::new(7);
    for (code, seq) in EulerSequence::all().enumerate() {
        for degrees in [false, true] {
            let n = 40;
            let mut track = Vec::with_capacity(3 * n);
            for _ in 0..n {
                let a = to_euler(random_rotation(&mut rng), seq).angles;
                track.extend(if degrees { a.map(f64::to_degrees) } else { a });
            }
            let mut buffers = Buffers::allocate(3 * n, 3 * n, 0).unwrap();
            buffers.input().copy_from(&track);
            assert_eq!(buffers.unwrap_euler(code as u32, n, degrees), 0);
            let mut got = vec![0.0; 3 * n];
            buffers.output().copy_to(&mut got);
            let mut want = track.clone();
            unwrap_euler(seq, &mut want, degrees).unwrap();
            assert_eq!(bits(&got), bits(&want), "{seq}");
        }
    }
}

#[test]
fn refusals_name_the_frame() {
    let mut b = Buffers::allocate(9, 9, 0).unwrap();
    b.input()
        .copy_from(&[0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 0.0, f64::NAN, 0.0]);
    assert_eq!(b.unwrap_euler(0, 3, false), FAILED);
    let e = refusal("nonFinite", "angles");
    assert_eq!(field(&e, "item").as_f64(), Some(2.0));
    assert_eq!(b.unwrap_euler(0, 2, true), 0);
    assert_eq!(b.unwrap_euler(0, 0, true), 0);
    assert_eq!(b.unwrap_euler(0, 4, false), FAILED);
    refusal("length", "input");
    assert_eq!(b.unwrap_euler(0, usize::MAX, false), FAILED);
    refusal("length", "input");
    // An unknown sequence code (the façade never passes one) is XYZ's.
    assert_eq!(b.unwrap_euler(99, 1, false), 0);
}
