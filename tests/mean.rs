//! `mean` and `mean_of_quaternions` against SciPy 1.17 (tests/fixtures/
//! mean.json, from scripts/fixtures/mean.py) and independent references:
//! the top eigenvector of Σ wᵢ q̂ᵢq̂ᵢᵀ by power iteration in double-double
//! arithmetic, the closed form for two rotations (the normalized sum of
//! their aligned quaternions, i.e. the slerp midpoint), the documented
//! answer where the mean is not unique, and every refusal.
#![cfg(not(target_arch = "wasm32"))]

use rotkit::{mean, mean_of_quaternions, Error, Rotation};

mod common;
use common::{numbers, scipy_cases, Dd, Rng};

fn quat(v: &[f64]) -> Rotation {
    Rotation::from_quaternion([v[0], v[1], v[2], v[3]], false).unwrap()
}

#[test]
fn matches_scipy() {
    let mut worst = 0.0f64;
    for case in scipy_cases("mean") {
        let kind = case["kind"].as_str().unwrap();
        let flat: Vec<f64> = case["quats"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(numbers)
            .collect();
        let w = case["weights"].as_array().map(|_| numbers(&case["weights"]));
        let got = mean_of_quaternions(&flat, false, w.as_deref()).unwrap();
        let scipy = quat(&numbers(&case["mean"]));
        let angle = got.angle_to(scipy);
        // A cluster's mean is well separated; uniformly random rotations'
        // is not (small eigenvalue gap), and both codes round more there.
        let tol = if kind == "random" { 1e-11 } else { 1e-13 };
        assert!(angle < tol, "{kind}: {angle} rad from SciPy");
        worst = worst.max(angle);
        // The same through Rotation values, and in the scalar-first layout.
        let rotations: Vec<Rotation> = flat.chunks(4).map(quat).collect();
        let via_rotations = mean(&rotations, w.as_deref()).unwrap();
        assert!(via_rotations.angle_to(scipy) < tol, "{kind}");
        let first: Vec<f64> = flat.chunks(4).flat_map(|q| [q[3], q[0], q[1], q[2]]).collect();
        // (Summed in the given order: the products round the same up to
        // the order of their factors.)
        assert!(
            mean_of_quaternions(&first, true, w.as_deref())
                .unwrap()
                .angle_to(got)
                < tol / 10.0,
            "{kind}"
        );
    }
    println!("worst vs SciPy: {worst:e} rad");
}

/// The top eigenvector of Σ wᵢ qᵢqᵢᵀ/‖qᵢ‖², the matrix built and iterated
/// in double-double (K + c·I shifted to make it positive definite and the
/// iteration converge on the largest eigenvalue).
fn reference_mean(q: &[[f64; 4]], w: &[f64]) -> Rotation {
    reference_mean_after(q, w, 2000)
}

/// [`reference_mean`] with `steps` steps of the power iteration (enough
/// for eigenvalues `r` apart relative to the largest: about 37/r).
fn reference_mean_after(q: &[[f64; 4]], w: &[f64], steps: usize) -> Rotation {
    let zero = Dd(0.0, 0.0);
    let mut k = [[zero; 4]; 4];
    for (qi, &wi) in q.iter().zip(w) {
        let d = qi.map(|c| Dd(c, 0.0));
        let n2 = d.iter().fold(zero, |s, &c| s.add(c.mul(c)));
        let f = Dd(wi, 0.0).div(n2);
        for i in 0..4 {
            for j in 0..4 {
                k[i][j] = k[i][j].add(f.mul(d[i]).mul(d[j]));
            }
        }
    }
    let mut v = [Dd(0.5, 0.0); 4];
    for _ in 0..steps {
        let mut next = [zero; 4];
        for i in 0..4 {
            for j in 0..4 {
                next[i] = next[i].add(k[i][j].mul(v[j]));
            }
        }
        // Rescale (by an f64, which keeps the direction to double-double).
        let m = next.iter().fold(0.0f64, |m, c| m.max(c.0.abs()));
        v = next.map(|c| c.mul(Dd(1.0 / m, 0.0)));
    }
    let [x, y, z, w] = v.map(|c| c.0 + c.1);
    Rotation::from_quaternion([x, y, z, w], false).unwrap()
}

#[test]
fn well_separated_means_match_double_double_power_iteration() {
    let mut rng = Rng(5);
    let mut worst = 0.0f64;
    for trial in 0..300 {
        let n = 2 + trial % 30;
        let centre = [rng.signed(), rng.signed(), rng.signed(), rng.signed()];
        let spread = [0.05, 0.2, 0.5][trial % 3];
        // Around the centre, at random lengths, half of them sign-flipped.
        let q: Vec<[f64; 4]> = (0..n)
            .map(|i| {
                let s = if i % 2 == 0 { 1.0 } else { -1.0 } * (0.01 + 5.0 * rng.uniform(0.0, 1.0));
                centre.map(|c| s * (c + spread * rng.signed()))
            })
            .collect();
        let w: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, 1.0)).collect();
        let flat: Vec<f64> = q.iter().flatten().copied().collect();
        let got = mean_of_quaternions(&flat, false, Some(&w)).unwrap();
        let angle = got.angle_to(reference_mean(&q, &w));
        assert!(angle <= 1e-14, "trial {trial}: {angle} rad");
        worst = worst.max(angle);
        let unweighted = mean_of_quaternions(&flat, false, None).unwrap();
        assert!(unweighted.angle_to(reference_mean(&q, &vec![1.0; n])) <= 1e-14);
    }
    println!("worst vs double-double power iteration: {worst:e} rad");
}

