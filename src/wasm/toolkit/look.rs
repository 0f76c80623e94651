//! Exports behind the toolkit's `lookAt` and `rotateTowards` (see
//! [`crate::look`]), and the table of body-axis names the façade reads once:
//! the presets of `opts.axes` ([`PRESETS`]) and the signed axes of an
//! explicit `{ forward, up }` pair ([`AXES`]), so that every name is
//! defined here.

use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::look::{look_at as look, rotate_towards as towards, LookAxes, SignedAxis};
use crate::wasm::object::{object, Value};
use crate::wasm::rotation::{held, rotation};
use crate::wasm::tables::{opt, put, put_literal, rendered, Opt, OptionSet, OptionType};

/// The signed axes by name, in the order of their codes (`'+X'` is 0).
pub const AXES: [(&str, SignedAxis); 6] = [
    ("+X", SignedAxis::PlusX),
    ("-X", SignedAxis::MinusX),
    ("+Y", SignedAxis::PlusY),
    ("-Y", SignedAxis::MinusY),
    ("+Z", SignedAxis::PlusZ),
    ("-Z", SignedAxis::MinusZ),
];

/// The presets of `opts.axes` by name (see [`LookAxes`]'s constants).
pub const PRESETS: [(&str, LookAxes); 4] = [
    ("object", LookAxes::OBJECT),
    ("camera", LookAxes::CAMERA),
    ("ros", LookAxes::ROS),
    ("unity", LookAxes::UNITY),
];

const AXES_OPT: Opt = opt(
    "axes",
    OptionType::LookAxes,
    "Which body axes look along `forward` and towards `up`: `'object'` (default: +Z forward, +Y up; three.js \
     `Object3D.lookAt` of objects, glTF assets), `'camera'` (−Z forward, +Y up; three.js cameras and lights, \
     glTF cameras, `gluLookAt`), `'ros'` (+X forward, +Z up; REP 103), `'unity'` (+Z forward, +Y up; \
     `Quaternion.LookRotation`, same numbers as `'object'`), or `{ forward, up }` of two perpendicular signed axes.",
);

/// The option sets of `lookAt`.
pub const OPTION_SETS: [OptionSet; 2] = [
    OptionSet {
        name: "LookAtOptions",
        doc: "Options of `lookAt`.",
        options: &[AXES_OPT],
    },
    OptionSet {
        name: "LookAxesPair",
        doc: "Body axes for `lookAt` given one by one: each a signed coordinate axis, the two perpendicular.",
        options: &[
            Opt {
                required: true,
                ..opt(
                    "forward",
                    OptionType::SignedAxis,
                    "The body axis that points along `forward`.",
                )
            },
            Opt {
                required: true,
                ..opt(
                    "up",
                    OptionType::SignedAxis,
                    "The body axis turned as close as possible to `up`.",
                )
            },
        ],
    },
];

/// The code of signed axis `a`: its place in [`AXES`].
const fn code(a: SignedAxis) -> u32 {
    2 * a.index() as u32 + if a.sign() > 0.0 { 0 } else { 1 }
}

/// The signed axis of `code` (see [`code`]); an unknown code (which the
/// façade never passes) is +Z.
fn axis(code: u32) -> SignedAxis {
    AXES.get(code as usize).map_or(SignedAxis::PlusZ, |a| a.1)
}

/// The names as `{ axes: { '+X': 0, … }, presets: { object: [4, 2], … } }`
/// is what the façade needs; serde's maps are flat here, so two objects:
/// with `presets` false, `{ '+X': 0, … }` (the codes of [`AXES`]); with
/// `presets` true, `{ object: 6·forward + up, … }` (codes of [`PRESETS`]'
/// axes).
#[wasm_bindgen]
pub fn look_axes_names(presets: bool) -> JsValue {
    if presets {
        let fields = PRESETS.map(|(name, a)| {
            (
                name,
                Value::Number(f64::from(6 * code(a.forward()) + code(a.up()))),
            )
        });
        object(&fields)
    } else {
        let fields = AXES.map(|(name, a)| (name, Value::Number(f64::from(code(a)))));
        object(&fields)
    }
}

/// The rotation that turns body axis `forward_axis` (a code of [`AXES`])
/// along `(fx, fy, fz)` and `up_axis` towards `(ux, uy, uz)`, or, where
/// `default_up`, towards the up axis's own direction (a body at the
/// identity has its up axis along the world's), to the output area (see
/// [`crate::look::look_at`]). A `forward_axis` of 6 or more stands for
/// [`LookAxes::default`]. Perpendicular axes are refused naming
/// `opts.axes`, the façade's name for them.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn look_at(
    fx: f64,
    fy: f64,
    fz: f64,
    ux: f64,
    uy: f64,
    uz: f64,
    forward_axis: u32,
    up_axis: u32,
    default_up: bool,
) -> i32 {
    let axes = match AXES.get(forward_axis as usize) {
        Some(&(_, forward)) => LookAxes::new(forward, axis(up_axis)),
        None => Ok(LookAxes::default()),
    };
    let axes = match axes {
        Ok(axes) => axes,
        Err(_) => return rotation(Err(Error::AxesNotPerpendicular { param: "opts.axes" })),
    };
    let up = if default_up {
        axes.up().vector()
    } else {
        [ux, uy, uz]
    };
    rotation(look([fx, fy, fz], up, axes))
}

/// A step from `a` towards `b` by at most `max_angle` radians, to the
/// output area (see [`crate::look::rotate_towards`]).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotate_towards(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    max_angle: f64,
) -> i32 {
    rotation(towards(held(x, y, z, w), held(bx, by, bz, bw), max_angle))
}

/// The TypeScript names of [`AXES`] and [`PRESETS`] as `SignedAxisName` and
/// `LookAxesName`, rendered at compile time; returns the length.
const fn render(out: &mut [u8]) -> usize {
    let mut at = put(
        out,
        0,
        "/** A signed coordinate axis of a body frame. */\nexport type SignedAxisName =",
    );
    let mut i = 0;
    while i < AXES.len() {
        at = put_literal(out, at, i == 0, AXES[i].0);
        i += 1;
    }
    at = put(
        out,
        at,
        ";\n/** A preset of `lookAt`'s body axes. */\nexport type LookAxesName =",
    );
    let mut i = 0;
    while i < PRESETS.len() {
        at = put_literal(out, at, i == 0, PRESETS[i].0);
        i += 1;
    }
    // The pairs `lookAt` accepts: `up` on another coordinate axis than
    // `forward` (the sign, then the axis letter, as AXES names them).
    put(
        out,
        at,
        ";\n/** Two perpendicular body axes for `lookAt`, `{ forward, up }`. */\nexport type PerpendicularAxes = LookAxesPair & { [F in SignedAxisName]: { readonly forward: F; readonly up: Exclude<SignedAxisName, `${'+' | '-'}${F extends `${'+' | '-'}${infer A}` ? A : never}`> } }[SignedAxisName];\n",
    )
}

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = rendered!(render);
