//! `look_at` against an independent reference: the orthonormal basis by
//! Gram–Schmidt, `û = normalize(up − (up·f̂) f̂)`, `ŝ = f̂ × û`, in
//! double-double arithmetic (about 106 bits: near-parallel `up` cancels
//! `log2(1/φ)` of them and still leaves far more than an f64 holds), mapped
//! from the body axes by the matrix product `T Bᵀ` and turned into a
//! quaternion by Shepperd's method, in double-double too. Errors are the
//! rotation angle to rotkit's result (atan2-based `angle_to`). Then the
//! documented examples of three.js, glTF, ROS and Unity, derived by hand,
//! and the properties of `rotate_towards`.
#![cfg(not(target_arch = "wasm32"))]

use rotkit::look::{look_at, rotate_towards, LookAxes, SignedAxis};
use rotkit::{from_axis_angle, from_unit_vectors, Error, Rotation};

mod common;
use common::{cross, dd_cross, dd_dot, dd_unit, near_one, Dd, Rng};

const ZERO: Dd = Dd(0.0, 0.0);
const ONE: Dd = Dd(1.0, 0.0);

/// The reference rotation (see the module comment).
fn reference(forward: [f64; 3], up: [f64; 3], axes: LookAxes) -> Rotation {
    let f = dd_unit(near_one(forward));
    let u = near_one(up);
    let along = dd_dot(u, f);
    let u = dd_unit([0, 1, 2].map(|i| u[i].sub(along.mul(f[i]))));
    let s = dd_cross(f, u);
    // Body frame B = [a_f, a_u, a_f × a_u] (columns), target T = [f, u, s]:
    // R = T Bᵀ.
    let bf = axes.forward().vector().map(|c| Dd(c, 0.0));
    let bu = axes.up().vector().map(|c| Dd(c, 0.0));
    let bs = dd_cross(bf, bu);
    let r = |i: usize, j: usize| f[i].mul(bf[j]).add(u[i].mul(bu[j])).add(s[i].mul(bs[j]));
    // Shepperd: the largest of 4w², 4x², 4y², 4z².
    let (r11, r22, r33) = (r(0, 0), r(1, 1), r(2, 2));
    let four = [
        ONE.add(r11).add(r22).add(r33),
        ONE.add(r11).sub(r22).sub(r33),
        ONE.sub(r11).add(r22).sub(r33),
        ONE.sub(r11).sub(r22).add(r33),
    ];
    let big = (0..4).fold(0, |b, i| if four[i].0 > four[b].0 { i } else { b });
    // 4·q_big·q as [x, y, z, w].
    let col = match big {
        0 => [
            r(2, 1).sub(r(1, 2)),
            r(0, 2).sub(r(2, 0)),
            r(1, 0).sub(r(0, 1)),
            four[0],
        ],
        1 => [
            four[1],
            r(0, 1).add(r(1, 0)),
            r(0, 2).add(r(2, 0)),
            r(2, 1).sub(r(1, 2)),
        ],
        2 => [
            r(0, 1).add(r(1, 0)),
            four[2],
            r(1, 2).add(r(2, 1)),
            r(0, 2).sub(r(2, 0)),
        ],
        _ => [
            r(0, 2).add(r(2, 0)),
            r(1, 2).add(r(2, 1)),
            four[3],
            r(1, 0).sub(r(0, 1)),
        ],
    };
    let n = col.iter().fold(ZERO, |a, c| a.add(c.mul(*c))).sqrt();
    Rotation::from_quaternion(col.map(|c| c.div(n).0), false).unwrap()
}

/// Every pair of perpendicular signed axes: 24 body frames.
fn all_axes() -> Vec<LookAxes> {
    use SignedAxis::*;
    let axes = [PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ];
    let mut out = Vec::new();
    for f in axes {
        for u in axes {
            if let Ok(a) = LookAxes::new(f, u) {
                out.push(a);
            }
        }
    }
    out
}

fn worst(cases: &[([f64; 3], [f64; 3])], axes: LookAxes) -> f64 {
    cases
        .iter()
        .map(|&(f, u)| look_at(f, u, axes).unwrap().angle_to(reference(f, u, axes)))
        .fold(0.0, f64::max)
}

