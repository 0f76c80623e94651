//! The binding's tables, defined once here (or in the core) and exported:
//! the Euler sequences, the batch representations, the option sets of
//! every function that takes options, and the messages. The façade reads
//! them at run time ([`messages`], [`sequence_names`], [`representations`],
//! [`option_sets`]); the TypeScript declarations get the same tables as
//! types (`EulerSequenceName`, `RepresentationName`, one interface per
//! option set), rendered from them at compile time into wasm-bindgen's
//! generated `.d.ts`.

use wasm_bindgen::prelude::*;

use crate::batch::Representation;
use crate::error::MESSAGES;
use crate::euler::{EulerSequence, AXIS_PATTERNS};

/// The batch representations' names, in the order of their codes (see
/// [`representation`]).
pub const REPRESENTATIONS: [&str; 5] = ["quaternion", "euler", "matrix", "axisAngle", "rotationVector"];

/// The representation with code `code` (its place in [`REPRESENTATIONS`]),
/// Euler angles in sequence `seq`.
pub fn representation(code: u32, seq: EulerSequence) -> Option<Representation> {
    Some(match code {
        0 => Representation::Quaternion,
        1 => Representation::Euler(seq),
        2 => Representation::Matrix,
        3 => Representation::AxisAngle,
        4 => Representation::RotationVector,
        _ => return None,
    })
}

/// What an option takes.
#[derive(Clone, Copy)]
pub enum OptionType {
    Boolean,
    /// One of [`EulerSequence::all`]'s names.
    Sequence,
    /// One of [`REPRESENTATIONS`].
    Representation,
    /// `'throw'` or `'nan'`.
    Invalid,
    /// A `Float64Array` for the results.
    Out,
    /// A `Uint8Array` for gimbal-lock flags.
    GimbalLock,
}

impl OptionType {
    /// Its name in [`option_sets`].
    fn name(self) -> &'static str {
        match self {
            OptionType::Boolean => "boolean",
            OptionType::Sequence => "sequence",
            OptionType::Representation => "representation",
            OptionType::Invalid => "invalid",
            OptionType::Out => "out",
            OptionType::GimbalLock => "gimbalLock",
        }
    }

    /// Its TypeScript type.
    #[allow(dead_code)]
    const fn typescript(self) -> &'static str {
        match self {
            OptionType::Boolean => "boolean",
            OptionType::Sequence => "EulerSequenceName",
            OptionType::Representation => "RepresentationName",
            OptionType::Invalid => "'throw' | 'nan'",
            OptionType::Out => "Float64Array",
            OptionType::GimbalLock => "Uint8Array",
        }
    }
}

/// One option: its key, type, whether it must be given, and its doc.
#[derive(Clone, Copy)]
pub struct Opt {
    pub key: &'static str,
    pub kind: OptionType,
    pub required: bool,
    pub doc: &'static str,
}

const fn opt(key: &'static str, kind: OptionType, doc: &'static str) -> Opt {
    Opt {
        key,
        kind,
        required: false,
        doc,
    }
}

const SCALAR_FIRST: Opt = opt(
    "scalarFirst",
    OptionType::Boolean,
    "Quaternions as `[w, x, y, z]` instead of `[x, y, z, w]`. Default false.",
);
const DEGREES: Opt = opt(
    "degrees",
    OptionType::Boolean,
    "Angles in degrees instead of radians. Default false.",
);
const ORTHONORMALIZE: Opt = opt(
    "orthonormalize",
    OptionType::Boolean,
    "Accept any matrix with a positive determinant and use its nearest rotation (the polar factor). Default false.",
);
const FROM: Opt = Opt {
    required: true,
    ..opt("from", OptionType::Representation, "The input's representation.")
};
const TO: Opt = Opt {
    required: true,
    ..opt("to", OptionType::Representation, "The output's representation.")
};
const SEQ: Opt = opt(
    "seq",
    OptionType::Sequence,
    "The Euler sequence of whichever side is `'euler'` (`fromSeq` / `toSeq` override it per side).",
);
const FROM_SEQ: Opt = opt("fromSeq", OptionType::Sequence, "The input's Euler sequence.");
const TO_SEQ: Opt = opt("toSeq", OptionType::Sequence, "The output's Euler sequence.");
const INVALID: Opt = opt(
    "invalid",
    OptionType::Invalid,
    "What an item that cannot be converted does: `'throw'` (default) stops with a RangeError naming the item; `'nan'` writes NaNs for it and goes on.",
);
const OUT: Opt = opt(
    "out",
    OptionType::Out,
    "Write the results here (exactly as many numbers as the results) instead of a new Float64Array.",
);
const GIMBAL_LOCK: Opt = opt(
    "gimbalLock",
    OptionType::GimbalLock,
    "For Euler output: one byte per item, set to 1 where the item is at gimbal lock, else 0.",
);

/// A set of options that some functions take, named as its TypeScript
/// interface.
#[derive(Clone, Copy)]
pub struct OptionSet {
    pub name: &'static str,
    pub doc: &'static str,
    pub options: &'static [Opt],
}

