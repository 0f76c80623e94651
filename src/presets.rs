//! The rotation conventions of real tools, as data: one table ([`all`]) of
//! [`Preset`]s, each with the tool's handedness, world axes, quaternion
//! component order, Euler convention (sequence, the order the tool shows
//! the angles in, their signs and unit), how it prints a rotation matrix
//! and the documentation it was read from.
//!
//! ## What a preset's numbers mean
//! Every tool here computes its quaternions and matrices with the standard
//! formulas (`q v q*`, `Rx(θ)` taking y towards z, …) on the numbers of its
//! own axes. [`Preset::rotation_from_shown_angles`] returns the rotkit
//! [`Rotation`] with **the same numbers, in the tool's own axes**; that is
//! what the tool stores and what [`Preset::write_quaternion`] gives back.
//! For a left-handed tool (Unity, Unreal Engine, Babylon.js, DirectXMath)
//! these numbers turn by the *left-hand* rule when drawn in the tool's
//! world: Unity's `Quaternion.Euler(0, 90, 0)` is `[0, 0.7071, 0, 0.7071]`,
//! rotkit's +90° about y, which in Unity's left-handed axes turns forward
//! (+z) to the right (+x), clockwise seen from above. To compare it with a
//! right-handed tool, move it with [`crate::frame::change_frame`] from the
//! preset's [`Preset::world`] to the other's: across handedness that flips
//! the sense, exactly.
//!
//! ## World frames
//! Written in [`crate::frame`]'s letters, with *forward* the way a model at
//! rest faces (glTF's "front of an asset faces +Z"): so assets moved between
//! these tools with [`crate::frame::change_frame`] keep facing forward. Two
//! are the rest pose of a body instead, chosen so that angles carry over:
//! Unreal Engine's `"FRU"` is its actors' (FRotator zero faces +X), while
//! Unreal's own glTF importer and exporter put a mesh's front on +Y, the
//! frame `"LFU"` (use that for meshes moved through them: see the preset's
//! entry); ROS's `"FLU"` is REP 103's body frame, while REP 103's world
//! frames are ENU, a quarter turn about up from it (for geo-referenced
//! data, compose that turn: see the ros entry and
//! [`crate::frame::change_frame`]). Math libraries with no world (SciPy,
//! Eigen, MATLAB's `eul2quat`) have `world: None`.
//!
//! # Examples
//!
//! ```
//! use rotkit::presets;
//! let unity = presets::find("unity").unwrap();
//! // Unity's Quaternion.Euler(30, 0, 0), shown as (x, y, z) in degrees:
//! let r = unity.rotation_from_shown_angles([30.0, 0.0, 0.0]).unwrap();
//! let q = unity.write_quaternion(r).unwrap();
//! assert!((q[0] - 15f64.to_radians().sin()).abs() < 1e-15 && q[3] > 0.96);
//! let shown = unity.shown_angles(r).unwrap();
//! assert!((shown.angles[0] - 30.0).abs() < 1e-12);
//! ```

use crate::error::Error;
use crate::euler::{from_euler_in, to_euler, EulerAngles, EulerSequence};
use crate::frame::Frame;
use crate::rotation::Rotation;

/// The order of a tool's quaternion components.
///
/// # Examples
///
/// ```
/// use rotkit::presets::{find, QuaternionOrder};
/// assert_eq!(find("blender").unwrap().quaternion_order, Some(QuaternionOrder::Wxyz));
/// assert_eq!(find("unity").unwrap().quaternion_order, Some(QuaternionOrder::Xyzw));
/// assert_eq!(find("gltf").unwrap().euler, None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QuaternionOrder {
    /// `[x, y, z, w]`, scalar last (rotkit's default).
    Xyzw,
    /// `[w, x, y, z]`, scalar first.
    Wxyz,
}

/// How a tool's printed rotation matrix lays out its 9 numbers, read in the
/// order it prints them (the finder's [`crate::Layout::Matrix`] and
/// [`crate::Layout::MatrixTransposed`]).
///
/// # Examples
///
/// ```
/// use rotkit::presets::{find, MatrixLayout};
/// assert_eq!(find("directx-math").unwrap().matrix.unwrap().layout, MatrixLayout::Transposed);
/// assert_eq!(find("scipy").unwrap().matrix.unwrap().layout, MatrixLayout::Matrix);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatrixLayout {
    /// rotkit's: the matrix for column vectors (`v' = R v`), row by row
    /// (Unity's `Matrix4x4.ToString`, Blender's `Matrix`, SciPy's
    /// `as_matrix`, Eigen's `<<`, tf2's `Matrix3x3` rows, CoppeliaSim).
    Matrix,
    /// Its transpose: a matrix for row vectors (`v' = v M`) printed row by
    /// row (DirectXMath, Babylon.js, Unreal's `FMatrix`), a column-vector
    /// matrix printed column by column (three.js's `elements`, Godot 4's
    /// `Basis`, glTF's `matrix`), or a frame transformation's direction
    /// cosines (MATLAB's `angle2dcm`).
    Transposed,
}

