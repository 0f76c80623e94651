//! `Interpretation::presets` against the preset table: each preset's own
//! printout (its quaternion or matrix built here from elemental rotations,
//! not rotkit's `from_euler`, rounded as a tool prints) is found with that
//! preset listed in the best group and in no other; presets that no
//! interpretation describes (mixed signs, no Euler angles) are never listed;
//! equivalent conventions list the same presets.
#![cfg(not(target_arch = "wasm32"))]
// The documented values are written as the docs print them (0.7071, …).
#![allow(clippy::approx_constant)]

use rotkit::convention_finder::{find_conventions, Expected, FinderOptions, Interpretation, Layout};
use rotkit::presets::{self, AngleUnit, MatrixLayout, Preset, QuaternionOrder};
use rotkit::random::SplitMix64;

mod common;
use common::{elemental_q, qmul};

/// The preset's quaternion `[w, x, y, z]` for the angles it shows.
fn tool_quaternion(p: &Preset, shown: [f64; 3]) -> [f64; 4] {
    let e = p.euler.unwrap();
    let unit = if e.unit == AngleUnit::Degrees {
        std::f64::consts::PI / 180.0
    } else {
        1.0
    };
    let mut a = [0.0; 3];
    for (s, v) in e.shown.iter().zip(shown) {
        a[s.index] = s.sign * v * unit;
    }
    let axes = e.seq.axes();
    let q: Vec<[f64; 4]> = (0..3).map(|i| elemental_q(axes[i], a[i])).collect();
    if e.seq.is_intrinsic() {
        qmul(qmul(q[0], q[1]), q[2])
    } else {
        qmul(qmul(q[2], q[1]), q[0])
    }
}

fn round(x: f64, d: i32) -> f64 {
    (x * 10f64.powi(d)).round() / 10f64.powi(d)
}

fn ids(i: &Interpretation) -> Vec<&'static str> {
    i.presets().map(|p| p.id).collect()
}

/// Presets an interpretation can describe: Euler angles, all signs equal.
fn describable(p: &Preset) -> bool {
    p.euler
        .is_some_and(|e| e.shown.iter().all(|s| s.sign == e.shown[0].sign))
}

#[test]
fn each_preset_is_listed_in_the_best_group_of_its_own_printout_only() {
    let mut rng = SplitMix64::new(7);
    for p in presets::all().iter().filter(|p| describable(p)) {
        let e = p.euler.unwrap();
        let span = if e.unit == AngleUnit::Degrees { 170.0 } else { 3.0 };
        for _ in 0..20 {
            let shown = [0; 3].map(|_| round((rng.next_f64() * 2.0 - 1.0) * span, 3));
            let [w, x, y, z] = tool_quaternion(p, shown);
            let printed = match p.quaternion_order {
                Some(QuaternionOrder::Wxyz) => [w, x, y, z],
                _ => [x, y, z, w],
            }
            .map(|c| round(c, 6));
            let found =
                find_conventions(shown, Expected::Quaternion(printed), FinderOptions::decimals(6)).unwrap();
            let listing: Vec<&Interpretation> = found.iter().filter(|i| ids(i).contains(&p.id)).collect();
            assert!(!listing.is_empty(), "{} {shown:?} {printed:?}", p.id);
            // Every member of the listing group lists it; no other group does.
            let g = listing[0].group;
            assert!(listing.iter().all(|i| i.group == g), "{}", p.id);
            assert!(found
                .iter()
                .filter(|i| i.group == g)
                .all(|i| ids(i).contains(&p.id)));
            // The tool's own convention is the best, or tied with it.
            assert!(listing[0].residual <= found[0].tolerance, "{}", p.id);
            if !found[0].ambiguous {
                assert_eq!(g, 0, "{}", p.id);
            }
        }
    }
}

#[test]
fn presets_no_interpretation_describes_are_never_listed() {
    let mut rng = SplitMix64::new(11);
    for _ in 0..200 {
        let shown = [0; 3].map(|_| (rng.next_f64() * 2.0 - 1.0) * 3.0);
        let q = [0; 4].map(|_| rng.next_f64() - 0.5);
        // With 0 decimals the tolerance is large: many conventions match.
        let loose = FinderOptions::decimals(0);
        for i in find_conventions(shown, Expected::Quaternion(q), loose).unwrap() {
            for id in ids(&i) {
                assert!(!["unreal-engine", "gltf", "scipy"].contains(&id));
            }
        }
    }
}