#[test]
fn long_spread_out_lists_keep_their_digits() {
    // Uniform rotations: the eigenvalues of Σ qqᵀ lie within about √n of
    // n/4, so the eigenvector is as sensitive to the sums' rounding as it
    // gets. Summed in one running total, 1e5 of them ended 2.0e-12 rad
    // from the exact sums' eigenvector and 1e6 1.2e-11; in runs added with
    // two-sum, 6.1e-14 and 1.3e-14, what the 4×4 eigensolve's own
    // rounding over this eigengap leaves.
    let mut rng = Rng(17);
    for (n, bound) in [(10_000, 6e-14), (100_000, 1.5e-13), (1_000_000, 1e-13)] {
        let q: Vec<[f64; 4]> = (0..n)
            .map(|_| rng.rotation_from_cube().to_quaternion(false))
            .collect();
        let flat: Vec<f64> = q.iter().flatten().copied().collect();
        let got = mean_of_quaternions(&flat, false, None).unwrap();
        let angle = got.angle_to(reference_mean_after(&q, &vec![1.0; n], 400_000));
        println!("{n} uniform rotations: {angle:e} rad from the double-double mean");
        assert!(angle <= bound, "{n}: {angle} rad");
    }
}

#[test]
fn the_mean_of_two_is_the_slerp_midpoint() {
    let mut rng = Rng(9);
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let p = [rng.signed(), rng.signed(), rng.signed(), rng.signed()];
        let q = [rng.signed(), rng.signed(), rng.signed(), rng.signed()];
        let (a, b) = (
            Rotation::from_quaternion(p, false).unwrap(),
            Rotation::from_quaternion(q, false).unwrap(),
        );
        let (qa, qb) = (a.to_quaternion(false), b.to_quaternion(false));
        let dot: f64 = (0..4).map(|i| qa[i] * qb[i]).sum();
        if dot.abs() < 0.05 {
            continue; // near π apart the midpoint is ill-conditioned
        }
        let s = dot.signum();
        let mid: [f64; 4] = std::array::from_fn(|i| qa[i] + s * qb[i]);
        let closed = Rotation::from_quaternion(mid, false).unwrap();
        let got = mean(&[a, b], None).unwrap();
        let angle = got.angle_to(closed);
        assert!(angle < 1e-14, "{angle}");
        assert!(got.angle_to(a.slerp(b, 0.5).unwrap()) < 1e-14);
        worst = worst.max(angle);
    }
    println!("worst vs the closed form for two: {worst:e} rad");
}