/// Every option set, the only list of option names and types.
pub const OPTION_SETS: &[OptionSet] = &[
    OptionSet {
        name: "QuaternionOptions",
        doc: "Options of functions that read or write quaternions.",
        options: &[SCALAR_FIRST],
    },
    OptionSet {
        name: "AngleOptions",
        doc: "Options of functions that read or write angles.",
        options: &[DEGREES],
    },
    OptionSet {
        name: "MatrixOptions",
        doc: "Options of `Rotation.fromMatrix`.",
        options: &[ORTHONORMALIZE],
    },
    OptionSet {
        name: "ConversionOptions",
        doc: "What a `Batch` converts: from and to which representation, and how.",
        options: &[
            FROM,
            TO,
            SEQ,
            FROM_SEQ,
            TO_SEQ,
            DEGREES,
            SCALAR_FIRST,
            ORTHONORMALIZE,
            INVALID,
        ],
    },
    OptionSet {
        name: "ConvertOptions",
        doc: "What `convert` converts, and where its results go.",
        options: &[
            FROM,
            TO,
            SEQ,
            FROM_SEQ,
            TO_SEQ,
            DEGREES,
            SCALAR_FIRST,
            ORTHONORMALIZE,
            INVALID,
            OUT,
            GIMBAL_LOCK,
        ],
    },
    OptionSet {
        name: "ComposeOptions",
        doc: "Options of `applyRotations` and `composeRotations`.",
        options: &[SCALAR_FIRST, INVALID, OUT],
    },
];

/// Every message as `[id, class, template]` (see
/// [`crate::error::MESSAGES`]).
#[wasm_bindgen]
pub fn messages() -> JsValue {
    let rows: Vec<(&str, &str, &str)> = MESSAGES
        .iter()
        .map(|m| (m.id, m.class.name(), m.template))
        .collect();
    serde_wasm_bindgen::to_value(&rows).unwrap_or(JsValue::UNDEFINED)
}

/// The 24 Euler sequences' names, in the order of their codes.
#[wasm_bindgen]
pub fn sequence_names() -> JsValue {
    let names: Vec<String> = EulerSequence::all().map(EulerSequence::name).collect();
    serde_wasm_bindgen::to_value(&names).unwrap_or(JsValue::UNDEFINED)
}

/// The batch representations as `[name, numbers per item]`, in the order
/// of their codes.
#[wasm_bindgen]
pub fn representations() -> JsValue {
    let seq = EulerSequence::from_valid_axes([0, 1, 2], true);
    let rows: Vec<(&str, u32)> = REPRESENTATIONS
        .iter()
        .zip(0..)
        .filter_map(|(name, code)| Some((*name, representation(code, seq)?.stride() as u32)))
        .collect();
    serde_wasm_bindgen::to_value(&rows).unwrap_or(JsValue::UNDEFINED)
}

/// Every option set as `[name, [[key, type, required], …]]`.
#[wasm_bindgen]
pub fn option_sets() -> JsValue {
    type Row = (&'static str, Vec<(&'static str, &'static str, bool)>);
    let rows: Vec<Row> = OPTION_SETS
        .iter()
        .map(|set| {
            (
                set.name,
                set.options
                    .iter()
                    .map(|o| (o.key, o.kind.name(), o.required))
                    .collect(),
            )
        })
        .collect();
    serde_wasm_bindgen::to_value(&rows).unwrap_or(JsValue::UNDEFINED)
}

// The rendering below runs at compile time, inside the expression that
// wasm-bindgen's `typescript_custom_section` stores; rustc's dead-code lint
// does not see that use.

/// Writes `s` at `at` (when `out` is long enough: counting passes an empty
/// one); returns the position after it.
#[allow(dead_code)]
const fn put(out: &mut [u8], at: usize, s: &str) -> usize {
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if at + i < out.len() {
            out[at + i] = b[i];
        }
        i += 1;
    }
    at + b.len()
}

/// The tables as TypeScript declarations; returns their length in bytes.
#[allow(dead_code)]
const fn render(out: &mut [u8]) -> usize {
    let mut at = put(out, 0, "/** One of the 24 Euler sequences: UPPERCASE intrinsic (body axes), lowercase extrinsic (fixed axes). */\nexport type EulerSequenceName =");
    let mut i = 0;
    while i < 2 * AXIS_PATTERNS.len() {
        let axes = AXIS_PATTERNS[i % AXIS_PATTERNS.len()];
        let letters: &[u8; 3] = if i < AXIS_PATTERNS.len() { b"XYZ" } else { b"xyz" };
        at = put(out, at, if i == 0 { " '" } else { " | '" });
        let mut k = 0;
        while k < 3 {
            if at < out.len() {
                out[at] = letters[axes[k]];
            }
            at += 1;
            k += 1;
        }
        at = put(out, at, "'");
        i += 1;
    }
    at = put(
        out,
        at,
        ";\n/** A batch representation. */\nexport type RepresentationName =",
    );
    let mut r = 0;
    while r < REPRESENTATIONS.len() {
        at = put(out, at, if r == 0 { " '" } else { " | '" });
        at = put(out, at, REPRESENTATIONS[r]);
        at = put(out, at, "'");
        r += 1;
    }
    at = put(out, at, ";\n");
    let mut s = 0;
    while s < OPTION_SETS.len() {
        let set = OPTION_SETS[s];
        at = put(out, at, "/** ");
        at = put(out, at, set.doc);
        at = put(out, at, " */\nexport interface ");
        at = put(out, at, set.name);
        at = put(out, at, " {\n");
        let mut o = 0;
        while o < set.options.len() {
            let opt = set.options[o];
            at = put(out, at, "    /** ");
            at = put(out, at, opt.doc);
            at = put(out, at, " */\n    readonly ");
            at = put(out, at, opt.key);
            at = put(out, at, if opt.required { ": " } else { "?: " });
            at = put(out, at, opt.kind.typescript());
            at = put(out, at, ";\n");
            o += 1;
        }
        at = put(out, at, "}\n");
        s += 1;
    }
    at
}

#[allow(dead_code)]
const TYPES_LEN: usize = render(&mut []);
#[allow(dead_code)]
const TYPES_BYTES: [u8; TYPES_LEN] = {
    let mut out = [0; TYPES_LEN];
    render(&mut out);
    out
};

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = match std::str::from_utf8(&TYPES_BYTES) {
    Ok(s) => s,
    Err(_) => panic!("the rendered declarations are not UTF-8"),
};
