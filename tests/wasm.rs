//! The wasm core's exports (`src/wasm/`), called inside wasm as the
//! JavaScript layer calls them (`wasm-pack test --node`): numbers in and
//! out through the scratch area, a status, the description of a refusal,
//! batch buffers from `rk_alloc`, and no panic for any code or value. (The
//! JavaScript layer itself, which writes the messages, is tested from Node
//! in tests/js.)
#![cfg(target_arch = "wasm32")]

use rotkit::wasm::batch::{rk_compose_rotations, rk_convert, rk_convert_one};
use rotkit::wasm::directx::rk_directx;
use rotkit::wasm::quaternion::rk_quaternion;
use rotkit::wasm::rotation::{
    rk_apply, rk_equals, rk_from_euler, rk_from_matrix, rk_from_quaternion, rk_multiply, rk_to_euler,
    rk_to_matrix,
};
use rotkit::wasm::{
    rk_alloc, rk_free, rk_parse_sequence, rk_scratch, rk_text, FAILED, SCRATCH_LEN, TEXT_LEN,
};
use rotkit::{EulerSequence, Rotation};
use wasm_bindgen_test::wasm_bindgen_test as test;

fn scratch() -> &'static mut [f64] {
    // SAFETY: the test thread is the only user of the scratch area.
    unsafe { std::slice::from_raw_parts_mut(rk_scratch(), SCRATCH_LEN) }
}

/// The last refusal: kind, batch item (−1 for none), parameter, reason,
/// numbers.
fn refusal() -> (f64, f64, String, String, [f64; 4]) {
    let s = scratch();
    let (p, r) = (s[2] as usize, s[3] as usize);
    // SAFETY: the text area holds the parameter then the reason.
    let text = unsafe { std::slice::from_raw_parts(rk_text(), p + r) };
    let utf8 = |b: &[u8]| String::from_utf8(b.to_vec()).unwrap();
    (
        s[0],
        s[1],
        utf8(&text[..p]),
        utf8(&text[p..]),
        s[4..8].try_into().unwrap(),
    )
}

fn parse(seq: &str) -> i32 {
    // SAFETY: the text area holds TEXT_LEN bytes.
    let text = unsafe { std::slice::from_raw_parts_mut(rk_text(), TEXT_LEN) };
    text[..seq.len()].copy_from_slice(seq.as_bytes());
    rk_parse_sequence(seq.len())
}

#[test]
fn sequence_codes_are_the_index_in_all() {
    for (i, seq) in EulerSequence::all().enumerate() {
        assert_eq!(parse(&seq.to_string()), i as i32, "{seq}");
    }
    assert_eq!(parse("XyZ"), FAILED);
    let (kind, item, param, reason, _) = refusal();
    assert_eq!((kind, item, param.as_str()), (5.0, -1.0, "seq"));
    assert!(reason.starts_with("mixed case"), "{reason}");
}

#[test]
fn seed_quaternion_to_zyx_degrees() {
    scratch()[..4].copy_from_slice(&[0.653, -0.271, 0.653, 0.271]);
    assert_eq!(rk_from_quaternion(1), 0);
    let zyx = parse("ZYX") as u32;
    assert_eq!(rk_to_euler(zyx, 1), 1, "gimbal lock");
    let a = &scratch()[..3];
    assert!(
        (a[0] - 45.078).abs() < 5e-4 && a[1] == 90.0 && a[2] == 0.0,
        "{a:?}"
    );
}

#[test]
fn euler_round_trip_and_matrix_agree_with_the_core() {
    let seq = parse("zxz") as u32;
    scratch()[..3].copy_from_slice(&[0.3, 1.2, -2.5]);
    assert_eq!(rk_from_euler(seq, 0), 0);
    let q: [f64; 4] = scratch()[..4].try_into().unwrap();
    let core = rotkit::from_euler("zxz".parse().unwrap(), [0.3, 1.2, -2.5]).unwrap();
    assert_eq!(q, core.to_quaternion(false));
    assert_eq!(rk_to_matrix(), 0);
    assert_eq!(scratch()[..9], rotkit::to_matrix(core));
    assert_eq!(rk_from_matrix(0), 0);
    let back = Rotation::from_quaternion(scratch()[..4].try_into().unwrap(), false).unwrap();
    assert!(back.angle_to(core) < 1e-15);
}

#[test]
fn products_and_vectors_use_two_operands() {
    let half = 0.5f64.sqrt();
    scratch()[..8].copy_from_slice(&[0.0, 0.0, half, half, half, 0.0, 0.0, half]);
    assert_eq!(rk_multiply(), 0);
    assert_eq!(rk_equals(1e-12), 0);
    let s = scratch();
    let want = [0.5, 0.5, 0.5, 0.5];
    assert!(
        s[..4].iter().zip(want).all(|(a, b)| (a - b).abs() <= 2.3e-16),
        "{:?}",
        &s[..4]
    );
    s[..7].copy_from_slice(&[0.0, 0.0, half, half, 1.0, 0.0, 0.0]);
    assert_eq!(rk_apply(), 0);
    assert!((s[1] - 1.0).abs() < 1e-15 && s[0].abs() < 1e-15, "{:?}", &s[..3]);
}