/// The rotation matrix a tool prints: which call, and its layout. Read
/// from the table, not built (`#[non_exhaustive]`).
///
/// See [`MatrixLayout`] for an example.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct MatrixConvention {
    /// The call, field or printout it is (with which 9 of its numbers).
    pub call: &'static str,
    /// How its 9 numbers relate to rotkit's matrix for column vectors.
    pub layout: MatrixLayout,
}

/// The unit a tool shows angles in.
///
/// # Examples
///
/// ```
/// use rotkit::presets::{find, AngleUnit};
/// assert_eq!(find("unity").unwrap().euler.unwrap().unit, AngleUnit::Degrees);
/// assert_eq!(find("ros").unwrap().euler.unwrap().unit, AngleUnit::Radians);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngleUnit {
    /// Radians.
    Radians,
    /// Degrees.
    Degrees,
}

/// One angle as the tool shows it: `sign ×` the angle at place `index` of
/// the rotkit sequence (`sign` is ±1). Read from the table, not built
/// (`#[non_exhaustive]`).
///
/// See [`EulerConvention`] for an example.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct ShownAngle {
    /// The place (0, 1, 2) in the rotkit sequence of the angle shown.
    pub index: usize,
    /// +1, or −1 where the tool shows the angle negated.
    pub sign: f64,
}

/// A tool's Euler angles: the rotkit sequence whose numbers match the
/// tool's, and how the tool shows them. Read from the table, not built
/// (`#[non_exhaustive]`).
///
/// # Examples
///
/// ```
/// use rotkit::presets::{find, AngleUnit};
/// // Unity's Quaternion.Euler(x, y, z) is rotkit's YXZ with [y, x, z], in degrees.
/// let e = find("unity").unwrap().euler.unwrap();
/// assert_eq!(e.seq.name(), "YXZ");
/// assert_eq!(e.shown.map(|s| (s.index, s.sign)), [(1, 1.0), (0, 1.0), (2, 1.0)]);
/// assert_eq!(e.unit, AngleUnit::Degrees);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct EulerConvention {
    /// The tool's call or field these angles are for.
    pub call: &'static str,
    /// rotkit's sequence (SciPy syntax: uppercase intrinsic, lowercase
    /// extrinsic) giving the tool's quaternion for the angles it takes.
    pub seq: EulerSequence,
    /// The tool's angles in the order it shows (or takes) them: shown angle
    /// `k` is `shown[k].sign × angles[shown[k].index]`, `angles` in `seq`
    /// order.
    pub shown: [ShownAngle; 3],
    /// The unit the tool shows (and takes) its angles in.
    pub unit: AngleUnit,
}

/// The conventions of one tool. See the [module docs](self). The table
/// ([`all`], [`find`]) is the only source of them: read, not built
/// (`#[non_exhaustive]`), since nothing checks a hand-made one.
///
/// # Examples
///
/// ```
/// use rotkit::presets::{find, QuaternionOrder};
/// let ros = find("ros").unwrap();
/// assert!(ros.right_handed && !ros.passive);
/// assert_eq!(ros.world.unwrap().name(), "+X+Y+Z");
/// assert_eq!(ros.quaternion_order, Some(QuaternionOrder::Xyzw));
/// assert_eq!(ros.euler.unwrap().seq.name(), "xyz");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Preset {
    /// Kebab-case id for [`find`].
    pub id: &'static str,
    /// The tool's name as people write it.
    pub name: &'static str,
    /// Whether the tool's coordinates are right-handed (x × y = z).
    pub right_handed: bool,
    /// The tool's world axes in [`crate::frame`] letters (up and forward
    /// included), or `None` for a library with no world.
    pub world: Option<Frame>,
    /// The order of its quaternion components, or `None` where it has no
    /// quaternion of its own.
    pub quaternion_order: Option<QuaternionOrder>,
    /// Its Euler angles, or `None` where it has none (glTF).
    pub euler: Option<EulerConvention>,
    /// The rotation matrix it prints, or `None` where none was checked
    /// (ADAMS).
    pub matrix: Option<MatrixConvention>,
    /// `false` for the tools here, whose quaternion for given angles has
    /// rotkit's numbers; `true` would mean the tool's quaternion is the
    /// conjugate of rotkit's (a passive, "frame" rotation), which
    /// [`Preset::read_quaternion`], [`Preset::write_quaternion`] and the
    /// angle functions then undo.
    pub passive: bool,
    /// Where the above comes from: the URL of the tool's own documentation,
    /// or, where none could be checked, a sentence saying what instead.
    pub source: &'static str,
}

/// A sequence from its SciPy-syntax text, for the table (evaluated when
/// compiled: a typo is a compile error, never a run-time panic).
const fn seq(text: &str) -> EulerSequence {
    const fn axis(c: u8) -> usize {
        match c.to_ascii_uppercase() {
            b'X' => 0,
            b'Y' => 1,
            b'Z' => 2,
            _ => panic!("an Euler sequence in the presets table is invalid"),
        }
    }
    let b = text.as_bytes();
    EulerSequence::from_valid_axes([axis(b[0]), axis(b[1]), axis(b[2])], b[0].is_ascii_uppercase())
}

/// A frame from its text, for the table (checked when compiled).
const fn frame(text: &str) -> Option<Frame> {
    match Frame::parse("world", text) {
        Ok(f) => Some(f),
        Err(_) => panic!("a frame in the presets table is invalid"),
    }
}

