//! `align_vectors` against SciPy 1.17 (tests/fixtures/align_vectors.json,
//! from scripts/fixtures/align_vectors.py) and against independent truths:
//! noise-free data rotated by a known rotation (recovered to ≤ 1e-12 rad),
//! rssd recomputed here from the matrix of the rotation found, the
//! one-pair and infinite-weight cases' defining properties, and every
//! refusal.
#![cfg(not(target_arch = "wasm32"))]

use rotkit::{align_vectors, from_unit_vectors, to_matrix, Error, Rotation};
use serde_json::Value;

mod common;
use common::{scipy_cases, Rng};

fn vectors(v: &Value) -> Vec<[f64; 3]> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let r = r.as_array().unwrap();
            [0, 1, 2].map(|i| r[i].as_f64().unwrap())
        })
        .collect()
}

fn weights(v: &Value) -> Option<Vec<f64>> {
    v.as_array().map(|w| {
        w.iter()
            .map(|x| {
                if x.as_str() == Some("inf") {
                    f64::INFINITY
                } else {
                    x.as_f64().unwrap()
                }
            })
            .collect()
    })
}

fn numbers<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().unwrap();
    assert_eq!(a.len(), N);
    std::array::from_fn(|i| a[i].as_f64().unwrap())
}

/// √(Σ wᵢ ‖aᵢ − M bᵢ‖²) with M the rotation's matrix (finite weights only):
/// the closed form, by another path than the library's quaternion.
fn rssd_by_matrix(r: Rotation, a: &[[f64; 3]], b: &[[f64; 3]], w: Option<&[f64]>) -> f64 {
    let m = to_matrix(r);
    let mut sum = 0.0;
    for i in 0..a.len() {
        let wi = w.map_or(1.0, |w| w[i]);
        if wi.is_infinite() {
            continue;
        }
        for row in 0..3 {
            let rb = m[3 * row] * b[i][0] + m[3 * row + 1] * b[i][1] + m[3 * row + 2] * b[i][2];
            sum += wi * (a[i][row] - rb) * (a[i][row] - rb);
        }
    }
    sum.sqrt()
}

#[test]
fn matches_scipy() {
    let (mut worst_angle, mut worst_rssd, mut worst_sens) = (0.0f64, 0.0f64, 0.0f64);
    let mut counted = 0;
    for case in scipy_cases("align_vectors") {
        let kind = case["kind"].as_str().unwrap();
        if kind == "collinear" {
            continue;
        }
        let (a, b, w) = (
            vectors(&case["a"]),
            vectors(&case["b"]),
            weights(&case["weights"]),
        );
        let fit = align_vectors(&a, &b, w.as_deref()).unwrap();
        let scipy = Rotation::from_quaternion(numbers(&case["quat"]), false).unwrap();
        let angle = fit.rotation.angle_to(scipy);
        assert!(angle < 1e-10, "{kind}: {angle} rad from SciPy");
        worst_angle = worst_angle.max(angle);
        // rssd: against SciPy's residuals evaluated directly (SciPy's own
        // rssd cancels: it is also compared, more loosely), and against the
        // closed form with rotkit's rotation.
        let direct = case["rssd_direct"].as_f64().unwrap();
        let err = (fit.rssd - direct).abs();
        assert!(
            err < 1e-10 * direct.max(1.0),
            "{kind}: rssd {} vs {direct}",
            fit.rssd
        );
        worst_rssd = worst_rssd.max(err / direct.max(1.0));
        assert!((fit.rssd - case["rssd"].as_f64().unwrap()).abs() < 1e-7, "{kind}");
        // The two evaluations differ by the rounding of the residuals, a few
        // ulps of the vectors' size each.
        let mine = rssd_by_matrix(fit.rotation, &a, &b, w.as_deref());
        let size = a.iter().chain(&b).fold(0.0f64, |m, v| m.max(norm(*v)));
        assert!(
            (fit.rssd - mine).abs() <= 1e-14 * size,
            "{kind}: {} vs {mine}",
            fit.rssd
        );
        match (&case["sensitivity"], fit.sensitivity) {
            (Value::Null, None) => {}
            (s, Some(got)) if !s.is_null() => {
                let want: [f64; 9] = numbers(s);
                let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (g, x) in got.iter().zip(want) {
                    let rel = (g - x).abs() / scale;
                    assert!(rel < 1e-10, "{kind}: sensitivity {got:?} vs {want:?}");
                    worst_sens = worst_sens.max(rel);
                }
            }
            (s, got) => panic!("{kind}: sensitivity {got:?}, SciPy {s}"),
        }
        assert!(fit.unique, "{kind}");
        counted += 1;
    }
    assert!(counted >= 25);
    println!("worst vs SciPy: angle {worst_angle:e} rad, rssd {worst_rssd:e} (relative), sensitivity {worst_sens:e}");
}