#[test]
fn random_directions_every_body_frame_within_1e_15_rad() {
    let mut r = Rng(11);
    let cases: Vec<_> = (0..3000).map(|_| (r.vector(), r.vector())).collect();
    let frames = all_axes();
    assert_eq!(frames.len(), 24);
    let mut all = 0.0f64;
    for axes in frames {
        let e = worst(&cases, axes);
        all = all.max(e);
        // src/look.rs quotes the worst (5.4e-16); this holds it to that.
        assert!(e <= 6e-16, "{axes:?}: worst {e:e}");
    }
    eprintln!("look_at, 3000 random pairs × 24 body frames: worst {all:.1e} rad");
}

/// An `up` whose cross product with `forward` is subnormal: that product
/// had lost its digits, so the side axis was not perpendicular to forward
/// and `look_at` refused its own matrix (`NotRotation` naming `m`) or
/// projected it 2.1e-5 rad off forward. Here up − (up·f̂) f̂ points along +z,
/// so the body's up goes to +z and its forward to f̂.
#[test]
fn up_off_forward_by_a_subnormal_amount() {
    let f: [f64; 3] = [0.7055094499182382, 0.5992164098617254, 0.0];
    let n = (f[0] * f[0] + f[1] * f[1]).sqrt();
    for t in [5e-324, 1e-323, 2e-323, 1e-320, 2.37e-318, 1e-310, 1e-300] {
        for axes in [LookAxes::OBJECT, LookAxes::CAMERA, LookAxes::ROS] {
            let r = look_at(f, [f[0], f[1], t], axes).unwrap_or_else(|e| panic!("t = {t:e}: {e}"));
            let fwd = r.apply(axes.forward().vector()).unwrap();
            let up = r.apply(axes.up().vector()).unwrap();
            let off = (0..3).map(|i| (fwd[i] - f[i] / n).abs()).fold(0.0, f64::max);
            assert!(off <= 4e-16, "t = {t:e}, {axes:?}: forward off by {off:e}");
            assert!(
                up[0].abs() <= 4e-16 && up[1].abs() <= 4e-16 && (up[2] - 1.0).abs() <= 4e-16,
                "t = {t:e}, {axes:?}: up {up:?}"
            );
        }
    }
}