/// A printed matrix, for the table.
const fn matrix(call: &'static str, layout: MatrixLayout) -> Option<MatrixConvention> {
    Some(MatrixConvention { call, layout })
}

/// Shown angles: `(index, sign)` for each shown place.
const fn shown(s: [(usize, f64); 3]) -> [ShownAngle; 3] {
    [
        ShownAngle {
            index: s[0].0,
            sign: s[0].1,
        },
        ShownAngle {
            index: s[1].0,
            sign: s[1].1,
        },
        ShownAngle {
            index: s[2].0,
            sign: s[2].1,
        },
    ]
}

/// In sequence order, not negated.
const IN_ORDER: [ShownAngle; 3] = shown([(0, 1.0), (1, 1.0), (2, 1.0)]);
/// Shown as (x, y, z) for the sequence `YXZ` (`[y, x, z]`).
const XYZ_OF_YXZ: [ShownAngle; 3] = shown([(1, 1.0), (0, 1.0), (2, 1.0)]);

const fn euler(
    call: &'static str,
    s: &str,
    shown: [ShownAngle; 3],
    unit: AngleUnit,
) -> Option<EulerConvention> {
    Some(EulerConvention {
        call,
        seq: seq(s),
        shown,
        unit,
    })
}

use AngleUnit::{Degrees, Radians};
use MatrixLayout::{Matrix, Transposed};
use QuaternionOrder::{Wxyz, Xyzw};