#[test]
fn refusals_report_a_message_naming_the_parameter() {
    scratch()[..4].fill(0.0);
    assert_eq!(rk_from_quaternion(0), FAILED);
    assert_eq!(refusal().0, 3.0, "zero norm");
    assert_eq!(refusal().2, "q");
    scratch()[..9].copy_from_slice(&[-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    assert_eq!(rk_from_matrix(1), FAILED);
    let (kind, _, param, _, numbers) = refusal();
    assert_eq!((kind, param.as_str()), (6.0, "m"), "not a rotation");
    assert_eq!(numbers[..3], [-1.0, 0.0, 0.0], "determinant −1, not positive");
    scratch()[..8].copy_from_slice(&[1e308, 0.0, 0.0, 0.0, 1e308, 0.0, 0.0, 0.0]);
    assert_eq!(rk_quaternion(2, 0.0), FAILED, "1e308 + 1e308 overflows");
    assert_eq!((refusal().0, refusal().2.as_str()), (2.0, "add"));
}

#[test]
fn unknown_codes_are_refused_or_fall_back_without_a_panic() {
    assert_eq!(rk_quaternion(13, 0.0), FAILED);
    assert_eq!(refusal().0, 7.0);
    assert_eq!(rk_directx(10), FAILED);
    assert_eq!(refusal().0, 7.0);
    scratch()[..4].copy_from_slice(&[0.0, 0.0, 0.0, 1.0]);
    assert_eq!(rk_to_euler(999, 0), 0);
    assert_eq!(rk_from_euler(u32::MAX, 1), 0);
}

#[test]
fn batch_buffers_convert_and_report_the_item() {
    let n = 5;
    let bytes = n * 8 * (4 + 3) + n;
    let base = rk_alloc(bytes);
    assert!(!base.is_null());
    // SAFETY: the buffer holds n quaternions, n Euler triples and n flags.
    let (input, output, lock) = unsafe {
        let input = base.cast::<f64>();
        let output = input.add(4 * n);
        let lock = output.add(3 * n).cast::<u8>();
        (input, output, lock)
    };
    let quats: Vec<f64> = (0..n).flat_map(|i| [0.1 * i as f64, 0.2, -0.3, 0.9]).collect();
    // SAFETY: input has 4n numbers.
    unsafe { std::ptr::copy_nonoverlapping(quats.as_ptr(), input, 4 * n) };
    let zyx = parse("ZYX") as u32;
    // SAFETY: as allocated above.
    let status = unsafe { rk_convert(0, 0, 1, zyx, 0, input, 4 * n, output, 3 * n, lock, n) };
    assert_eq!(status, 0);
    for i in 0..n {
        let r = Rotation::from_quaternion(quats[4 * i..4 * i + 4].try_into().unwrap(), false).unwrap();
        let want = rotkit::to_euler(r, "ZYX".parse().unwrap()).angles;
        // SAFETY: output has 3n numbers.
        let got = unsafe { std::slice::from_raw_parts(output.add(3 * i), 3) };
        assert!(
            got.iter().zip(want).all(|(a, b)| (a - b).abs() < 4e-15),
            "item {i}: {got:?} vs {want:?}"
        );
    }
    // SAFETY: as above; one item.
    assert_eq!(unsafe { rk_convert_one(0, 0, 1, zyx, 0, input, output, lock) }, 0);
    // Item 3 zeroed: refused, by index.
    // SAFETY: input has 4n numbers.
    unsafe { std::slice::from_raw_parts_mut(input.add(12), 4).fill(0.0) };
    // SAFETY: as above.
    let status = unsafe { rk_convert(0, 0, 1, zyx, 0, input, 4 * n, output, 3 * n, lock, n) };
    assert_eq!(status, FAILED);
    let (kind, item, param, _, _) = refusal();
    assert_eq!((kind, item, param.as_str()), (3.0, 3.0, "q"), "item 3 is zero");
    // A length that is not a whole number of items.
    // SAFETY: as above, shorter.
    let status = unsafe { rk_compose_rotations(0, input, 7, input, 4, output, 4) };
    assert_eq!(status, FAILED);
    let (kind, item, param, _, numbers) = refusal();
    assert_eq!((kind, item, param.as_str()), (1.0, -1.0, "a"));
    assert_eq!(numbers[..3], [7.0, 4.0, 1.0], "length 7, not a multiple of 4");
    // SAFETY: allocated above.
    unsafe { rk_free(base) };
}