/// Collinear sets: every best rotation takes the common direction of the
/// b's to that of the a's; SciPy returns an SVD-dependent one, rotkit the
/// smallest (`from_unit_vectors`), flagged not unique, without sensitivity.
#[test]
fn collinear_sets_give_the_smallest_best_rotation() {
    let mut seen = 0;
    for case in scipy_cases("align_vectors")
        .iter()
        .filter(|c| c["kind"] == "collinear")
    {
        let (a, b) = (vectors(&case["a"]), vectors(&case["b"]));
        let fit = align_vectors(&a, &b, None).unwrap();
        assert!(!fit.unique);
        assert_eq!(fit.sensitivity, None);
        // The a's and b's are c·ua and c·ub with the same c: the direction
        // ub goes to ua.
        let smallest = from_unit_vectors(b[0], a[0]).unwrap();
        assert!(
            fit.rotation.angle_to(smallest) < 1e-15,
            "{}",
            fit.rotation.angle_to(smallest)
        );
        // SciPy's rotation also maps ub to ua (one of the best).
        let scipy = Rotation::from_quaternion(numbers(&case["quat"]), false).unwrap();
        let (mine, theirs) = (fit.rotation.apply(b[0]).unwrap(), scipy.apply(b[0]).unwrap());
        for i in 0..3 {
            assert!((mine[i] - theirs[i]).abs() < 1e-12 * (1.0 + a[0][i].abs()));
        }
        let direct = case["rssd_direct"].as_f64().unwrap();
        assert!(
            (fit.rssd - direct).abs() < 1e-12 * direct.max(1.0),
            "{} vs {direct}",
            fit.rssd
        );
        seen += 1;
    }
    assert_eq!(seen, 3);
}

#[test]
fn noise_free_data_recovers_the_rotation() {
    let mut rng = Rng(7);
    let mut worst = 0.0f64;
    let mut worst_rssd = 0.0f64;
    for trial in 0..2000 {
        let truth = rng.rotation_from_cube();
        let n = 2 + trial % 12;
        let scale = [1.0, 1e-300, 1e300, 3.0][trial % 4];
        let b: Vec<[f64; 3]> = (0..n)
            .map(|_| [rng.signed(), rng.signed(), rng.signed()].map(|c| c * scale))
            .collect();
        let a: Vec<[f64; 3]> = b.iter().map(|&v| truth.apply(v).unwrap()).collect();
        let w: Vec<f64> = (0..n).map(|_| 0.1 + rng.uniform(0.0, 1.0)).collect();
        let weighted = trial % 2 == 0;
        let fit = align_vectors(&a, &b, weighted.then_some(&w[..])).unwrap();
        let angle = fit.rotation.angle_to(truth);
        assert!(angle <= 1e-12, "trial {trial}: {angle} rad");
        worst = worst.max(angle);
        assert!(fit.unique);
        // The data fit exactly up to the rounding in a = R b: rssd is at
        // rounding level of the vectors' size, and equals the closed form.
        assert!(
            fit.rssd <= 1e-14 * scale * n as f64,
            "trial {trial}: rssd {}",
            fit.rssd
        );
        if scale == 1.0 || scale == 3.0 {
            let closed = rssd_by_matrix(fit.rotation, &a, &b, weighted.then_some(&w[..]));
            let err = (fit.rssd - closed).abs();
            assert!(err <= 2e-14 * scale, "trial {trial}: {} vs {closed}", fit.rssd);
            worst_rssd = worst_rssd.max(err);
        }
    }
    println!("noise-free recovery: worst {worst:e} rad; rssd vs closed form {worst_rssd:e}");
}