/// Every preset. Each entry's `source` is the page its facts come from (for
/// ADAMS, whose manual could not be checked, a sentence saying so); the
/// comment above it says what that page says and what was not confirmed.
pub const PRESETS: &[Preset] = &[
    // three.js: right-handed, +Y up; the camera looks down −Z, while
    // Object3D.lookAt turns a model's +Z to the target and glTF models load
    // unconverted, facing +Z, with +X their left ("LUF"). Euler default
    // order 'XYZ', "intrinsic Tait-Bryan angles ... first around local-X",
    // radians, shown (x, y, z). Quaternion(x, y, z, w).
    // Matrix3/Matrix4 .elements (what console.log and toArray
    // show) are "column-major" (the docs), of a column-vector matrix
    // (Vector3.applyMatrix4): rotkit's matrix transposed.
    // https://threejs.org/docs/#api/en/math/Euler
    Preset {
        id: "three-js",
        name: "three.js",
        right_handed: true,
        world: frame("LUF"),
        quaternion_order: Some(Xyzw),
        euler: euler("new THREE.Euler(x, y, z) (order 'XYZ')", "XYZ", IN_ORDER, Radians),
        matrix: matrix("Matrix3.elements, or Matrix4.elements[0–2, 4–6, 8–10] (column-major)", Transposed),
        passive: false,
        source: "https://threejs.org/docs/#api/en/math/Euler",
    },
    // Babylon.js: left-handed, +Y up, +Z forward, +X right ("RUF").
    // mesh.rotation (x, y, z): "carried out around X, Y and Z in local
    // space in the order Y, X, Z" — intrinsic YXZ with [y, x, z], radians.
    // Quaternion(x, y, z, w).
    // Matrix.m is row-major for row vectors
    // (Vector3.TransformCoordinates takes x·m[0] + y·m[4] + z·m[8]):
    // Matrix.RotationX(0.3).m is [1, 0, 0, 0, 0, c, s, 0, 0, −s, c, 0, …],
    // rotkit's matrix transposed (Babylon.js 9.35.0, run in Node).
    // https://doc.babylonjs.com/features/featuresDeepDive/mesh/transforms/center_origin/rotation_conventions
    Preset {
        id: "babylon-js",
        name: "Babylon.js",
        right_handed: false,
        world: frame("RUF"),
        quaternion_order: Some(Xyzw),
        euler: euler("mesh.rotation = new Vector3(x, y, z)", "YXZ", XYZ_OF_YXZ, Radians),
        matrix: matrix("Matrix.m[0–2, 4–6, 8–10] (row vectors, row by row)", Transposed),
        passive: false,
        source: "https://doc.babylonjs.com/features/featuresDeepDive/mesh/transforms/center_origin/rotation_conventions",
    },
    // Unity: left-handed, +Y up, +Z forward (transform.forward), +X right
    // ("RUF"). Quaternion.Euler(x, y, z): "rotates z degrees around the z
    // axis, x degrees around the x axis, and y degrees around the y axis;
    // applied in that order" (about fixed axes: extrinsic z, x, y =
    // intrinsic YXZ with [y, x, z]), degrees. Quaternion(x, y, z, w).
    // Matrix4x4.ToString() prints rows m00 m01 m02 m03, … (UnityCsReference
    // Runtime/Export/Math/Matrix4x4.cs), and MultiplyPoint3x4 takes
    // m00·x + m01·y + m02·z: column vectors, rotkit's layout.
    // https://docs.unity3d.com/ScriptReference/Quaternion.Euler.html
    Preset {
        id: "unity",
        name: "Unity",
        right_handed: false,
        world: frame("RUF"),
        quaternion_order: Some(Xyzw),
        euler: euler("Quaternion.Euler(x, y, z)", "YXZ", XYZ_OF_YXZ, Degrees),
        matrix: matrix("Matrix4x4.Rotate(q).ToString(), its upper 3×3 (rows m00 m01 m02 …)", Matrix),
        passive: false,
        source: "https://docs.unity3d.com/ScriptReference/Quaternion.Euler.html",
    },
    // Unreal Engine: left-handed, +X forward, +Y right, +Z up ("FRU").
    // FRotator: "intrinsic rotations applied in the order Yaw, then Pitch,
    // then Roll"; yaw clockwise seen from above (+x towards +y: rotkit's +z
    // turn), pitch "nose up" (+x towards +z: rotkit's −y turn), roll
    // clockwise seen along +X (+z towards +y: rotkit's −x turn). So
    // FRotator(Pitch, Yaw, Roll) has the numbers of rotkit 'ZYX' with
    // [Yaw, −Pitch, −Roll], degrees; shown in the constructor's order
    // (Pitch, Yaw, Roll). The editor's Details panel shows the same angles
    // as X = Roll, Y = Pitch, Z = Yaw (its signs there not checked here).
    // FQuat(X, Y, Z, W). The world "FRU" is its actors': FRotator zero
    // faces +X (the engine's forward), so an aircraft's yaw, pitch, roll from
    // the aerospace preset come out through change_frame as FRotator(Pitch,
    // Yaw, Roll), unchanged. Its importers put a mesh's front elsewhere: the
    // glTF importer maps glTF (x, y, z) to Unreal (x, z, y) (GLTF::ConvertVec3)
    // and the exporter back (FGLTFCoreUtilities::ConvertVector, and
    // ConvertRotation's (−x, −z, −y, w)), so glTF's front, +Z, is Unreal's
    // +Y and its left, +X, Unreal's +X: the frame "LFU", which
    // change_frame(r, "LFU", "gltf") reproduces exactly, and which differs
    // from "FRU" by a quarter turn about up. Use "LFU" for meshes moved
    // through Unreal's glTF import or export.
    // FMatrix is for row vectors (GetScaledAxis(X) is row M[0]; TransformVector
    // takes V.X·M[0][j] + V.Y·M[1][j] + …) and ToString() prints rows
    // (Engine/Source/Runtime/Core/Public/Math/Matrix.h): the transpose.
    // https://dev.epicgames.com/documentation/en-us/unreal-engine/API/Runtime/Core/TRotator
    Preset {
        id: "unreal-engine",
        name: "Unreal Engine",
        right_handed: false,
        world: frame("FRU"),
        quaternion_order: Some(Xyzw),
        euler: euler(
            "FRotator(Pitch, Yaw, Roll)",
            "ZYX",
            shown([(1, -1.0), (0, 1.0), (2, -1.0)]),
            Degrees,
        ),
        matrix: matrix("FRotationMatrix(r).ToString(), its upper 3×3 (row vectors, rows M[0][0] …)", Transposed),
        passive: false,
        source: "https://dev.epicgames.com/documentation/en-us/unreal-engine/API/Runtime/Core/TRotator",
    },
    // Godot 4: right-handed, +Y up; Camera3D looks down −Z
    // (Vector3.FORWARD), but models face +Z (Vector3.MODEL_FRONT, with
    // MODEL_LEFT = +X): "LUF", as glTF, which Godot imports unconverted.
    // Node3D.rotation / Basis.from_euler default EULER_ORDER_YXZ, computed
    // as ymat * xmat * zmat: intrinsic YXZ with [y, x, z], shown (x, y, z),
    // radians (the inspector shows rotation_degrees). Quaternion(x, y, z, w).
    // Godot 4 prints a Basis as "[X: (…), Y: (…), Z: (…)]", its columns
    // get_column(0..2) (core/math/basis.cpp, operator String), and xform
    // takes rows·v: a column-vector matrix printed by columns, the
    // transpose of rotkit's 9 (Godot 3 printed rows).
    // https://docs.godotengine.org/en/stable/classes/class_basis.html
    Preset {
        id: "godot",
        name: "Godot",
        right_handed: true,
        world: frame("LUF"),
        quaternion_order: Some(Xyzw),
        euler: euler("Node3D.rotation = Vector3(x, y, z)", "YXZ", XYZ_OF_YXZ, Radians),
        matrix: matrix("Basis printed as [X: (…), Y: (…), Z: (…)] (its columns)", Transposed),
        passive: false,
        source: "https://docs.godotengine.org/en/stable/classes/class_basis.html",
    },
    // Blender: right-handed, +Z up; the Front view looks along +Y, so a
    // model's front faces −Y and its left is +X ("LBU"; the glTF exporter
    // maps Blender (x, y, z) to glTF (x, z, −y), which is exactly this).
    // rotation_mode 'XYZ' (the default): X first, then Y, then Z about the
    // fixed axes (R = Rz·Ry·Rx), rotkit extrinsic 'xyz'; rotation_euler in
    // radians (the UI shows degrees). rotation_quaternion is (w, x, y, z).
    // A mathutils Matrix (M @ v, column vectors) prints by rows,
    // "Matrix(((…), (…), (…)))" (mathutils_Matrix.cc, Matrix_repr: rows of
    // MATRIX_ITEM(row, col)): rotkit's layout.
    // https://docs.blender.org/api/current/bpy_types_enum_items/object_rotation_mode_items.html
    Preset {
        id: "blender",
        name: "Blender",
        right_handed: true,
        world: frame("LBU"),
        quaternion_order: Some(Wxyz),
        euler: euler("object.rotation_euler = (x, y, z) (rotation_mode 'XYZ')", "xyz", IN_ORDER, Radians),
        matrix: matrix("Matrix printed by rows (quaternion.to_matrix(), matrix_world.to_3x3())", Matrix),
        passive: false,
        source: "https://docs.blender.org/api/current/bpy_types_enum_items/object_rotation_mode_items.html",
    },
    // glTF 2.0: right-handed, "+Y up, +Z forward, −X right" (the front of
    // an asset faces +Z): "LUF". node.rotation is a unit quaternion
    // (x, y, z, w); glTF has no Euler angles.
    // node.matrix is "a floating-point 4x4 transformation matrix stored in
    // column-major order" (the spec): the transpose of rotkit's 9.
    // https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html#coordinate-system-and-units
    Preset {
        id: "gltf",
        name: "glTF 2.0",
        right_handed: true,
        world: frame("LUF"),
        quaternion_order: Some(Xyzw),
        euler: None,
        matrix: matrix("node.matrix[0–2, 4–6, 8–10] (column-major)", Transposed),
        passive: false,
        source: "https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html#coordinate-system-and-units",
    },
    // ROS: REP 103, body frames x forward, y left, z up ("FLU"). Its world
    // frames are ENU (x east); the preset's world is FLU instead, the body's
    // axes at rest, so that change_frame maps rest pose to rest pose
    // (aerospace's yaw 0 faces north, x, and comes out facing x). For
    // geo-referenced data that is not REP 103's: mavros
    // (src/lib/ftf_frame_conversions.cpp, imu.cpp) converts an aircraft's
    // orientation as q_enu = NED_ENU_Q · q_ned · AIRCRAFT_BASELINK_Q
    // (quaternion_from_rpy(π, 0, π/2) and (π, 0, 0)): world NED → ENU and
    // body FRD → FLU, two maps, which no single change_frame is. It equals
    // Rz(+90°) · change_frame(q, aerospace, ros): both carried to FLU
    // letters, x still north, then the world turned so that x is east
    // (tests/frames.rs checks it against mavros's formula). URDF <origin rpy="r p y">: "the rotation around fixed axis:
    // first roll around x, then pitch around y and finally yaw around z"
    // (https://wiki.ros.org/urdf/XML/joint; rotkit extrinsic 'xyz' with
    // [r, p, y]), radians; tf2::Quaternion::setRPY(roll, pitch, yaw) is the
    // same fixed-axis RPY. geometry_msgs/Quaternion is (x, y, z, w).
    // tf2::Matrix3x3 (tf2/LinearMath/Matrix3x3.h) stores rows, m[i] is row i,
    // and m * v takes m[i].dot(v): column vectors, rotkit's layout.
    // https://www.ros.org/reps/rep-0103.html
    Preset {
        id: "ros",
        name: "ROS (tf2, URDF rpy)",
        right_handed: true,
        world: frame("FLU"),
        quaternion_order: Some(Xyzw),
        euler: euler("<origin rpy=\"roll pitch yaw\"/>, tf2::Quaternion::setRPY", "xyz", IN_ORDER, Radians),
        matrix: matrix("tf2::Matrix3x3(q) by rows (m[i][j], getRow(i))", Matrix),
        passive: false,
        source: "https://www.ros.org/reps/rep-0103.html",
    },
    // MATLAB (Navigation / Robotics toolboxes): eul2quat(eul) with the
    // default sequence "ZYX": "intrinsic Euler rotation angles", each row
    // [zAngle yAngle xAngle], radians; quaternions [w x y z]. Example:
    // eul2quat([0 pi/2 0]) = [0.7071 0 0.7071 0]. quaternion(eul, "euler",
    // "ZYX", "point") is documented as the same point rotation; its "frame"
    // form is not covered here (not checked against a documented value).
    // eul2rotm: "premultiply it with the coordinates to be rotated";
    // eul2rotm([0 pi/2 0]) = [0 0 1; 0 1 0; -1 0 0], shown by rows: rotkit's
    // layout (https://www.mathworks.com/help/robotics/ref/eul2rotm.html).
    // https://www.mathworks.com/help/nav/ref/eul2quat.html
    Preset {
        id: "matlab",
        name: "MATLAB (eul2quat)",
        right_handed: true,
        world: None,
        quaternion_order: Some(Wxyz),
        euler: euler("eul2quat([z y x])", "ZYX", IN_ORDER, Radians),
        matrix: matrix("eul2rotm([z y x])", Matrix),
        passive: false,
        source: "https://www.mathworks.com/help/nav/ref/eul2quat.html",
    },
    // SciPy: Rotation.from_euler(seq, angles) takes rotkit's syntax as it
    // is (seq is required: no default, so none here); as_quat() is
    // (x, y, z, w) unless scalar_first=True; radians unless degrees=True.
    // as_matrix() is for column vectors, by rows: rotkit's layout (SciPy
    // 1.17.1's as_matrix().T, tests/fixtures/convention_finder.json's
    // passive_matrix, is found as the transposed layout).
    // https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.html
    Preset {
        id: "scipy",
        name: "SciPy (scipy.spatial.transform.Rotation)",
        right_handed: true,
        world: None,
        quaternion_order: Some(Xyzw),
        euler: None,
        matrix: matrix("Rotation.as_matrix()", Matrix),
        passive: false,
        source: "https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.html",
    },
    // Eigen: m.eulerAngles(a0, a1, a2) returns ea with m ==
    // AngleAxis(ea[0], axis a0) * AngleAxis(ea[1], a1) * AngleAxis(ea[2],
    // a2): intrinsic a0 a1 a2; here the yaw-pitch-roll call
    // eulerAngles(2, 1, 0), rotkit 'ZYX', radians. Eigen 3.4 returns ea[0]
    // in [0, π] (rotkit: [−π, π]), so the angles can differ while the
    // rotation is the same. Quaternion(w, x, y, z) constructor; coeffs()
    // is (x, y, z, w).
    // toRotationMatrix() is for column vectors (m * v), and << prints it by
    // rows: rotkit's layout.
    // https://eigen.tuxfamily.org/dox/group__Geometry__Module.html
    Preset {
        id: "eigen",
        name: "Eigen (eulerAngles(2, 1, 0))",
        right_handed: true,
        world: None,
        quaternion_order: Some(Wxyz),
        euler: euler("m.eulerAngles(2, 1, 0)", "ZYX", IN_ORDER, Radians),
        matrix: matrix("q.toRotationMatrix(), printed with <<", Matrix),
        passive: false,
        source: "https://eigen.tuxfamily.org/dox/group__Geometry__Module.html",
    },
    // DirectXMath: left-handed (x right, y up, z into the screen: "RUF").
    // XMQuaternionRotationRollPitchYaw(Pitch, Yaw, Roll): pitch about x,
    // yaw about y, roll about z; "roll first, then pitch, then yaw ... in
    // the global coordinate frame" (extrinsic z, x, y = rotkit 'YXZ' with
    // [yaw, pitch, roll]), radians, shown in argument order (Pitch, Yaw,
    // Roll). XMVECTOR quaternions are (x, y, z, w). The seed program's
    // pitch = 90° prints 0.707107, 0, 0, 0.707107.
    // XMMATRIX is for row vectors (XMVector3Transform: x·r[0] + y·r[1] +
    // z·r[2] + r[3]), its rows printed as rows: the transpose (the seed's
    // printed pitch-90° rows 1, 0, 0 / 0, 1.78814e-07, 1 / 0, -1, ...).
    // https://learn.microsoft.com/en-us/windows/win32/api/directxmath/nf-directxmath-xmquaternionrotationrollpitchyaw
    Preset {
        id: "directx-math",
        name: "DirectXMath",
        right_handed: false,
        world: frame("RUF"),
        quaternion_order: Some(Xyzw),
        euler: euler("XMQuaternionRotationRollPitchYaw(Pitch, Yaw, Roll)", "YXZ", XYZ_OF_YXZ, Radians),
        matrix: matrix("XMMatrixRotationRollPitchYaw(Pitch, Yaw, Roll): rows r[0], r[1], r[2], their x, y, z (row vectors)", Transposed),
        passive: false,
        source: "https://learn.microsoft.com/en-us/windows/win32/api/directxmath/nf-directxmath-xmquaternionrotationrollpitchyaw",
    },
    // Aerospace: NED world and FRD body (x forward/north, y right/east,
    // z down), yaw-pitch-roll = intrinsic Z-Y-X with [ψ, θ, φ], radians,
    // quaternions scalar first. MATLAB Aerospace Toolbox's angle2quat(yaw,
    // pitch, roll) — which calls its result "a right-hand passive rotation
    // from frame A to frame B" — has exactly rotkit's numbers:
    // angle2quat(0.7854, 0.1, 0) = [0.9227 −0.0191 0.0462 0.3822].
    // angle2dcm's direction cosine matrix is "a right-hand passive rotation
    // from frame A to frame B": angle2dcm(0.7854, 0.1, 0) = [0.7036 0.7036
    // -0.0998; -0.7071 0.7071 0; 0.0706 0.0706 0.9950], rotkit's matrix
    // transposed (https://www.mathworks.com/help/aerotbx/ug/angle2dcm.html).
    // The world is "NED" = "FRD" in frame letters (N ≡ F, E ≡ R), the body's
    // axes at rest: change_frame carries world and body alike, so
    // change_frame(q, NED, ENU) turns the body to RFU (x right), not REP
    // 103's FLU; for REP 103 (ENU world, FLU body, as mavros converts) see
    // the ros entry.
    // https://www.mathworks.com/help/aerotbx/ug/angle2quat.html
    Preset {
        id: "aerospace",
        name: "Aerospace (NED, yaw-pitch-roll)",
        right_handed: true,
        world: frame("NED"),
        quaternion_order: Some(Wxyz),
        euler: euler("angle2quat(yaw, pitch, roll)", "ZYX", IN_ORDER, Radians),
        matrix: matrix("angle2dcm(yaw, pitch, roll) (the direction cosine matrix, a frame transformation)", Transposed),
        passive: false,
        source: "https://www.mathworks.com/help/aerotbx/ug/angle2quat.html",
    },
    // MSC ADAMS: body 3-1-3 (Z-X-Z about the body's axes, rotkit 'ZXZ'
    // with [ψ, θ, φ]) by default, per the seed article ("ADAMS软件里就默认
    // Body 3-1-3次序，即Z-X-Z欧拉角"). Not confirmed against MSC's own
    // manual (none was found in the searched corpus); the unit (ADAMS/View
    // shows degrees), world axes and quaternion (Euler parameters) are not
    // given. The source is the seed article (its own address is not in the
    // copy rotkit has), not the tool's documentation: no URL is claimed.
    // No matrix of ADAMS's is checked either.
    Preset {
        id: "adams",
        name: "MSC ADAMS (body 3-1-3)",
        right_handed: true,
        world: None,
        quaternion_order: None,
        euler: euler("body 3-1-3 (psi, theta, phi)", "ZXZ", IN_ORDER, Degrees),
        matrix: None,
        passive: false,
        source: "not MSC's documentation, which could not be checked: a Chinese article on rotation conventions (the one rotkit grew from) gives ADAMS's default as body 3-1-3, Z-X-Z",
    },
    // V-REP / CoppeliaSim: Euler angles (alpha, beta, gamma) about X, then
    // the new Y, then the new Z (intrinsic, right-hand rule: rotkit 'XYZ'),
    // radians in the API (sim.setObjectOrientation); +Z up. Its quaternion
    // order (x, y, z, w in sim.getObjectQuaternion) is from memory of the
    // API, not confirmed in the searched documentation (the Euler page's
    // content was read through a blog that quotes it); world forward is
    // not defined by the tool.
    // sim.getObjectMatrix: 12 numbers, "the x-axis of the orientation component is
    // (matrix[0], matrix[4], matrix[8])": row-major, column vectors,
    // rotkit's layout
    // (https://www.coppeliarobotics.com/helpFiles/en/regularApi/simGetObjectMatrix.htm).
    // https://www.coppeliarobotics.com/helpFiles/en/eulerAngles.htm
    Preset {
        id: "v-rep",
        name: "V-REP / CoppeliaSim",
        right_handed: true,
        world: None,
        quaternion_order: Some(Xyzw),
        euler: euler("sim.setObjectOrientation(h, -1, {alpha, beta, gamma})", "XYZ", IN_ORDER, Radians),
        matrix: matrix("sim.getObjectMatrix(h, -1), its 3×3 (row-major; the 4th, 8th and 12th numbers are the position)", Matrix),
        passive: false,
        source: "https://www.coppeliarobotics.com/helpFiles/en/eulerAngles.htm",
    },
];