/// `up` off ±forward by 1e-300 to 1e-580 of their largest components:
/// scaling each vector so that its largest component is in [1, 2) made that
/// part subnormal or zero, so the roll was lost (identity for the first
/// case, π/2 off) or rounded (6.1e-5 rad off for the fourth), though the
/// f64 cross product is not zero. References: mpmath at 1500 digits
/// (scripts/fixtures/look_wide.py).
#[test]
fn up_off_forward_beyond_the_exponent_range() {
    #[rustfmt::skip]
    let cases = [
    ([0.0, 0.0, 1e300], [1e-300, 0.0, 1e300], LookAxes::OBJECT, [0.0, 0.0, -H, H]),
    ([1e300, 0.0, 0.0], [-1e300, 1e-300, 0.0], LookAxes::ROS, [-H, 0.0, 0.0, H]),
    ([1e300, 0.0, 0.0], [1e300, 1e-300, 0.0], LookAxes::ROS, [-H, 0.0, 0.0, H]),
    ([0.0, 0.0, 1.0], [1e-300, 1.2345678901234568e-300, 1e20], LookAxes::OBJECT, [0.0, 0.0, -0.33386833055100745, 0.9426197207013458]),
    ([-2.4590463886371126e282, -1.2407342932636337e282, 0.0], [-2.4590463886371126e282, -1.2407342932636337e282, -2.2096906403484684e-254], LookAxes::CAMERA, [-0.6021766592616125, 0.3706524936386155, -0.3706524936386155, 0.6021766592616125]),
    ([-5.838399627859742e276, 0.0, -1.850363988437529e277], [-5.838399627859742e276, -9.979605596856435e-254, -1.850363988437529e277], LookAxes::OBJECT, [0.9883457114872515, 0.0, -0.15222599838647372, 0.0]),
    ([0.0, 2.167430902973367e264, -2.7415263049376507e264], [-4.864132359618099e-258, 2.167430902973367e264, -2.7415263049376507e264], LookAxes::ROS, [-0.6679175891213146, -0.23213378500849616, 0.6679175891213146, 0.23213378500849616]),
    ([-6.224612477073354e276, 0.0, 6.776378217019112e276], [-6.224612477073354e276, 2.6170843213006356e-254, 6.776378217019112e276], LookAxes::CAMERA, [0.0, 0.9317868990201518, 0.0, 0.36300575038752425]),
    ([8.24019489257343e295, 0.0, -1.0224311290976104e295], [-8.24019489257343e295, 1.2405764013679099e-269, 1.0224311290976104e295], LookAxes::ROS, [-0.7057602317539697, 0.043617602806470215, 0.043617602806470215, 0.7057602317539697]),
    ([-2.7007426249709744e270, -8.656081068140877e271, 0.0], [-2.7007426249709744e270, -8.656081068140877e271, 1.833370560669527e-281], LookAxes::OBJECT, [0.7070207950868289, -0.011027026561511659, -0.011027026561511659, 0.7070207950868289]),
    ([0.0, 1.09330918857367e298, -1.9758549312714454e297], [2.1014864696086825e-255, 3.2799275657210097e298, -5.927564793814336e297], LookAxes::CAMERA, [0.0, 0.6411545999589828, -0.767411740170449, 0.0]),
    ([-2.708382002065053e263, -2.552418184503084e263, 0.0], [-2.708382002065053e263, -2.552418184503084e263, -6.055936483194238e-286], LookAxes::CAMERA, [-0.6491999453451734, 0.28024887326057846, -0.28024887326057846, 0.6491999453451734]),
    ];
    for (f, u, axes, q) in cases {
        let r = look_at(f, u, axes).unwrap();
        let e = r.angle_to(Rotation::from_quaternion(q, false).unwrap());
        assert!(
            e <= 4e-16,
            "{f:?} {u:?} {axes:?}: {:?}, {e:e} rad off",
            r.to_quaternion(false)
        );
    }
}

#[test]
fn up_near_parallel_and_antiparallel_within_1e_15_rad() {
    let mut r = Rng(12);
    let mut all = 0.0f64;
    for phi in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14] {
        let mut cases = Vec::new();
        for _ in 0..1000 {
            let a = r.vector();
            // k ⟂ a with |k| ≈ |a|: up is about φ rad from ±forward.
            let k = cross(a, r.vector());
            let kn = (k.iter().map(|c| c * c).sum::<f64>() / a.iter().map(|c| c * c).sum::<f64>()).sqrt();
            let s = [r.signed() * 3.0 + 4.0, r.signed() * 3.0 + 4.0];
            let near = |sign: f64| [0, 1, 2].map(|i| s[0] * (sign * a[i] + phi / kn * k[i]));
            cases.push((a.map(|c| c * s[1]), near(1.0)));
            cases.push((a.map(|c| c * s[1]), near(-1.0)));
        }
        for axes in [LookAxes::OBJECT, LookAxes::CAMERA, LookAxes::ROS] {
            let e = worst(&cases, axes);
            all = all.max(e);
            eprintln!("look_at, 2000 pairs, up {phi:.0e} rad from ±forward, {axes:?}: worst {e:.1e} rad");
            assert!(e <= 6e-16, "φ = {phi:e}, {axes:?}: worst {e:e}");
        }
    }
    eprintln!("look_at near-parallel up: worst {all:.1e} rad");
}

#[test]
fn huge_tiny_and_subnormal_lengths() {
    let mut r = Rng(13);
    for (sf, su) in [
        (1e300, 1e-300),
        (1e-310, 1e308),
        (5e-324, 1.0),
        (f64::MAX, f64::MAX),
    ] {
        let cases: Vec<_> = (0..300)
            .map(|_| (r.vector().map(|c| c * sf), r.vector().map(|c| c * su)))
            .collect();
        // 5e-324 · c is 0 or ±5e-324: some forward vectors are zero or axes.
        let cases: Vec<_> = cases
            .into_iter()
            .filter(|(f, _)| f.iter().filter(|c| **c != 0.0).count() >= 2)
            .collect();
        let e = worst(&cases, LookAxes::CAMERA);
        assert!(e <= 2e-15, "{sf:e}, {su:e}: worst {e:e}");
    }
}

