//! Random rotations are uniform (Haar) on SO(3), by Kolmogorov–Smirnov tests
//! on a fixed seed: the rotation angle has the distribution function
//! `(θ − sin θ)/π` on [0, π] (density `2 sin²(θ/2)/π`), and each coordinate
//! of the axis is uniform on [−1, 1] (an isotropic direction, Archimedes).
//! The critical value at the 1% level is 1.628/√n.
#![cfg(not(target_arch = "wasm32"))]

use rotkit::random::{random_quaternions, random_rotation, SplitMix64};
use rotkit::Rotation;

const N: usize = 200_000;

/// The Kolmogorov–Smirnov statistic of `samples` against the distribution
/// function `cdf`.
fn ks(mut samples: Vec<f64>, cdf: impl Fn(f64) -> f64) -> f64 {
    samples.sort_by(f64::total_cmp);
    let n = samples.len() as f64;
    samples
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            let f = cdf(x);
            (f - i as f64 / n).max((i + 1) as f64 / n - f)
        })
        .fold(0.0, f64::max)
}

fn quaternions(seed: u64) -> Vec<f64> {
    let mut out = vec![0.0; 4 * N];
    random_quaternions(&mut SplitMix64::new(seed), &mut out);
    out
}

#[test]
fn angles_follow_2_sin2_half_over_pi() {
    let q = quaternions(2026);
    let angles: Vec<f64> = q
        .chunks_exact(4)
        .map(|c| 2.0 * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt().atan2(c[3].abs()))
        .collect();
    let d = ks(angles, |t| (t - t.sin()) / std::f64::consts::PI);
    let critical = 1.628 / (N as f64).sqrt();
    eprintln!("random: KS statistic of the angles {d:.2e} (1% critical value {critical:.2e})");
    assert!(d < critical, "{d} ≥ {critical}");
}

#[test]
fn axes_are_isotropic() {
    let q = quaternions(7);
    let critical = 1.628 / (N as f64).sqrt();
    for k in 0..3 {
        let coords: Vec<f64> = q
            .chunks_exact(4)
            .map(|c| c[k] / (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt())
            .collect();
        let d = ks(coords, |x| (x + 1.0) / 2.0);
        eprintln!("random: KS statistic of axis coordinate {k} {d:.2e}");
        assert!(d < critical, "axis {k}: {d} ≥ {critical}");
    }
}

#[test]
fn reproducible_canonical_and_unit() {
    let a = quaternions(1);
    assert_eq!(a, quaternions(1), "the same seed, the same rotations");
    assert_ne!(a, quaternions(2));
    let mut g = SplitMix64::new(1);
    for item in a.chunks_exact(4).take(1000) {
        assert_eq!(
            random_rotation(&mut g).to_quaternion(false),
            item,
            "the batch is the single calls in order"
        );
    }
    for c in a.chunks_exact(4) {
        assert!(c[3] >= 0.0);
        assert!((c.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 6e-16);
        // Canonical as drawn (the generator skips the sign rule where w > 0):
        // no −0, and the core's own canonical form is the same bits.
        assert!(c.iter().all(|x| !(*x == 0.0 && x.is_sign_negative())), "{c:?}");
        let q = [c[0], c[1], c[2], c[3]];
        let again = Rotation::from_quaternion(q, false).unwrap().to_quaternion(false);
        assert_eq!(again.map(f64::to_bits), q.map(f64::to_bits));
    }
    // Drawn two at a time: any count, odd ones too, is the same stream.
    for n in [1, 2, 3, 7] {
        let mut out = vec![0.0; 4 * n];
        random_quaternions(&mut SplitMix64::new(1), &mut out);
        assert_eq!(out, a[..4 * n], "{n} items");
    }
    // A length that is not a multiple of 4: out.len() / 4 rotations, as
    // documented, and the numbers after them left as they were.
    for len in [5, 6, 7, 13, 15] {
        let mut out = vec![-9.0; len];
        random_quaternions(&mut SplitMix64::new(1), &mut out);
        let whole = 4 * (len / 4);
        assert_eq!(out[..whole], a[..whole], "length {len}");
        assert!(out[whole..].iter().all(|&x| x == -9.0), "length {len}");
    }
}

#[test]
fn splitmix64_reference_outputs() {
    // The reference C implementation (Vigna's splitmix64.c) from state 0
    // and from state 1234567.
    let mut g = SplitMix64::new(0);
    assert_eq!(
        [g.next_u64(), g.next_u64(), g.next_u64()],
        [0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, 0x06c45d188009454f]
    );
    let mut g = SplitMix64::new(1234567);
    assert_eq!(
        [
            g.next_u64(),
            g.next_u64(),
            g.next_u64(),
            g.next_u64(),
            g.next_u64()
        ],
        [
            6457827717110365317,
            3203168211198807973,
            9817491932198370423,
            4593380528125082431,
            16408922859458223821
        ]
    );
}

#[test]
fn the_tests_catch_a_non_uniform_generator() {
    // Normalized points of the cube [−1, 1]⁴ crowd toward its corners: the
    // classic mistake. The same statistic must reject them.
    let mut g = SplitMix64::new(3);
    let angles: Vec<f64> = (0..N)
        .map(|_| {
            let q = [0; 4].map(|_| 2.0 * g.next_f64() - 1.0);
            2.0 * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt().atan2(q[3].abs())
        })
        .collect();
    let d = ks(angles, |t| (t - t.sin()) / std::f64::consts::PI);
    assert!(d > 10.0 * 1.628 / (N as f64).sqrt(), "{d}");
}

#[test]
fn seed_42_gives_the_documented_rotations() {
    // The same numbers tests/js/random.test.mjs pins for the wasm build.
    let mut out = [0.0; 8];
    random_quaternions(&mut SplitMix64::new(42), &mut out);
    assert_eq!(
        out,
        [
            0.42907345702591587,
            0.27263728597535264,
            -0.5518229749341014,
            0.6611023242333227,
            0.1916708890748631,
            0.7868110025651738,
            0.5371208118067583,
            0.23599141943656873
        ]
    );
}
