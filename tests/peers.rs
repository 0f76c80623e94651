//! The README's glam mapping, proven against glam itself: `EulerRot::ZYX` is
//! rotkit's intrinsic "ZYX" and `EulerRot::XYZEx` its extrinsic "xyz", for
//! all 24 conventions. Also measures the accuracy claim made about glam's
//! `to_euler` near gimbal lock (printed with `--nocapture`), which is why
//! rotkit does not use it.
#![cfg(not(target_arch = "wasm32"))]

use glam::{DQuat, EulerRot};
use rotkit::{from_euler, to_euler, EulerSequence, Rotation};

const GLAM: [(EulerRot, &str); 24] = [
    (EulerRot::ZYX, "ZYX"),
    (EulerRot::ZXY, "ZXY"),
    (EulerRot::YXZ, "YXZ"),
    (EulerRot::YZX, "YZX"),
    (EulerRot::XYZ, "XYZ"),
    (EulerRot::XZY, "XZY"),
    (EulerRot::ZYZ, "ZYZ"),
    (EulerRot::ZXZ, "ZXZ"),
    (EulerRot::YXY, "YXY"),
    (EulerRot::YZY, "YZY"),
    (EulerRot::XYX, "XYX"),
    (EulerRot::XZX, "XZX"),
    (EulerRot::ZYXEx, "zyx"),
    (EulerRot::ZXYEx, "zxy"),
    (EulerRot::YXZEx, "yxz"),
    (EulerRot::YZXEx, "yzx"),
    (EulerRot::XYZEx, "xyz"),
    (EulerRot::XZYEx, "xzy"),
    (EulerRot::ZYZEx, "zyz"),
    (EulerRot::ZXZEx, "zxz"),
    (EulerRot::YXYEx, "yxy"),
    (EulerRot::YZYEx, "yzy"),
    (EulerRot::XYXEx, "xyx"),
    (EulerRot::XZXEx, "xzx"),
];

fn rotation(q: DQuat) -> Rotation {
    Rotation::from_quaternion([q.x, q.y, q.z, q.w], false).unwrap()
}

#[test]
fn glam_euler_rot_names_map_to_rotkit_sequences() {
    let angles = [0.3, -1.1, 2.4];
    for (rot, name) in GLAM {
        let seq = EulerSequence::parse("seq", name).unwrap();
        let glam_q = DQuat::from_euler(rot, angles[0], angles[1], angles[2]);
        let ours = from_euler(seq, angles).unwrap();
        assert!(ours.angle_to(rotation(glam_q)) < 1e-15, "{name}");
    }
}

#[test]
fn glam_to_euler_near_gimbal_lock() {
    let zyx = EulerSequence::parse("seq", "ZYX").unwrap();
    // glam's worst outside rotkit's 1e-7 lock band and inside it (where rotkit
    // sets the third angle to 0 and is within 2e-7 rad by design).
    let (mut glam_outside, mut glam_inside, mut ours_worst) = (0.0f64, 0.0f64, 0.0f64);
    for k in 1..=16 {
        for i in 0..200 {
            let (yaw, roll) = (-3.0 + 0.03 * i as f64, 2.9 - 0.029 * i as f64);
            let pitch = std::f64::consts::FRAC_PI_2 - 10f64.powi(-k);
            let r = from_euler(zyx, [yaw, pitch, roll]).unwrap();
            let q = r.quat();
            let (a, b, c) = q.to_euler(EulerRot::ZYX);
            let glam = r.angle_to(rotation(DQuat::from_euler(EulerRot::ZYX, a, b, c)));
            if k <= 7 {
                glam_outside = glam_outside.max(glam);
            } else {
                glam_inside = glam_inside.max(glam);
            }
            let e = to_euler(r, zyx);
            if !e.gimbal_lock {
                ours_worst = ours_worst.max(r.angle_to(from_euler(zyx, e.angles).unwrap()));
            }
        }
    }
    println!(
        "round trip near lock: glam to_euler {glam_outside:.2e} rad at pitch = 90° − 1e-1 … 1e-7 rad, {glam_inside:.2e} rad at 90° − 1e-8 … 1e-16; \
         rotkit {ours_worst:.2e} rad outside its band"
    );
    assert!(ours_worst <= 4e-15);
}