/// √½.
const H: f64 = std::f64::consts::FRAC_1_SQRT_2;

fn assert_quat(r: Rotation, q: [f64; 4], what: &str) {
    let got = r.to_quaternion(false);
    assert!(
        got.iter().zip(q).all(|(a, b)| (a - b).abs() <= 2.3e-16),
        "{what}: {got:?}, expected {q:?}"
    );
}

#[test]
fn three_js_object_and_camera_look_at() {
    // three.js Object3D.lookAt on a mesh at the origin, target (1, 0, 0),
    // up (0, 1, 0), is Matrix4.lookAt(target, position, up):
    // z = normalize(target − position) = (1, 0, 0); x = normalize(up × z)
    // = (0, 0, −1); y = z × x = (0, 1, 0). Columns x, y, z: the quarter turn
    // about +y (R_y(90°) takes z to x and x to −z), q = [0, √½, 0, √½].
    let r = look_at([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], LookAxes::OBJECT).unwrap();
    assert_quat(r, [0.0, H, 0.0, H], "three.js mesh.lookAt(1, 0, 0)");
    // The same for a camera is Matrix4.lookAt(position, target, up):
    // z = position − target = (−1, 0, 0), x = up × z = (0, 0, 1), y = (0, 1, 0):
    // R_y(−90°), q = [0, −√½, 0, √½] (canonical, w > 0).
    let r = look_at([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], LookAxes::CAMERA).unwrap();
    assert_quat(r, [0.0, -H, 0.0, H], "three.js camera.lookAt(1, 0, 0)");
    // A camera looking at (0, 0, −1), three.js's default: the identity.
    let r = look_at([0.0, 0.0, -3.0], [0.0, 1.0, 0.0], LookAxes::CAMERA).unwrap();
    assert_quat(r, [0.0, 0.0, 0.0, 1.0], "three.js camera.lookAt(0, 0, −1)");
    // A mesh looking at (0, 0, −1): z = (0, 0, −1), x = up × z = (−1, 0, 0),
    // y = (0, 1, 0): the half turn about y.
    let r = look_at([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], LookAxes::OBJECT).unwrap();
    assert_quat(r, [0.0, 1.0, 0.0, 0.0], "three.js mesh.lookAt(0, 0, −1)");
    // A camera at the origin looking at (1, 1, 0), by three.js's formulas:
    // z = eye − target = (−√½, −√½, 0), x = normalize(up × z) = (0, 0, 1),
    // y = z × x = (−√½, √½, 0): R takes e_x, e_y, e_z to x, y, z.
    let r = look_at([1.0, 1.0, 0.0], [0.0, 1.0, 0.0], LookAxes::CAMERA).unwrap();
    let cols = [[0.0, 0.0, 1.0], [-H, H, 0.0], [-H, -H, 0.0]];
    for (e, col) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        .iter()
        .zip(cols)
    {
        let v = r.apply(*e).unwrap();
        assert!(
            v.iter().zip(col).all(|(a, b)| (a - b).abs() <= 3e-16),
            "{v:?} vs {col:?}"
        );
    }
}

#[test]
fn ros_rep_103_look_at() {
    // REP 103: x forward, y left, z up. Looking left, (0, 1, 0), with z up
    // is a yaw of +90° about z: q = [0, 0, √½, √½].
    let r = look_at([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], LookAxes::ROS).unwrap();
    assert_quat(r, [0.0, 0.0, H, H], "ROS yaw 90°");
    // Looking forward and 45° down, (1, 0, −1): a pitch of +45° about y
    // (R_y(45°) x = (cos 45°, 0, −sin 45°)): q = [0, sin 22.5°, 0, cos 22.5°].
    let r = look_at([1.0, 0.0, -1.0], [0.0, 0.0, 1.0], LookAxes::ROS).unwrap();
    let a = std::f64::consts::PI / 8.0;
    assert_quat(r, [0.0, a.sin(), 0.0, a.cos()], "ROS pitch 45° down");
}

