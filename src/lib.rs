//! # rotkit
//!
//! Exact conversions between 3D rotation representations — quaternions,
//! Euler angles in all 24 conventions, rotation matrices, axis-angle and
//! rotation vectors — and quaternion algebra, at machine precision
//! everywhere, gimbal lock included, and honest about bad input.
//!
//! Beyond conversion, the toolkit: rotations from two vectors and look-at
//! ([`align`], [`look`]), alignment of vector sets and means
//! ([`align::align_vectors`], [`mod@mean`]), keyframe interpolation
//! ([`keyframes`], [`spline`]), Davenport angles, MRPs and random rotations
//! ([`davenport`], [`mrp`], [`random`]), continuous Euler angles along a
//! track ([`euler_track`]), coordinate frames and the
//! conventions of 15 tools ([`frame`], [`presets`]), and the convention
//! finder ([`convention_finder`]). (The cargo feature `toolkit` only adds
//! their JavaScript exports to the wasm build.)
//!
//! ## Conventions
//! | what | convention |
//! |---|---|
//! | rotations | active, right-handed |
//! | quaternions | `[x, y, z, w]` (scalar last); `scalar_first` reads/writes `[w, x, y, z]`; results canonical (`w > 0`, or where `w = 0` the first non-zero of x, y, z positive) |
//! | matrices | act on column vectors, `v' = R v`; 9 numbers row-major |
//! | angles | radians |
//! | Euler sequences | SciPy syntax: `"ZYX"` intrinsic, `"zyx"` extrinsic; angles in sequence order |
//! | Euler ranges | first, third in `[-π, π]`; middle in `[-π/2, π/2]` (Tait-Bryan) or `[0, π]` (proper) |
//! | gimbal lock | middle within [`GIMBAL_LOCK_TOLERANCE`] of singular: third angle = 0, flagged |
//! | axis-angle | angle in `[0, π]` |
//! | Davenport angles | three axes, each normalized, consecutive ones orthogonal; `DavenportOrder::Intrinsic`/`Extrinsic`; angles in axis order; ranges and lock as Euler's, the middle in an interval of length π set by the axes |
//! | frames | [`frame::Frame`] axis strings (`"FLU"`, `"NED"`, `"+X-Z+Y"`; F = +X, L = +Y, U = +Z); tools' conventions in [`presets`] |
//! | MRP | `axis · tan(θ/4)`; out with norm ≤ 1 (angle ≤ π) |
//! | look-at | body forward and up axes named by [`LookAxes`] (default +Z forward, +Y up) |
//!
//! ## Examples
//!
//! ```
//! use rotkit::{from_euler, to_euler, EulerSequence};
//! let zyx: EulerSequence = "ZYX".parse().unwrap();
//! let r = from_euler(zyx, [0.1, 0.2, 0.3]).unwrap();
//! let back = to_euler(r, zyx);
//! assert!(back.angles.iter().zip([0.1, 0.2, 0.3]).all(|(a, b)| (a - b).abs() < 1e-15));
//! assert!(!back.gimbal_lock);
//! ```
//!
//! The JavaScript API exists only in the wasm32 build: wasm-bindgen
//! exports in the `wasm` module (numbers in and out on the hot paths), built by
//! wasm-pack, under a thin JavaScript façade (`js/`).

pub mod align;
pub mod axis_angle;
pub mod batch;
pub mod convention_finder;
pub mod davenport;
pub mod directx;
mod double_double;
mod eigen;
pub mod error;
pub mod euler;
pub mod euler_track;
pub mod frame;
mod kernels;
pub mod keyframes;
mod lanes;
pub mod look;
pub mod matrix;
pub mod mean;
pub mod mrp;
pub mod presets;
pub mod quaternion;
pub mod random;
pub mod rotation;
pub mod spline;

/// The JavaScript API (wasm32 builds only); public so that wasm tests can
/// call it as JavaScript would.
#[cfg(target_arch = "wasm32")]
#[doc(hidden)]
pub mod wasm;

pub use align::{align_vectors, from_unit_vectors, Alignment};
pub use axis_angle::{from_axis_angle, from_rotation_vector, to_axis_angle, to_rotation_vector, AxisAngle};
pub use convention_finder::{find_conventions, Expected, FinderOptions, Interpretation, Layout};
pub use davenport::{
    from_davenport, to_davenport, DavenportAngles, DavenportOrder, AXES_ORTHOGONALITY_TOLERANCE,
};
pub use error::Error;
pub use euler::{from_euler, to_euler, EulerAngles, EulerSequence, GIMBAL_LOCK_TOLERANCE};
pub use euler_track::{nearest_euler, unwrap_euler};
pub use kernels::degrees_to_radians;
pub use keyframes::Slerp;
pub use look::{look_at, rotate_towards, LookAxes, SignedAxis};
pub use matrix::{analyze_matrix, from_matrix, to_matrix, MatrixAnalysis, ORTHONORMALITY_TOLERANCE};
pub use mean::{mean, mean_of_quaternions};
pub use mrp::{from_mrp, to_mrp};
pub use quaternion::Quaternion;
pub use rotation::{Rotation, POW_TURN_LIMIT};
pub use spline::RotationSpline;