#[test]
fn equivalent_members_list_the_same_presets() {
    // ROS setRPY(0.1, 0.2, 0.3) printed x, y, z, w to 7 decimals: extrinsic
    // xyz in order, the same as intrinsic ZYX shown reversed.
    let q = [0.0342708, 0.1060205, 0.1435722, 0.9833474];
    let found = find_conventions(
        [0.1, 0.2, 0.3],
        Expected::Quaternion(q),
        FinderOptions::decimals(7),
    )
    .unwrap();
    let g0: Vec<&Interpretation> = found.iter().filter(|i| i.group == 0).collect();
    assert_eq!(g0.len(), 4);
    for i in &g0 {
        assert_eq!(ids(i), ["ros"]);
    }
    assert!(g0
        .iter()
        .any(|i| i.sequence.name() == "ZYX" && i.shown_order == [2, 1, 0]));
    // MATLAB eul2quat([0.3 0.2 0.1]) = [w x y z]: MATLAB, Eigen and the
    // aerospace preset are one convention (intrinsic ZYX in order, wxyz).
    let q = [0.9833474, 0.0342708, 0.1060205, 0.1435722];
    let found = find_conventions(
        [0.3, 0.2, 0.1],
        Expected::Quaternion(q),
        FinderOptions::decimals(7),
    )
    .unwrap();
    assert!(found
        .iter()
        .filter(|i| i.group == 0)
        .all(|i| ids(i) == ["matlab", "eigen", "aerospace"]));
    assert!(found.iter().filter(|i| i.group != 0).all(|i| ids(i).is_empty()));
}

/// How each tool prints a rotation matrix, from its source, written here
/// independently of src/presets.rs: `true` where the 9 numbers, in the
/// order printed, are rotkit's matrix transposed.
const PRINTED_TRANSPOSED: [(&str, bool); 14] = [
    // Matrix3/Matrix4 .elements are "column-major" (threejs.org docs, Matrix4).
    ("three-js", true),
    // Matrix.m for row vectors: Matrix.RotationX(0.3).m is [1, 0, 0, 0, 0, c,
    // s, 0, 0, −s, c, 0, …] (Babylon.js 9.35.0, run in Node).
    ("babylon-js", true),
    // Matrix4x4.ToString prints rows m00 m01 m02 m03 (UnityCsReference,
    // Runtime/Export/Math/Matrix4x4.cs); MultiplyPoint3x4 is m00·x + m01·y + ….
    ("unity", false),
    // FMatrix: GetScaledAxis(X) is row M[0], ToString prints rows
    // (Engine/Source/Runtime/Core/Public/Math/Matrix.h).
    ("unreal-engine", true),
    // Basis::operator String: "[X: " + get_column(0) … (core/math/basis.cpp).
    ("godot", true),
    // mathutils Matrix_repr: rows of MATRIX_ITEM(row, col); M @ v.
    ("blender", false),
    // node.matrix: "stored in column-major order" (glTF 2.0 spec).
    ("gltf", true),
    // tf2::Matrix3x3: m[i] is row i, m * v = (m[i].dot(v)).
    ("ros", false),
    // eul2rotm: "premultiply it with the coordinates to be rotated".
    ("matlab", false),
    // as_matrix() acts on column vectors.
    ("scipy", false),
    // toRotationMatrix() * v; << prints rows.
    ("eigen", false),
    // XMMATRIX rows, v' = v·M (XMVector3Transform).
    ("directx-math", true),
    // angle2dcm: "a right-hand passive rotation" (its doc example below).
    ("aerospace", true),
    // sim.getObjectMatrix: "the x-axis ... is (matrix[0], matrix[4], matrix[8])".
    ("v-rep", false),
];

fn transpose(m: [f64; 9]) -> [f64; 9] {
    [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]
}

/// Row-major, column vectors, from a `[w, x, y, z]` unit quaternion.
fn matrix_of([w, x, y, z]: [f64; 4]) -> [f64; 9] {
    [
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - z * w),
        2.0 * (x * z + y * w),
        2.0 * (x * y + z * w),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - x * w),
        2.0 * (x * z - y * w),
        2.0 * (y * z + x * w),
        1.0 - 2.0 * (x * x + y * y),
    ]
}

