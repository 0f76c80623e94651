//! Property tests on the pure core over raw f64 bit patterns (NaN, ±0,
//! subnormals, ±Infinity, 1e308 included): nothing panics, every accepted
//! input gives finite, well-formed output, every refused one an error.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::{FRAC_PI_2, PI};

use proptest::prelude::*;
use rotkit::{
    analyze_matrix, from_axis_angle, from_euler, from_matrix, from_rotation_vector, to_axis_angle, to_euler,
    to_matrix, to_rotation_vector, EulerSequence, Quaternion, Rotation,
};

/// Any f64 at all, from its bits.
fn any_bits() -> impl Strategy<Value = f64> {
    any::<u64>().prop_map(f64::from_bits)
}

/// Mostly ordinary numbers, sometimes special ones.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        1 => any_bits(),
        1 => prop::sample::select(vec![0.0, -0.0, 1e308, -1e308, 5e-324, f64::MIN_POSITIVE, f64::INFINITY, f64::NAN, 1.0]),
    ]
}

fn sequence() -> impl Strategy<Value = EulerSequence> {
    (0usize..24).prop_map(|i| EulerSequence::all().nth(i).unwrap())
}

fn assert_well_formed(r: Rotation) {
    let q = r.to_quaternion(false);
    assert!(q.iter().all(|c| c.is_finite()), "{q:?}");
    let n = q.iter().map(|c| c * c).sum::<f64>();
    assert!((n - 1.0).abs() <= 4.0 * f64::EPSILON, "{q:?} norm² {n}");
    assert!(q[3] >= 0.0, "{q:?}");
    let m = to_matrix(r);
    assert!(
        m.iter()
            .all(|c| c.is_finite() && c.abs() <= 1.0 + 4.0 * f64::EPSILON),
        "{m:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn quaternion_input(x in number(), y in number(), z in number(), w in number(), sf in any::<bool>()) {
        let all_finite = [x, y, z, w].iter().all(|c| c.is_finite());
        match Rotation::from_quaternion([x, y, z, w], sf) {
            Ok(r) => {
                prop_assert!(all_finite);
                assert_well_formed(r);
                for seq in EulerSequence::all() {
                    let e = to_euler(r, seq);
                    prop_assert!(e.angles.iter().all(|a| a.is_finite()));
                    prop_assert!(e.angles[0].abs() <= PI && e.angles[2].abs() <= PI);
                    if seq.is_proper() {
                        prop_assert!((0.0..=PI).contains(&e.angles[1]));
                    } else {
                        prop_assert!(e.angles[1].abs() <= FRAC_PI_2);
                    }
                }
                let aa = to_axis_angle(r);
                prop_assert!((0.0..=PI).contains(&aa.angle) && aa.axis.iter().all(|c| c.is_finite()));
                prop_assert!(to_rotation_vector(r).iter().all(|c| c.is_finite()));
            }
            Err(_) => prop_assert!(!all_finite || [x, y, z, w] == [0.0; 4]),
        }
    }

    #[test]
    fn euler_input(seq in sequence(), a in number(), b in number(), c in number()) {
        let all_finite = [a, b, c].iter().all(|v| v.is_finite());
        match from_euler(seq, [a, b, c]) {
            Ok(r) => { prop_assert!(all_finite); assert_well_formed(r); }
            Err(e) => { prop_assert!(!all_finite); prop_assert_eq!(e.param(), "angles"); }
        }
    }

    #[test]
    fn matrix_input(m in prop::array::uniform9(number()), ortho in any::<bool>()) {
        if let Ok(r) = from_matrix(m, ortho) {
            assert_well_formed(r);
        }
        // A report holds finite numbers, but for the NaN distance that
        // det ≤ 0 documents; what would overflow is an error.
        match analyze_matrix(m) {
            Ok(a) => {
                prop_assert!(a.determinant.is_finite() && a.orthonormality_error.is_finite(), "{:?}", a);
                prop_assert!(a.distance.is_finite() || (a.distance.is_nan() && a.determinant <= 0.0), "{:?}", a);
            }
            Err(e) => prop_assert_eq!(e.param(), "m"),
        }
    }

    #[test]
    fn axis_angle_input(axis in prop::array::uniform3(number()), angle in number()) {
        if let Ok(r) = from_axis_angle(axis, angle) {
            assert_well_formed(r);
        }
        if let Ok(r) = from_rotation_vector(axis) {
            assert_well_formed(r);
        }
    }

    #[test]
    fn quaternion_algebra(a in prop::array::uniform4(number()), b in prop::array::uniform4(number())) {
        let (p, q) = (Quaternion::from_array(a, false), Quaternion::from_array(b, false));
        let _ = (p + q, p - q, p * q, p * 2.0, p.dot(q), p.norm(), p.exp("q"), p.conjugate());
        if let Ok(n) = p.normalize("q") {
            prop_assert!((n.norm() - 1.0).abs() <= 4.0 * f64::EPSILON);
        }
        let _ = (p.inverse("q"), p.log("q"));
    }

    #[test]
    fn sequence_text(s in "\\PC{0,5}") {
        let _ = EulerSequence::parse("seq", &s);
    }
}