#[test]
fn a_mean_that_is_not_unique_is_the_one_nearest_the_identity() {
    // Orthogonal quaternions (rotations π apart): every unit quaternion of
    // their plane is a mean; the projection of the identity, normalized, is
    // [0, 1, 0, 1]/√2 here.
    let (p, q) = ([0.5, 0.5, 0.5, 0.5], [0.5, -0.5, 0.5, -0.5]);
    let h = 0.5f64.sqrt();
    for flat in [
        [p, q].concat(),
        [q, p].concat(),
        [p.map(|c| -3.0 * c), q].concat(),
    ] {
        let m = mean_of_quaternions(&flat, false, None)
            .unwrap()
            .to_quaternion(false);
        for (got, want) in m.iter().zip([0.0, h, 0.0, h]) {
            assert!((got - want).abs() < 1e-15, "{m:?}");
        }
    }
    // The identity and a half turn: the identity.
    let m = mean_of_quaternions(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0], false, None).unwrap();
    assert_eq!(m, Rotation::IDENTITY);
    // Two half turns about perpendicular axes (the projection of w is 0):
    // the one along x, first of the axes.
    let m = mean_of_quaternions(&[0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], false, None).unwrap();
    assert_eq!(m.to_quaternion(false), [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn extreme_lengths_are_normalized() {
    let h = 0.5f64.sqrt();
    for s in [1e300, 1e-300, 5e-324, f64::MAX, 1.0] {
        let m = mean_of_quaternions(
            &[0.0, 0.0, s, s, 0.0, 0.0, s, s],
            false,
            Some(&[f64::MAX, 5e-324]),
        )
        .unwrap();
        let [x, y, z, w] = m.to_quaternion(false);
        assert!(
            x == 0.0 && y == 0.0 && (z - h).abs() < 2e-16 && (w - h).abs() < 2e-16,
            "{s}"
        );
    }
}

#[test]
fn subnormal_weights_weigh_as_their_ratios() {
    // Weights below f64::MIN_POSITIVE: only their ratios matter, so the
    // mean of 0.2 and 0.6 rad about z is 0.4 rad for equal ones and the
    // first rotation alone where the other weighs 0.
    let z = |a: f64| rotkit::from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    let r = [z(0.2), z(0.6)];
    let flat: Vec<f64> = r.iter().flat_map(|r| r.to_quaternion(false)).collect();
    for (w, want) in [
        ([1e-320, 1e-320], 0.4),
        ([5e-324, 5e-324], 0.4),
        ([5e-324, 0.0], 0.2),
        ([2e-308, 2e-308], 0.4),
    ] {
        for got in [
            mean(&r, Some(&w)).unwrap(),
            mean_of_quaternions(&flat, false, Some(&w)).unwrap(),
        ] {
            let angle = got.angle_to(z(want));
            assert!(angle < 1e-15, "{w:?}: {angle}");
        }
    }
}

#[test]
fn items_of_extreme_length_among_ordinary_ones() {
    // Pairs where one item's norm² is out of range and the other's is not,
    // and an extreme odd item out: each is normalized on its own.
    let mut rng = Rng(21);
    for trial in 0..200 {
        let n = 3 + trial % 6;
        let q: Vec<[f64; 4]> = (0..n)
            .map(|i| {
                let s = match (i + trial) % 4 {
                    0 => 1e200,
                    1 => 1e-200,
                    _ => 1.0,
                };
                [
                    0.9 + 0.1 * rng.signed(),
                    0.1 * rng.signed(),
                    0.1 * rng.signed(),
                    0.1 * rng.signed(),
                ]
                .map(|c| c * s)
            })
            .collect();
        let w: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, 1.0)).collect();
        let flat: Vec<f64> = q.iter().flatten().copied().collect();
        let got = mean_of_quaternions(&flat, false, Some(&w)).unwrap();
        // The reference from the same directions at unit scale.
        let unit: Vec<[f64; 4]> = q
            .iter()
            .map(|v| {
                let m = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
                v.map(|c| c / m)
            })
            .collect();
        assert!(got.angle_to(reference_mean(&unit, &w)) < 1e-14, "trial {trial}");
    }
}

#[test]
fn refusals_name_the_argument() {
    let one = [0.0, 0.0, 0.0, 1.0];
    let r = [Rotation::IDENTITY];
    assert_eq!(mean(&[], None), Err(Error::Empty { param: "rotations" }));
    assert_eq!(
        mean_of_quaternions(&[], false, None),
        Err(Error::Empty { param: "q" })
    );
    assert_eq!(
        mean_of_quaternions(&[1.0, 0.0, 0.0], false, None),
        Err(Error::Length {
            param: "q",
            len: 3,
            expected: 4,
            multiple: true
        })
    );
    let wrong = Err(Error::Length {
        param: "weights",
        len: 2,
        expected: 1,
        multiple: false,
    });
    assert_eq!(mean_of_quaternions(&one, false, Some(&[1.0, 1.0])), wrong);
    assert_eq!(mean(&r, Some(&[1.0, 1.0])), wrong);
    for bad in [-1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0 - 1e-300] {
        assert_eq!(
            mean_of_quaternions(&one, false, Some(&[bad])),
            Err(Error::InvalidWeight { param: "weights" })
        );
        assert_eq!(
            mean(&r, Some(&[bad])),
            Err(Error::InvalidWeight { param: "weights" })
        );
    }
    assert_eq!(
        mean_of_quaternions(&[one, one].concat(), false, Some(&[0.0, 0.0])),
        Err(Error::ZeroWeights { param: "weights" })
    );
    assert_eq!(
        mean(&r, Some(&[0.0])),
        Err(Error::ZeroWeights { param: "weights" })
    );
    for bad in [f64::NAN, f64::INFINITY] {
        assert_eq!(
            mean_of_quaternions(&[one, [bad, 0.0, 0.0, 1.0]].concat(), false, None),
            Err(Error::NonFinite { param: "q" })
        );
    }
    assert_eq!(
        mean_of_quaternions(&[one, [0.0; 4]].concat(), false, Some(&[1.0, 0.0])),
        Err(Error::ZeroNorm { param: "q" })
    );
    // The odd item out, and one far into a long list.
    let mut long = [one; 7].concat();
    long[26] = f64::NAN;
    assert_eq!(
        mean_of_quaternions(&long, false, None),
        Err(Error::NonFinite { param: "q" })
    );
    long[26] = 0.0;
    long[8..12].fill(0.0);
    assert_eq!(
        mean_of_quaternions(&long, false, None),
        Err(Error::ZeroNorm { param: "q" })
    );
}