/// Every preset, in table order.
///
/// # Examples
///
/// ```
/// assert!(rotkit::presets::all().iter().any(|p| p.id == "ros"));
/// ```
#[must_use]
pub fn all() -> &'static [Preset] {
    PRESETS
}

/// The preset with this id (exact, kebab-case: `"unity"`, `"three-js"`,
/// `"unreal-engine"`, `"directx-math"`, …), or `None`.
///
/// # Examples
///
/// ```
/// assert_eq!(rotkit::presets::find("gltf").unwrap().name, "glTF 2.0");
/// assert!(rotkit::presets::find("Unity").is_none());
/// ```
#[must_use]
pub fn find(id: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.id == id)
}

/// A hand-made [`Preset`] whose [`ShownAngle::index`] is not 0, 1 or 2.
const BAD_INDEX: Error = Error::InvalidSequence {
    param: "preset",
    reason: "a shown angle's index must be 0, 1 or 2",
};

impl Preset {
    fn euler_convention(&self) -> Result<EulerConvention, Error> {
        self.euler.ok_or(Error::NotInPreset {
            param: "preset",
            missing: "Euler angles",
        })
    }

    fn order(&self) -> Result<QuaternionOrder, Error> {
        self.quaternion_order.ok_or(Error::NotInPreset {
            param: "preset",
            missing: "quaternion",
        })
    }