#[test]
fn the_table_has_each_tools_printed_matrix_layout() {
    for p in presets::all() {
        match PRINTED_TRANSPOSED.iter().find(|(id, _)| *id == p.id) {
            Some(&(_, transposed)) => {
                let m = p.matrix.unwrap_or_else(|| panic!("{} has no matrix", p.id));
                let want = if transposed {
                    MatrixLayout::Transposed
                } else {
                    MatrixLayout::Matrix
                };
                assert_eq!(m.layout, want, "{}", p.id);
                assert!(!m.call.is_empty());
            }
            None => assert!(p.id == "adams" && p.matrix.is_none(), "{}", p.id),
        }
    }
}

/// Each tool's printed matrix (built here from elemental rotations, laid
/// out as the tool prints it) lists the tool in the best group; the other
/// layout does not list it.
#[test]
fn each_preset_is_listed_for_its_own_printed_matrix_only() {
    let mut rng = SplitMix64::new(13);
    for p in presets::all().iter().filter(|p| describable(p)) {
        // ADAMS prints no matrix that was checked: it matches either layout.
        let Some(&(_, transposed)) = PRINTED_TRANSPOSED.iter().find(|(id, _)| *id == p.id) else {
            continue;
        };
        let e = p.euler.unwrap();
        let span = if e.unit == AngleUnit::Degrees { 170.0 } else { 3.0 };
        for _ in 0..20 {
            let shown = [0; 3].map(|_| round((rng.next_f64() * 2.0 - 1.0) * span, 3));
            let m = matrix_of(tool_quaternion(p, shown));
            let (printed, other) = if transposed {
                (transpose(m), m)
            } else {
                (m, transpose(m))
            };
            let decimals = FinderOptions::decimals(6);
            let found =
                find_conventions(shown, Expected::Matrix(printed.map(|c| round(c, 6))), decimals).unwrap();
            let listing: Vec<&Interpretation> = found.iter().filter(|i| ids(i).contains(&p.id)).collect();
            assert!(!listing.is_empty(), "{} {shown:?}", p.id);
            assert!(listing[0].residual <= found[0].tolerance, "{}", p.id);
            if !found[0].ambiguous {
                assert_eq!(listing[0].group, 0, "{}", p.id);
            }
            let wrong =
                find_conventions(shown, Expected::Matrix(other.map(|c| round(c, 6))), decimals).unwrap();
            // A rotation equal to its own transpose (a half turn) reads the same both ways.
            if transposed_is_distinct(m) {
                let g = wrong.iter().filter(|i| i.residual <= wrong[0].tolerance);
                assert!(
                    g.clone().all(|i| !ids(i).contains(&p.id)) || wrong[0].ambiguous,
                    "{} {shown:?}: listed for the other layout",
                    p.id
                );
            }
        }
    }
}

fn transposed_is_distinct(m: [f64; 9]) -> bool {
    (0..9).map(|k| (m[k] - transpose(m)[k]).abs()).fold(0.0, f64::max) > 1e-3
}