#[test]
fn unity_look_rotation() {
    // Unity documents LookRotation(forward, upwards) as the rotation whose
    // z axis is forward and y axis the upwards direction made perpendicular
    // (x = Cross(upwards, forward), Unity's Cross has the usual component
    // formula): LookRotation(Vector3.right) = (0, 0.7071, 0, 0.7071),
    // eulerAngles (0, 90, 0): the numbers Unity prints.
    let r = look_at([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], LookAxes::UNITY).unwrap();
    assert_quat(r, [0.0, H, 0.0, H], "Unity LookRotation(right)");
    // LookRotation(Vector3.up, Vector3.forward): z = (0, 1, 0), x = (0, 0, 1) ×
    // (0, 1, 0) = (−1, 0, 0), y = z × x = (0, 0, 1). R = [[−1, 0, 0], [0, 0, 1],
    // [0, 1, 0]]: trace −1, a half turn; 4y² = 4z² = 2, so q = [0, √½, √½, 0].
    let r = look_at([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], LookAxes::UNITY).unwrap();
    assert_quat(r, [0.0, H, H, 0.0], "Unity LookRotation(up, forward)");
    assert_eq!(LookAxes::UNITY, LookAxes::OBJECT);
}

#[test]
fn parallel_up_falls_back_to_the_smallest_rotation() {
    // Looking straight up with +Y up: the smallest rotation taking +Z to +Y,
    // the quarter turn about −x.
    let r = look_at([0.0, 5.0, 0.0], [0.0, 1.0, 0.0], LookAxes::OBJECT).unwrap();
    assert_quat(r, [-H, 0.0, 0.0, H], "mesh looking straight up");
    // A camera looking straight down: −Z to −Y, also about −x.
    let r = look_at([0.0, -2.0, 0.0], [0.0, 1.0, 0.0], LookAxes::CAMERA).unwrap();
    assert_quat(r, [-H, 0.0, 0.0, H], "camera looking straight down");
    // Antiparallel: from_unit_vectors' documented half turn (z → −z about y).
    let r = look_at([0.0, 0.0, -1.0], [0.0, 0.0, 7.0], LookAxes::OBJECT).unwrap();
    assert_eq!(r.to_quaternion(false), [0.0, 1.0, 0.0, 0.0]);
    // Any direction, up along it: forward lands exactly, nothing is NaN.
    let mut rng = Rng(14);
    for _ in 0..1000 {
        let f = rng.vector();
        for k in [2.0, -0.5] {
            let up = f.map(|c| c * k);
            for axes in all_axes() {
                let r = look_at(f, up, axes).unwrap();
                let q = r.to_quaternion(false);
                assert!(q.iter().all(|c| c.is_finite()));
                let expected = from_unit_vectors(axes.forward().vector(), f).unwrap();
                assert_eq!(r, expected);
                let n = f.iter().map(|c| c * c).sum::<f64>().sqrt();
                let v = r.apply(axes.forward().vector()).unwrap();
                assert!((0..3).all(|i| (v[i] - f[i] / n).abs() <= 1e-15));
            }
        }
    }
}