    /// The rotation the tool makes of `shown`, its three angles in the order
    /// and unit it shows them ([`EulerConvention::shown`],
    /// [`EulerConvention::unit`]), with the tool's numbers in the tool's own
    /// axes (see the [module docs](self)). Degrees are read as the
    /// JavaScript `Rotation.fromEuler(seq, angles, { degrees: true })` reads
    /// them: whole turns off exactly, quarter turns exact (the matrix of
    /// Unity's `Quaternion.Euler(90, 90, 0)` is all 0 and ±1).
    ///
    /// # Errors
    /// [`Error::NotInPreset`] naming `preset` where it has no Euler angles;
    /// [`Error::NonFinite`] naming `angles`; [`Error::InvalidSequence`]
    /// naming `preset` for a hand-made preset whose shown index exceeds 2.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::presets;
    /// // MATLAB: eul2quat([0 pi/2 0]) = [0.7071 0 0.7071 0].
    /// let matlab = presets::find("matlab").unwrap();
    /// let r = matlab.rotation_from_shown_angles([0.0, std::f64::consts::FRAC_PI_2, 0.0]).unwrap();
    /// let q = matlab.write_quaternion(r).unwrap();
    /// assert!((q[0] - 0.5f64.sqrt()).abs() < 1e-15 && (q[2] - 0.5f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn rotation_from_shown_angles(&self, shown: [f64; 3]) -> Result<Rotation, Error> {
        let e = self.euler_convention()?;
        let mut angles = [0.0; 3];
        for (s, value) in e.shown.iter().zip(shown) {
            *angles.get_mut(s.index).ok_or(BAD_INDEX)? = s.sign * value;
        }
        // In the tool's unit, through the core's degrees path (as
        // `Rotation.fromEuler(seq, angles, { degrees: true })`): its quarter
        // turns are exact, which radians computed first are not.
        let r = from_euler_in(&e.seq.plan(), angles, e.unit == AngleUnit::Degrees)?;
        Ok(if self.passive { r.inverse() } else { r })
    }

    /// The angles the tool would show for `r` (its numbers in the tool's
    /// axes), in the tool's order and unit: rotkit's [`to_euler`] in the
    /// preset's sequence, reordered and signed. The ranges are rotkit's
    /// (first and third angle in `[−π, π]`, the middle in `[−π/2, π/2]` or
    /// `[0, π]`, negated where the tool's sign is), which can differ from a
    /// tool's own (Eigen, Unity's `eulerAngles` in `[0, 360)`) while
    /// describing the same rotation; `gimbal_lock` is rotkit's flag. In
    /// degrees each is the radian angle's `to_degrees()`, as `toEuler(seq, {
    /// degrees: true })` gives it; a negated 0 is shown as +0.
    ///
    /// # Errors
    /// [`Error::NotInPreset`] naming `preset` where it has no Euler angles;
    /// [`Error::InvalidSequence`] as in [`Preset::rotation_from_shown_angles`].
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_euler, presets};
    /// // ROS's roll, pitch, yaw (extrinsic xyz) are intrinsic ZYX's yaw, pitch, roll reversed.
    /// let ros = presets::find("ros").unwrap();
    /// let r = from_euler("ZYX".parse().unwrap(), [0.3, 0.2, 0.1]).unwrap();
    /// let shown = ros.shown_angles(r).unwrap();
    /// assert!(shown.angles.iter().zip([0.1, 0.2, 0.3]).all(|(a, b)| (a - b).abs() < 1e-15));
    /// assert!(!shown.gimbal_lock);
    /// assert!(presets::find("gltf").unwrap().shown_angles(r).is_err());
    /// ```
    pub fn shown_angles(&self, r: Rotation) -> Result<EulerAngles, Error> {
        let e = self.euler_convention()?;
        let r = if self.passive { r.inverse() } else { r };
        let found = to_euler(r, e.seq);
        let mut angles = [0.0; 3];
        for (out, s) in angles.iter_mut().zip(e.shown) {
            // `+ 0.0`: a negated 0 is +0 (−0 + 0 = +0), which deep equality
            // with 0 needs; every other value keeps its bits.
            let v = s.sign * *found.angles.get(s.index).ok_or(BAD_INDEX)? + 0.0;
            *out = match e.unit {
                AngleUnit::Degrees => v.to_degrees(),
                AngleUnit::Radians => v,
            };
        }
        Ok(EulerAngles {
            angles,
            gimbal_lock: found.gimbal_lock,
        })
    }

    /// Reads a quaternion written in the tool's component order (and
    /// normalizes it, as [`Rotation::from_quaternion`]).
    ///
    /// # Errors
    /// [`Error::NotInPreset`] naming `preset` where it has no quaternion;
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`] naming `q`.
    ///
    /// # Examples
    ///
    /// ```
    /// let blender = rotkit::presets::find("blender").unwrap(); // (w, x, y, z)
    /// let r = blender.read_quaternion([0.0, 0.0, 0.0, 1.0]).unwrap();
    /// assert_eq!(r.to_quaternion(false), [0.0, 0.0, 1.0, 0.0]); // 180° about z
    /// ```
    pub fn read_quaternion(&self, q: [f64; 4]) -> Result<Rotation, Error> {
        let r = Rotation::from_quaternion(q, self.order()? == QuaternionOrder::Wxyz)?;
        Ok(if self.passive { r.inverse() } else { r })
    }

    /// `r`'s canonical quaternion in the tool's component order.
    ///
    /// # Errors
    /// [`Error::NotInPreset`] naming `preset` where it has no quaternion.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, presets};
    /// let half_z = from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::PI).unwrap();
    /// let blender = presets::find("blender").unwrap(); // (w, x, y, z)
    /// let q = blender.write_quaternion(half_z).unwrap();
    /// assert!(q[0].abs() < 1e-16 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 1.0);
    /// ```
    pub fn write_quaternion(&self, r: Rotation) -> Result<[f64; 4], Error> {
        let r = if self.passive { r.inverse() } else { r };
        Ok(r.to_quaternion(self.order()? == QuaternionOrder::Wxyz))
    }
}