#[test]
fn nearly_collinear_pairs_lose_only_what_the_data_does() {
    // Two (or three) pairs d apart: the answer moves with the data's
    // rounding by about ε/d; the q-method alone lost ε/d² (6e-9 rad at
    // d = 1e-4, 3e-5 at 1e-6), as any solver of B formed in f64 does.
    let mut rng = Rng(11);
    let mut worst = [0.0f64; 5];
    for trial in 0..400 {
        let truth = rng.rotation_from_cube();
        let frame = rng.rotation_from_cube();
        let k = trial % 5;
        let d = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6][k];
        let mut b = vec![
            frame.apply([1.0, 0.0, 0.0]).unwrap(),
            frame.apply([1.0, d, 0.0]).unwrap(),
        ];
        if trial % 2 == 1 {
            b.push(frame.apply([1.0, -0.5 * d, 0.25 * d]).unwrap());
        }
        let a: Vec<[f64; 3]> = b.iter().map(|&v| truth.apply(v).unwrap()).collect();
        let fit = align_vectors(&a, &b, None).unwrap();
        let angle = fit.rotation.angle_to(truth);
        assert!(fit.unique, "trial {trial}, d {d}");
        assert!(angle <= 4e-16 / d + 2e-15, "trial {trial}, d {d}: {angle:e} rad");
        worst[k] = worst[k].max(angle);
    }
    println!("nearly collinear pairs, d = 1e-2 … 1e-6: worst {worst:?} rad");
}

/// Against the exact best rotation of the data as given (80-digit SVD,
/// tests/fixtures/align_exact.json from scripts/fixtures/align_exact.py):
/// pairs d = 1e-3 … 1e-16 apart, `a = R b` rounded to f64. Wherever the
/// data determine the rotation to f64 (`soft` = (s₂+s₃)/s₁ ≥ 1e-16,
/// SciPy's line) it is unique and within a few 1e-16 rad of the best;
/// below, it is flagged not unique and still the best, to what double-double
/// `B` resolves (about 2⁻¹⁰⁴/soft rad); at rounding level (collinear), one
/// of the best. Before, pairs under about 3e-7 apart came back up to 3 rad
/// from the best, and 3e-7 apart 2.2e-11 rad. The sensitivity matrix
/// against SciPy's formula from the 80-digit singular values: it was
/// 4.9e-3 off (relative) at soft = 2.5e-14 (the last case; SciPy's 3.7e-4),
/// taking s₂ + s₃ from K's f64 eigenvalues.
#[test]
fn nearly_collinear_pairs_give_the_best_rotation_of_the_data() {
    let cases = common::fixture("align_exact");
    let cases = cases["cases"].as_array().unwrap();
    let (mut worst, mut worst_sensitivity) = ([0.0f64; 2], 0.0f64);
    for (i, case) in cases.iter().enumerate() {
        let (a, b, w) = (
            vectors(&case["a"]),
            vectors(&case["b"]),
            weights(&case["weights"]),
        );
        let best = Rotation::from_quaternion(numbers(&case["best"]), false).unwrap();
        let soft = case["soft"].as_f64().unwrap();
        let fit = align_vectors(&a, &b, w.as_deref()).unwrap();
        let angle = fit.rotation.angle_to(best);
        assert_eq!(fit.unique, soft >= 1e-16, "case {i}: soft {soft:e}");
        assert_eq!(fit.sensitivity.is_some(), fit.unique, "case {i}");
        if soft >= 1e-16 {
            assert!(angle <= 4e-16, "case {i}: soft {soft:e}: {angle:e} rad");
            worst[0] = worst[0].max(angle);
            if let (Some(got), Some(want)) = (fit.sensitivity, case["sensitivity"].as_array()) {
                let want: Vec<f64> = want.iter().map(|v| v.as_f64().unwrap()).collect();
                // Scaled by the largest entry: at 1e-100 the entries' squares overflow.
                let top = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let diff = (0..9)
                    .map(|k| ((got[k] - want[k]) / top).powi(2))
                    .sum::<f64>()
                    .sqrt();
                let rel = diff / want.iter().map(|v| (v / top).powi(2)).sum::<f64>().sqrt();
                assert!(rel <= 4e-15, "case {i}: soft {soft:e}: sensitivity {rel:e} off");
                worst_sensitivity = worst_sensitivity.max(rel);
            }
        } else if soft >= 1e-28 {
            assert!(
                angle <= 4e-16 + 2f64.powi(-102) / soft,
                "case {i}: soft {soft:e}: {angle:e} rad"
            );
            worst[1] = worst[1].max(angle * soft);
        } else {
            // Every rotation about the common direction is as good, to
            // the curvature the library takes for rounding (2⁻⁹⁶ of
            // Σ wᵢ|aᵢ||bᵢ|, which moves Σ wᵢ‖aᵢ − R bᵢ‖² by up to 4 times
            // that): the rssd is the best one's, to that.
            let best_rssd = rssd_by_matrix(best, &a, &b, w.as_deref());
            let total: f64 = (0..a.len())
                .map(|k| w.as_ref().map_or(1.0, |w| w[k]) * norm(a[k]) * norm(b[k]))
                .sum();
            let bound = best_rssd.hypot((2f64.powi(-94) * total).sqrt()) + 1e-15 * norm(b[0]);
            assert!(fit.rssd <= bound, "case {i}: {} vs {best_rssd}", fit.rssd);
        }
    }
    println!(
        "exact best: unique within {:e} rad, sensitivity within {worst_sensitivity:e} (relative); below \
         SciPy's line, error × soft ≤ {:e}",
        worst[0], worst[1]
    );
}