#[test]
fn refusals() {
    // Two axes along one line make no LookAxes (its fields are private, so
    // look_at never sees such a pair).
    assert_eq!(
        LookAxes::new(SignedAxis::MinusY, SignedAxis::PlusY),
        Err(Error::AxesNotPerpendicular { param: "axes" })
    );
    assert_eq!(
        look_at([0.0; 3], [0.0, 1.0, 0.0], LookAxes::OBJECT),
        Err(Error::ZeroNorm { param: "forward" })
    );
    assert_eq!(
        look_at([1.0, 0.0, 0.0], [0.0, -0.0, 0.0], LookAxes::OBJECT),
        Err(Error::ZeroNorm { param: "up" })
    );
    assert_eq!(
        look_at([1.0, f64::NAN, 0.0], [0.0, 1.0, 0.0], LookAxes::OBJECT),
        Err(Error::NonFinite { param: "forward" })
    );
    assert_eq!(
        look_at([1.0, 0.0, 0.0], [f64::NEG_INFINITY, 1.0, 0.0], LookAxes::OBJECT),
        Err(Error::NonFinite { param: "up" })
    );
    let r = Rotation::IDENTITY;
    for m in [-1e-300, -1.0, f64::NAN, f64::NEG_INFINITY] {
        let e = rotate_towards(r, r, m).unwrap_err();
        assert_eq!(e, Error::NotNonNegative { param: "maxAngle" });
        assert!(e.to_string().starts_with("maxAngle: "));
    }
}

#[test]
fn rotate_towards_moves_min_of_max_angle_and_distance_on_the_geodesic() {
    let mut rng = Rng(15);
    let (mut moved_err, mut geodesic_err) = (0.0f64, 0.0f64);
    for i in 0..20000 {
        let from = rng.rotation_from_cube();
        // Some targets nearby (down to 1e-12 rad), most anywhere.
        let to = if i % 4 == 0 {
            let small = 10f64.powi(-(i % 13));
            from.multiply(from_axis_angle(rng.vector(), small).unwrap())
        } else {
            rng.rotation_from_cube()
        };
        let angle = from.angle_to(to);
        // 0 … 1.5 × the distance, and sometimes 0.
        let max = if i % 7 == 0 {
            0.0
        } else {
            angle * (rng.signed() * 0.75 + 0.75)
        };
        let r = rotate_towards(from, to, max).unwrap();
        if max >= angle {
            assert_eq!(
                r.to_quaternion(false).map(f64::to_bits),
                to.to_quaternion(false).map(f64::to_bits)
            );
            continue;
        }
        let moved = from.angle_to(r);
        moved_err = moved_err.max((moved - max).abs());
        // On the geodesic: the two legs add up to the whole.
        geodesic_err = geodesic_err.max((moved + r.angle_to(to) - angle).abs());
    }
    eprintln!(
        "rotate_towards: |moved − max_angle| ≤ {moved_err:.1e}, off the geodesic ≤ {geodesic_err:.1e} rad"
    );
    assert!(moved_err <= 1e-15, "{moved_err:e}");
    assert!(geodesic_err <= 2e-15, "{geodesic_err:e}");
}

#[test]
fn rotate_towards_closed_forms_and_arrival() {
    // About one axis: from R_z(0.2) towards R_z(1.4) by 0.5 is R_z(0.7);
    // towards R_z(−2.9) (the short way round is through ±π) by 0.5 is
    // R_z(0.2 − 0.5) = R_z(−0.3).
    let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    let r = rotate_towards(z(0.2), z(1.4), 0.5).unwrap();
    assert!(r.angle_to(z(0.7)) <= 2e-16, "{}", r.angle_to(z(0.7)));
    let r = rotate_towards(z(0.2), z(2.9), 0.5).unwrap();
    assert!(r.angle_to(z(0.7)) <= 2e-16);
    let r = rotate_towards(z(-0.2), z(3.0), 0.5).unwrap();
    // −0.2 to 3.0 is 3.2 > π one way, 2π − 3.2 = 3.08 the other (down through −π).
    assert!(r.angle_to(z(-0.7)) <= 2e-16, "{}", r.angle_to(z(-0.7)));
    // Arrival, bit for bit, also for +∞ and for max_angle 0 at the target.
    let to = z(1.4);
    assert_eq!(rotate_towards(z(0.2), to, 1.2000001).unwrap(), to);
    assert_eq!(rotate_towards(z(0.2), to, f64::INFINITY).unwrap(), to);
    assert_eq!(rotate_towards(to, to, 0.0).unwrap(), to);
    // max_angle 0 elsewhere stays at from.
    assert!(rotate_towards(z(0.2), to, 0.0).unwrap().angle_to(z(0.2)) <= 1e-16);
    // Repeated steps arrive in ceil(1.2 / 0.25) = 5 steps, exactly.
    let (mut r, mut n) = (z(0.2), 0);
    while r != to {
        r = rotate_towards(r, to, 0.25).unwrap();
        n += 1;
        assert!(n <= 5);
    }
    assert_eq!(n, 5);
}