#[test]
fn real_printouts_list_their_tools() {
    let listed = |angles: [f64; 3], m: [f64; 9], d: u32| -> Vec<Vec<&'static str>> {
        let found = find_conventions(angles, Expected::Matrix(m), FinderOptions::decimals(d)).unwrap();
        let mut groups: Vec<Vec<&'static str>> = Vec::new();
        for i in &found {
            if groups.len() <= i.group {
                groups.push(ids(i));
            }
        }
        groups
    };
    // DirectXMath: XMMatrixRotationRollPitchYaw(0.3, 0.5, 0.2), its rows r[0..2]
    // (rotkit's port, checked against the seed article's printout), 4 decimals.
    let xm = rotkit::directx::matrix_rotation_roll_pitch_yaw(0.3, 0.5, 0.2).unwrap();
    let rows = [0, 1, 2, 4, 5, 6, 8, 9, 10].map(|i| round(xm[i], 4));
    assert_eq!(
        listed([0.3, 0.5, 0.2], rows, 4)[0],
        ["babylon-js", "godot", "directx-math"]
    );
    // Babylon.js 9.35.0: Matrix.RotationYawPitchRoll(0.5, 0.3, 0.2).m, what
    // mesh.rotation = (0.3, 0.5, 0.2) makes (a Float32Array, printed in Node).
    let m = [
        0.8882368206977844,
        0.1897960603237152,
        -0.4183453619480133,
        -0.035492971539497375,
        0.936293363571167,
        0.3494209349155426,
        0.4580127000808716,
        -0.29552021622657776,
        0.8383866548538208,
    ];
    assert_eq!(
        listed([0.3, 0.5, 0.2], m, 7)[0],
        ["babylon-js", "godot", "directx-math"]
    );
    // The same rotation as a column-vector tool prints it, row by row: no
    // radian YXZ tool prints that (Unity's YXZ is degrees).
    assert!(listed([0.3, 0.5, 0.2], transpose(m), 7)[0].is_empty());
    // MATLAB Aerospace Toolbox: angle2dcm(0.7854, 0.1, 0) = [0.7036 0.7036
    // -0.0998; -0.7071 0.7071 0; 0.0706 0.0706 0.9950]
    // (https://www.mathworks.com/help/aerotbx/ug/angle2dcm.html).
    let dcm = [
        0.7036, 0.7036, -0.0998, -0.7071, 0.7071, 0.0, 0.0706, 0.0706, 0.9950,
    ];
    let groups = listed([0.7854, 0.1, 0.0], dcm, 4);
    assert!(groups.iter().any(|g| g.contains(&"aerospace")), "{groups:?}");
    assert!(groups.iter().all(|g| !g.contains(&"matlab")), "{groups:?}");
    // MATLAB: eul2rotm([0 pi/2 0]) = [0 0 1; 0 1 0; -1 0 0]
    // (https://www.mathworks.com/help/robotics/ref/eul2rotm.html).
    let groups = listed(
        [0.0, std::f64::consts::FRAC_PI_2, 0.0],
        [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0],
        4,
    );
    assert!(groups.iter().any(|g| g.contains(&"matlab")), "{groups:?}");
    assert!(groups.iter().all(|g| !g.contains(&"aerospace")), "{groups:?}");
}

#[test]
fn a_field_that_differs_loses_the_preset() {
    let q = [0.2704, 0.3474, -0.0209, 0.8976];
    let found = find_conventions(
        [30.0, 45.0, 10.0],
        Expected::Quaternion(q),
        FinderOptions::decimals(4),
    )
    .unwrap();
    let unity = found.iter().find(|i| ids(i).contains(&"unity")).unwrap();
    assert!(unity.degrees && unity.group == 0 && !found[0].ambiguous);
    for changed in [
        Interpretation {
            degrees: false,
            ..*unity
        },
        Interpretation {
            layout: Layout::Wxyz,
            ..*unity
        },
        Interpretation {
            passive: !unity.passive,
            ..*unity
        },
        Interpretation {
            angles_negated: !unity.angles_negated,
            ..*unity
        },
        Interpretation {
            shown_order: [unity.shown_order[1], unity.shown_order[0], unity.shown_order[2]],
            ..*unity
        },
    ] {
        assert!(!ids(&changed).contains(&"unity"), "{changed:?}");
    }
}

#[test]
fn a_found_convention_in_degrees_gives_the_presets_exact_rotation() {
    // Unity's Quaternion.Euler(90, 90, 0): its matrix is all 0s and ±1s, which
    // the preset's exact degrees give; the finder's rotation for the same
    // convention went through shown · π/180 and put 2.2e-16 where the zeros are.
    let unity = presets::find("unity").unwrap();
    let shown = [90.0, 90.0, 0.0];
    let r = unity.rotation_from_shown_angles(shown).unwrap();
    let found = find_conventions(
        shown,
        Expected::Quaternion(r.to_quaternion(false)),
        FinderOptions::default(),
    )
    .unwrap();
    let unity_match = found
        .iter()
        .find(|i| i.presets().any(|p| p.id == "unity"))
        .expect("Unity is found");
    assert_eq!(
        unity_match.rotation(shown).unwrap().to_quaternion(false),
        r.to_quaternion(false)
    );
    assert!(rotkit::to_matrix(unity_match.rotation(shown).unwrap())
        .iter()
        .all(|&x| x == 0.0 || x.abs() == 1.0));
}
