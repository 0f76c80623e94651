//! The JavaScript binding: a thin layer that checks JavaScript arguments,
//! calls the pure core and shapes its results. Wrong types and lengths are
//! `TypeError`s, bad values (the core's [`crate::Error`]s) are `RangeError`s;
//! both name the parameter. Nothing here may panic: in wasm a panic is an
//! opaque "RuntimeError: unreachable".

mod args;
mod batch;
mod directx;
mod quaternion;
mod rotation;

pub use directx::DirectX;
pub use quaternion::JsQuaternion;
pub use rotation::{analyze_matrix_js, JsRotation};