#[test]
fn the_reference_resolves_what_the_textbook_basis_loses() {
    // The textbook basis in f64, û = normalize(up − (up·f̂) f̂), is off by
    // about ε/φ with up φ rad from forward: the reference must see that,
    // or it could not vouch for rotkit there.
    let textbook = |f: [f64; 3], up: [f64; 3]| {
        let n = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        let f = f.map(|c| c / n);
        let d = up[0] * f[0] + up[1] * f[1] + up[2] * f[2];
        let u = [0, 1, 2].map(|i| up[i] - d * f[i]);
        let m = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        let u = u.map(|c| c / m);
        // OBJECT: R e_x = û × f̂, R e_y = û, R e_z = f̂.
        let x = cross(u, f);
        rotkit::from_matrix([x[0], u[0], f[0], x[1], u[1], f[1], x[2], u[2], f[2]], true).unwrap()
    };
    let mut rng = Rng(16);
    let mut worst_textbook = 0.0f64;
    for _ in 0..200 {
        let a = rng.vector();
        let k = cross(a, rng.vector());
        let up = [0, 1, 2].map(|i| a[i] + 1e-10 * k[i]);
        let reference = reference(a, up, LookAxes::OBJECT);
        let r = textbook(a, up);
        worst_textbook = worst_textbook.max(r.angle_to(reference));
        assert!(look_at(a, up, LookAxes::OBJECT).unwrap().angle_to(reference) <= 1e-15);
    }
    eprintln!(
        "textbook Gram–Schmidt, up 1e-10 rad from forward: worst {worst_textbook:.1e} rad from the reference"
    );
    assert!(worst_textbook > 1e-9, "{worst_textbook:e}");
}

#[test]
fn hostile_inputs_never_panic_or_give_nan() {
    let values = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        1e-300,
        -5e-324,
        1e300,
        -f64::MAX,
        f64::MAX,
        f64::MIN_POSITIVE,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.5,
    ];
    let frames = all_axes();
    let mut n = 0;
    for (i, &a) in values.iter().enumerate() {
        for &b in &values {
            for &c in &values[i % 3..] {
                let f = [a, b, c];
                let u = [c, a, b];
                let axes = frames[n % frames.len()];
                n += 1;
                if let Ok(r) = look_at(f, u, axes) {
                    assert!(
                        r.to_quaternion(false).iter().all(|x| x.is_finite()),
                        "{f:?} {u:?}"
                    );
                }
                if let Ok(r) = rotkit::from_mrp(f) {
                    assert!(r.to_quaternion(false).iter().all(|x| x.is_finite()), "{f:?}");
                    for t in [a, b, c] {
                        if let Ok(p) = r.pow(t) {
                            assert!(p.to_quaternion(false).iter().all(|x| x.is_finite()));
                        }
                        if let Ok(s) = rotate_towards(r, Rotation::IDENTITY, t) {
                            assert!(s.to_quaternion(false).iter().all(|x| x.is_finite()));
                        }
                    }
                }
            }
        }
    }
    assert!(n > 1000);
}

#[test]
fn rotate_towards_a_half_turn_away() {
    // 180° apart both ways are geodesics; either way the step is max_angle
    // long and leaves π − max_angle to go.
    let mut rng = Rng(17);
    for _ in 0..1000 {
        let from = rng.rotation_from_cube();
        let axis = rng.vector();
        let to = from.multiply(from_axis_angle(axis, std::f64::consts::PI).unwrap());
        let max = (rng.signed() + 1.0) * 1.5;
        let r = rotate_towards(from, to, max).unwrap();
        let moved = from.angle_to(r);
        assert!((moved - max).abs() <= 1e-15, "{moved} vs {max}");
        assert!((r.angle_to(to) - (from.angle_to(to) - max)).abs() <= 2e-15);
    }
}