#[test]
fn noisy_rssd_is_the_closed_form() {
    let mut rng = Rng(11);
    for trial in 0..500 {
        let truth = rng.rotation_from_cube();
        let n = 3 + trial % 9;
        let b: Vec<[f64; 3]> = (0..n)
            .map(|_| [rng.signed(), rng.signed(), rng.signed()])
            .collect();
        let a: Vec<[f64; 3]> = b
            .iter()
            .map(|&v| truth.apply(v).unwrap().map(|c| c + 0.05 * rng.signed()))
            .collect();
        let w: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, 1.0)).collect();
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        let closed = rssd_by_matrix(fit.rotation, &a, &b, Some(&w));
        assert!((fit.rssd - closed).abs() <= 1e-14, "{} vs {closed}", fit.rssd);
        // Optimality: small rotations of the answer never fit better.
        for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]] {
            for angle in [1e-4, -1e-4] {
                let nudge = rotkit::from_rotation_vector(axis.map(|c| c * angle)).unwrap();
                let other = rssd_by_matrix(nudge.multiply(fit.rotation), &a, &b, Some(&w));
                assert!(other >= closed - 1e-12, "trial {trial}: {other} < {closed}");
            }
        }
    }
}

#[test]
fn one_pair_is_the_smallest_rotation() {
    for (a, b, w, rssd) in [
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], None, 0.0),
        ([0.0, 0.0, 1.0], [0.0, 0.0, -3.0], None, 2.0),
        ([1.0, 2.0, 2.0], [0.0, 5.0, 0.0], Some(4.0), 4.0),
        ([1.0, 2.0, 2.0], [0.0, 5.0, 0.0], Some(f64::INFINITY), 0.0),
        ([1e-300, 0.0, 0.0], [0.0, 0.0, 1e300], None, 1e300),
    ] {
        let ws = w.map(|w| [w]);
        let fit = align_vectors(&[a], &[b], ws.as_ref().map(|w| &w[..])).unwrap();
        assert_eq!(fit.rotation, from_unit_vectors(b, a).unwrap());
        assert!(
            (fit.rssd - rssd).abs() <= 1e-15 * rssd.max(1.0),
            "{} vs {rssd}",
            fit.rssd
        );
        assert_eq!(fit.sensitivity, None);
        assert!(fit.unique);
    }
}

