//! The batch operations that `Rotations` (the toolkit's rotation sets)
//! stand on: inverses and magnitudes over flat quaternion arrays, checked
//! against closed forms and against the single-rotation core.
#![cfg(not(target_arch = "wasm32"))]

use rotkit::batch::{invert_rotations, rotation_magnitudes, BatchOptions};
use rotkit::{Error, Rotation};

mod common;
use common::Lcg;

const OPTS: BatchOptions = BatchOptions {
    degrees: false,
    scalar_first: false,
    orthonormalize: false,
    invalid_as_nan: false,
};

#[test]
fn inverses_are_conjugates_made_canonical() {
    let h = 0.5f64.sqrt();
    // 90° about z; a half turn about x (w = 0, its own inverse); an
    // unnormalized quaternion with w < 0.
    let q = [0.0, 0.0, h, h, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, -2.0];
    let mut out = [0.0; 12];
    invert_rotations(&q, &mut out, OPTS).unwrap();
    assert_eq!(out[..8], [0.0, 0.0, -h, h, 1.0, 0.0, 0.0, 0.0]);
    // [0, 0, 2, −2] is −90° about z; its inverse is +90°: [0, 0, h, h].
    assert!((out[10] - h).abs() < 2e-16 && (out[11] - h).abs() < 2e-16 && out[8] == 0.0 && out[9] == 0.0);
    let mut sf = [0.0; 4];
    let opts = BatchOptions {
        scalar_first: true,
        ..OPTS
    };
    invert_rotations(&[h, 0.0, 0.0, h], &mut sf, opts).unwrap();
    assert_eq!(sf, [h, 0.0, 0.0, -h]);
}

#[test]
fn inverse_times_rotation_is_identity() {
    let mut rng = Lcg(7);
    let q: Vec<f64> = (0..400).map(|_| rng.signed()).collect();
    let mut inv = vec![0.0; 400];
    invert_rotations(&q, &mut inv, OPTS).unwrap();
    for i in 0..100 {
        let r = Rotation::from_quaternion(q[4 * i..4 * i + 4].try_into().unwrap(), false).unwrap();
        let ri = Rotation::from_quaternion(inv[4 * i..4 * i + 4].try_into().unwrap(), false).unwrap();
        assert!(r.multiply(ri).angle_to(Rotation::IDENTITY) < 5e-16);
    }
}

#[test]
fn magnitudes_are_rotation_angles() {
    let (s, c) = (0.3f64.sin(), 0.3f64.cos());
    // 0.6 rad about x, the identity, a half turn, 1e-12 rad (exact, not acos's 1e-8 floor).
    let q = [
        s, 0.0, 0.0, c, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 5e-13, 0.0, 0.0, 1.0,
    ];
    let mut out = [0.0; 4];
    rotation_magnitudes(&q, &mut out, OPTS).unwrap();
    assert!((out[0] - 0.6).abs() < 2e-16);
    assert_eq!(out[1], 0.0);
    assert!((out[2] - std::f64::consts::PI).abs() < 5e-16);
    assert!((out[3] - 1e-12).abs() < 1e-27);
    let mut deg = [0.0; 1];
    rotation_magnitudes(
        &q[..4],
        &mut deg,
        BatchOptions {
            degrees: true,
            ..OPTS
        },
    )
    .unwrap();
    assert!((deg[0] - 0.6f64.to_degrees()).abs() < 1e-13);
}

#[test]
fn bad_items_are_named_or_nan() {
    let q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    let mut out = [0.0; 8];
    let e = invert_rotations(&q, &mut out, OPTS).unwrap_err();
    assert_eq!(e.index, 1);
    assert_eq!(e.error, Error::ZeroNorm { param: "quaternions" });
    invert_rotations(
        &q,
        &mut out,
        BatchOptions {
            invalid_as_nan: true,
            ..OPTS
        },
    )
    .unwrap();
    assert!(out[4..].iter().all(|x| x.is_nan()) && out[..4] == [0.0, 0.0, 0.0, 1.0]);
    let mut m = [0.0; 2];
    rotation_magnitudes(
        &[f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        &mut m,
        BatchOptions {
            invalid_as_nan: true,
            ..OPTS
        },
    )
    .unwrap();
    assert!(m[0].is_nan() && m[1] == 0.0);
    assert!(matches!(
        invert_rotations(&[0.0; 5], &mut [0.0; 5], OPTS)
            .unwrap_err()
            .error,
        Error::Length {
            param: "quaternions",
            len: 5,
            expected: 4,
            multiple: true
        }
    ));
    assert!(matches!(
        rotation_magnitudes(&[0.0, 0.0, 0.0, 1.0], &mut [0.0; 2], OPTS)
            .unwrap_err()
            .error,
        Error::Length {
            param: "out",
            len: 2,
            expected: 1,
            multiple: false
        }
    ));
}