#[test]
fn infinite_weight_matches_its_pair_exactly() {
    let mut rng = Rng(3);
    for trial in 0..300 {
        let n = 2 + trial % 6;
        let a: Vec<[f64; 3]> = (0..n)
            .map(|_| [rng.signed(), rng.signed(), rng.signed()])
            .collect();
        let b: Vec<[f64; 3]> = (0..n)
            .map(|_| [rng.signed(), rng.signed(), rng.signed()])
            .collect();
        let p = trial % n;
        let mut w: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, 1.0)).collect();
        w[p] = f64::INFINITY;
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        // R b_p points exactly along a_p.
        let rb = fit.rotation.apply(b[p]).unwrap();
        let (na, nb) = (norm(a[p]), norm(b[p]));
        for i in 0..3 {
            assert!(
                (rb[i] / nb - a[p][i] / na).abs() < 1e-15,
                "trial {trial}: {:e}",
                rb[i] / nb - a[p][i] / na
            );
        }
        // The best about that axis: rotating further about a_p fits worse.
        let closed = rssd_by_matrix(fit.rotation, &a, &b, Some(&w));
        assert!((fit.rssd - closed).abs() < 1e-14);
        for angle in [1e-4, -1e-4] {
            let nudge = rotkit::from_rotation_vector(a[p].map(|c| c / na * angle)).unwrap();
            assert!(rssd_by_matrix(nudge.multiply(fit.rotation), &a, &b, Some(&w)) >= closed - 1e-12);
        }
        // It is the limit of a huge finite weight: the finite solutions
        // approach it as O(1/w).
        let off = |weight: f64| {
            let mut big = w.clone();
            big[p] = weight;
            align_vectors(&a, &b, Some(&big))
                .unwrap()
                .rotation
                .angle_to(fit.rotation)
        };
        let (near, nearer) = (off(1e3), off(1e6));
        assert!(
            nearer < 1e-4 && nearer < near / 100.0,
            "trial {trial}: {near} {nearer}"
        );
    }
    // Every other pair along the primary one: the angle about it is free.
    let fit = align_vectors(
        &[[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
        &[[0.0, 1.0, 0.0], [0.0, 3.0, 0.0]],
        Some(&[f64::INFINITY, 1.0]),
    )
    .unwrap();
    assert!(!fit.unique);
    assert_eq!(
        fit.rotation,
        from_unit_vectors([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]).unwrap()
    );
    assert!((fit.rssd - 1.0).abs() < 1e-15);
}

/// Secondary pairs far smaller than the infinitely weighted one: each
/// pair's terms are computed at its own scale. From one scale for all the
/// vectors, the second pair [0, s, 0] / [0, 0, s] under a primary [1, 0, 0]
/// was honoured down to s = 1e-160 and at 1e-200 gave the identity with
/// `unique` false; its residual squared underflowed in `rssd` too.
#[test]
fn infinite_weight_with_secondary_pairs_far_smaller() {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // −90° about x takes [0, 0, s] to [0, s, 0].
    let quarter = Rotation::from_quaternion([-h, 0.0, 0.0, h], false).unwrap();
    for (big, small) in [
        (1.0, 1e-200),
        (1.0, 1e-300),
        (1.0, 5e-324),
        (1e300, 1e-300),
        (1e-300, 1e300),
        (1e10, 1e-310),
    ] {
        let a = [[big, 0.0, 0.0], [0.0, small, 0.0]];
        let b = [[big, 0.0, 0.0], [0.0, 0.0, small]];
        let fit = align_vectors(&a, &b, Some(&[f64::INFINITY, 1.0])).unwrap();
        assert!(fit.unique, "{big:e} {small:e}");
        assert!(
            fit.rotation.angle_to(quarter) <= 4e-16,
            "{big:e} {small:e}: {:?}",
            fit.rotation
        );
        // Lengths s and 2s: the residual is s.
        let b2 = [[big, 0.0, 0.0], [0.0, 0.0, 2.0 * small]];
        let fit = align_vectors(&a, &b2, Some(&[f64::INFINITY, 1.0])).unwrap();
        assert!(
            (fit.rssd - small).abs() <= 1e-15 * small,
            "{big:e} {small:e}: rssd {:e}",
            fit.rssd
        );
    }
    // Two secondary pairs of lengths s and √2 s, wanting −90° and 0° about
    // x: the best angle is atan2(−1, 2) (their sines and cosines weighted
    // by |aᵢ||bᵢ|, 1 : 2), at any s, with rssd proportional to s.
    let r = |s: f64| {
        let t = 2f64.sqrt() * s;
        let a = [[1.0, 0.0, 0.0], [0.0, s, 0.0], [0.0, t, 0.0]];
        let b = [[1.0, 0.0, 0.0], [0.0, 0.0, s], [0.0, t, 0.0]];
        align_vectors(&a, &b, Some(&[f64::INFINITY, 1.0, 1.0])).unwrap()
    };
    let want = rotkit::from_axis_angle([1.0, 0.0, 0.0], (-1f64).atan2(2.0)).unwrap();
    let one = r(1.0);
    assert!(one.rotation.angle_to(want) <= 4e-16);
    for s in [1e-100, 1e-200, 1e-300, 1e100, 1e150] {
        let fit = r(s);
        assert!(fit.rotation.angle_to(want) <= 4e-16, "{s:e}");
        assert!(
            (fit.rssd / s - one.rssd).abs() <= 4e-16 * one.rssd,
            "{s:e}: {:e}",
            fit.rssd
        );
    }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

#[test]
fn nothing_to_align_gives_the_identity() {
    // B = 0: zero vectors, or pairs that cancel; SciPy returns the identity.
    for (a, b) in [
        (vec![[0.0; 3], [0.0; 3]], vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
        (
            vec![[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
            vec![[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]],
        ),
    ] {
        let fit = align_vectors(&a, &b, None).unwrap();
        assert_eq!(fit.rotation, Rotation::IDENTITY);
        assert!(!fit.unique);
        assert_eq!(fit.sensitivity, None);
    }
}

#[test]
fn refusals_name_the_argument() {
    let v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let check = |a: &[[f64; 3]], b: &[[f64; 3]], w: Option<&[f64]>, want: Error| {
        assert_eq!(align_vectors(a, b, w).unwrap_err(), want);
    };
    check(&[], &[], None, Error::Empty { param: "a" });
    check(
        &v,
        &v[..1],
        None,
        Error::Length {
            param: "b",
            len: 1,
            expected: 2,
            multiple: false,
        },
    );
    check(
        &v,
        &v,
        Some(&[1.0]),
        Error::Length {
            param: "weights",
            len: 1,
            expected: 2,
            multiple: false,
        },
    );
    check(
        &[[f64::NAN, 0.0, 0.0], v[1]],
        &v,
        None,
        Error::NonFinite { param: "a" },
    );
    check(
        &v,
        &[v[0], [0.0, f64::INFINITY, 0.0]],
        None,
        Error::NonFinite { param: "b" },
    );
    check(
        &v,
        &v,
        Some(&[1.0, -1.0]),
        Error::InvalidWeight { param: "weights" },
    );
    check(
        &v,
        &v,
        Some(&[f64::NAN, 1.0]),
        Error::InvalidWeight { param: "weights" },
    );
    check(
        &v,
        &v,
        Some(&[f64::NEG_INFINITY, 1.0]),
        Error::InvalidWeight { param: "weights" },
    );
    check(&v, &v, Some(&[0.0, 0.0]), Error::ZeroWeights { param: "weights" });
    check(
        &v[..1],
        &v[..1],
        Some(&[0.0]),
        Error::ZeroWeights { param: "weights" },
    );
    check(
        &v,
        &v,
        Some(&[f64::INFINITY; 2]),
        Error::InfiniteWeights { param: "weights" },
    );
    check(&[[0.0; 3]], &v[..1], None, Error::ZeroNorm { param: "a" });
    check(&v[..1], &[[0.0; 3]], None, Error::ZeroNorm { param: "b" });
    check(
        &[v[0], [0.0; 3]],
        &v,
        Some(&[1.0, f64::INFINITY]),
        Error::ZeroNorm { param: "a" },
    );
    check(
        &v,
        &[[0.0; 3], v[1]],
        Some(&[f64::INFINITY, 1.0]),
        Error::ZeroNorm { param: "b" },
    );
    // Only rssd overflows (√(1e300·2e600)): the fit is still the best, the
    // identity here, with rssd +∞; this was refused as an overflow of `a`.
    let fit = align_vectors(
        &[[1e300, 0.0, 0.0], [0.0, 1e300, 0.0]],
        &[[1e300, 0.0, 0.0], [0.0, 5e299, 0.0]],
        Some(&[1e100, 1e100]),
    )
    .unwrap();
    assert_eq!(
        (fit.rotation, fit.rssd, fit.unique),
        (Rotation::IDENTITY, f64::INFINITY, true)
    );
    // Below f64::MAX it is finite and right: √1e300 · (2e154 − 1e154) = 1e304.
    let fit = align_vectors(&[[2e154, 0.0, 0.0]], &[[1e154, 0.0, 0.0]], Some(&[1e300])).unwrap();
    assert!((fit.rssd / 1e304 - 1.0).abs() <= 1e-15, "{:e}", fit.rssd);
    // Extremes that are fine: no NaN, no panic.
    for s in [f64::MAX, 5e-324] {
        let fit = align_vectors(
            &[[s, 0.0, 0.0], [0.0, s, 0.0]],
            &[[0.0, s, 0.0], [s, 0.0, 0.0]],
            None,
        )
        .unwrap();
        assert!(fit.rssd.is_finite());
        assert!(fit.rotation.quat().is_finite());
    }
}
