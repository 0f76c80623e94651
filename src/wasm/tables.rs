//! The binding's tables, defined once here (or in the core) and exported:
//! the Euler sequences, the batch representations, the option sets of
//! every function that takes options, and the messages. Both forms are
//! rendered from them at compile time: the JSON the façade reads once at
//! run time ([`tables`]), and the TypeScript declarations
//! (`EulerSequenceName`, `RepresentationName`, one interface per option
//! set) in wasm-bindgen's generated `.d.ts`.
//!
//! Why rendered at compile time rather than serialized at run time with
//! serde-wasm-bindgen: the serializers for these nested tables were 5.4 KB
//! of wasm code, the rendered JSON is 3 KB of data that gzip halves.

use wasm_bindgen::prelude::*;

use crate::batch::Representation;
use crate::error::MESSAGES;
use crate::euler::{EulerSequence, AXIS_PATTERNS};

/// The batch representations' names, in the order of their codes (see
/// [`representation`]).
pub const REPRESENTATIONS: [&str; 5] = ["quaternion", "euler", "matrix", "axisAngle", "rotationVector"];

/// The representation with code `code` (its place in [`REPRESENTATIONS`]),
/// Euler angles in sequence `seq`.
pub const fn representation(code: u32, seq: EulerSequence) -> Option<Representation> {
    match code {
        0 => Some(Representation::Quaternion),
        1 => Some(Representation::Euler(seq)),
        2 => Some(Representation::Matrix),
        3 => Some(Representation::AxisAngle),
        4 => Some(Representation::RotationVector),
        _ => None,
    }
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
    /// A whole number from 0 to 2^53 − 1.
    Seed,
    /// A whole number of iterations, from 0 to 1000 (the toolkit's).
    #[cfg_attr(not(feature = "toolkit"), allow(dead_code))]
    Iterations,
    /// A signed coordinate axis, `'+X'` … `'-Z'` (the toolkit's
    /// `toolkit::look::AXES`).
    #[cfg_attr(not(feature = "toolkit"), allow(dead_code))]
    SignedAxis,
    /// A preset of body axes for `lookAt` (`toolkit::look::PRESETS`), or
    /// a `LookAxesPair` object.
    #[cfg_attr(not(feature = "toolkit"), allow(dead_code))]
    LookAxes,
    /// Numbers, one per item: an array, a Float64Array or a Float32Array
    /// (read by the function that takes them).
    #[cfg_attr(not(feature = "toolkit"), allow(dead_code))]
    Weights,
    /// A count of decimals: a whole number from 0 to 20.
    #[cfg_attr(not(feature = "toolkit"), allow(dead_code))]
    Decimals,
    /// A finite number ≥ 0 (the convention finder's floor, in radians).
    #[cfg_attr(not(feature = "toolkit"), allow(dead_code))]
    NonNegative,
}

impl OptionType {
    /// Its name in [`tables`].
    const fn name(self) -> &'static str {
        match self {
            OptionType::Boolean => "boolean",
            OptionType::Sequence => "sequence",
            OptionType::Representation => "representation",
            OptionType::Invalid => "invalid",
            OptionType::Out => "out",
            OptionType::GimbalLock => "gimbalLock",
            OptionType::Seed => "seed",
            OptionType::Iterations => "iterations",
            OptionType::SignedAxis => "signedAxis",
            OptionType::LookAxes => "lookAxes",
            OptionType::Weights => "weights",
            OptionType::Decimals => "decimals",
            OptionType::NonNegative => "nonNegative",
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
            OptionType::Seed => "number",
            OptionType::Iterations => "number",
            OptionType::SignedAxis => "SignedAxisName",
            OptionType::LookAxes => "LookAxesName | PerpendicularAxes",
            OptionType::Weights => "readonly number[] | Float64Array | Float32Array",
            OptionType::Decimals => "number",
            OptionType::NonNegative => "number",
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

pub(crate) const fn opt(key: &'static str, kind: OptionType, doc: &'static str) -> Opt {
    Opt {
        key,
        kind,
        required: false,
        doc,
    }
}

pub(crate) const SCALAR_FIRST: Opt = opt(
    "scalarFirst",
    OptionType::Boolean,
    "Quaternions as `[w, x, y, z]` instead of `[x, y, z, w]`. Default false.",
);
pub(crate) const DEGREES: Opt = opt(
    "degrees",
    OptionType::Boolean,
    "Angles in degrees instead of radians. Default false.",
);
const ORTHONORMALIZE: Opt = opt(
    "orthonormalize",
    OptionType::Boolean,
    "Accept any matrix with a positive determinant and use its nearest rotation (the polar factor), also for one orthonormal to rounding, which is otherwise read as it is (within 1.1e-15 rad of its nearest rotation; about 4e-16 with this). Default false.",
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
    "The Euler sequence of each `'euler'` side without its own `fromSeq` / `toSeq`; given with those for every Euler side, it would do nothing and is a TypeError.",
);
const FROM_SEQ: Opt = opt("fromSeq", OptionType::Sequence, "The input's Euler sequence.");
const TO_SEQ: Opt = opt("toSeq", OptionType::Sequence, "The output's Euler sequence.");
const INVALID: Opt = opt(
    "invalid",
    OptionType::Invalid,
    "What an item that cannot be converted does: `'throw'` (default) stops with a RangeError naming the item; `'nan'` writes NaNs for it and goes on.",
);
pub(crate) const OUT: Opt = opt(
    "out",
    OptionType::Out,
    "Write the results here (exactly as many numbers as the results) instead of a new Float64Array.",
);
const GIMBAL_LOCK: Opt = opt(
    "gimbalLock",
    OptionType::GimbalLock,
    "For Euler output: one byte per item, set to 1 where the item is at gimbal lock, else 0.",
);

const SEED: Opt = opt(
    "seed",
    OptionType::Seed,
    "The generator's seed, a whole number from 0 to 2^53 − 1: the same seed gives the same rotations everywhere (SplitMix64). Default: a random one.",
);

/// A set of options that some functions take, named as its TypeScript
/// interface.
#[derive(Clone, Copy)]
pub struct OptionSet {
    pub name: &'static str,
    pub doc: &'static str,
    pub options: &'static [Opt],
}

/// The conversions' option sets.
const CORE_OPTION_SETS: &[OptionSet] = &[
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
        name: "RandomOptions",
        doc: "Options of `Rotation.random`.",
        options: &[SEED],
    },
    OptionSet {
        name: "RandomQuaternionsOptions",
        doc: "Options of `randomQuaternions`.",
        options: &[SEED, SCALAR_FIRST],
    },
    OptionSet {
        name: "ComposeOptions",
        doc: "Options of `applyRotations` and `composeRotations`.",
        options: &[SCALAR_FIRST, INVALID, OUT],
    },
];

/// The toolkit's option sets (the `toolkit` feature; none without it).
#[cfg(feature = "toolkit")]
const TOOLKIT_OPTION_SETS: &[OptionSet] = super::toolkit::OPTION_SETS;
#[cfg(not(feature = "toolkit"))]
const TOOLKIT_OPTION_SETS: &[OptionSet] = &[];

/// Every option set, the only list of option names and types: the
/// conversions', then the toolkit's.
pub const OPTION_SETS: &[OptionSet] = &joined::<{ CORE_OPTION_SETS.len() + TOOLKIT_OPTION_SETS.len() }>();

const fn joined<const N: usize>() -> [OptionSet; N] {
    let mut out = [CORE_OPTION_SETS[0]; N];
    let mut i = 0;
    while i < N {
        out[i] = if i < CORE_OPTION_SETS.len() {
            CORE_OPTION_SETS[i]
        } else {
            TOOLKIT_OPTION_SETS[i - CORE_OPTION_SETS.len()]
        };
        i += 1;
    }
    out
}

/// The tables as JSON, read once by the façade:
/// `{ "representations": [[name, numbers per item], …], "optionSets":
/// [[name, [[key, type, required], …]], …], "messages": [[id, class,
/// template], …] }`, representations in the order of their codes.
#[wasm_bindgen]
pub fn tables() -> JsValue {
    JsValue::from_str(TABLES)
}

/// The name of the Euler sequence with code `code` (its place in
/// [`EulerSequence::all`], as [`super::parse_sequence`] returns it), or
/// `undefined` past the last (23): the list of the 24 names, for the
/// toolkit's `eulerSequences()`.
#[cfg(feature = "toolkit")]
#[wasm_bindgen]
pub fn euler_sequence_name(code: u32) -> Option<String> {
    EulerSequence::from_index(code as usize).map(EulerSequence::name)
}

// The rendering below runs at compile time (the TypeScript inside the
// expression that wasm-bindgen's `typescript_custom_section` stores, whose
// use rustc's dead-code lint does not see).

/// Writes `s` at `at` (when `out` is long enough: counting passes an empty
/// one); returns the position after it.
pub(crate) const fn put(out: &mut [u8], at: usize, s: &str) -> usize {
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

/// Writes `'s'` as a member of a TypeScript union of string literals,
/// after ` |` unless it is the `first`.
pub(crate) const fn put_literal(out: &mut [u8], at: usize, first: bool, s: &str) -> usize {
    let at = put(out, at, if first { " '" } else { " | '" });
    let at = put(out, at, s);
    put(out, at, "'")
}

/// Writes `s` as a JSON string (quoted, `"` and `\\` escaped).
const fn put_json(out: &mut [u8], at: usize, s: &str) -> usize {
    let b = s.as_bytes();
    let mut at = put(out, at, "\"");
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'"' || b[i] == b'\\' {
            at = put(out, at, "\\");
        }
        if at < out.len() {
            out[at] = b[i];
        }
        at += 1;
        i += 1;
    }
    put(out, at, "\"")
}

/// Writes the sequence with code `i`'s name (its letters).
const fn put_sequence(out: &mut [u8], mut at: usize, i: usize) -> usize {
    let axes = AXIS_PATTERNS[i % AXIS_PATTERNS.len()];
    let letters: &[u8; 3] = if i < AXIS_PATTERNS.len() { b"XYZ" } else { b"xyz" };
    let mut k = 0;
    while k < 3 {
        if at < out.len() {
            out[at] = letters[axes[k]];
        }
        at += 1;
        k += 1;
    }
    at
}

/// The tables as JSON (see [`tables`]); returns their length in bytes.
const fn render_json(out: &mut [u8]) -> usize {
    let mut at = put(out, 0, "{\"representations\":[");
    let seq = EulerSequence::from_valid_axes([0, 1, 2], true);
    let mut r = 0;
    while r < REPRESENTATIONS.len() {
        at = put(out, at, if r == 0 { "[" } else { ",[" });
        at = put_json(out, at, REPRESENTATIONS[r]);
        at = put(out, at, ",");
        let stride = match representation(r as u32, seq) {
            Some(rep) => rep.stride(),
            None => 0,
        };
        at = put(
            out,
            at,
            ["0", "1", "2", "3", "4", "5", "6", "7", "8", "9"][stride % 10],
        );
        at = put(out, at, "]");
        r += 1;
    }
    at = put(out, at, "],\"optionSets\":[");
    let mut s = 0;
    while s < OPTION_SETS.len() {
        let set = OPTION_SETS[s];
        at = put(out, at, if s == 0 { "[" } else { ",[" });
        at = put_json(out, at, set.name);
        at = put(out, at, ",[");
        let mut o = 0;
        while o < set.options.len() {
            let opt = set.options[o];
            at = put(out, at, if o == 0 { "[" } else { ",[" });
            at = put_json(out, at, opt.key);
            at = put(out, at, ",");
            at = put_json(out, at, opt.kind.name());
            at = put(out, at, if opt.required { ",true]" } else { ",false]" });
            o += 1;
        }
        at = put(out, at, "]]");
        s += 1;
    }
    at = put(out, at, "],\"messages\":[");
    let mut m = built_message(0);
    while m < MESSAGES.len() {
        let msg = MESSAGES[m];
        at = put(out, at, if m == built_message(0) { "[" } else { ",[" });
        m = built_message(m + 1);
        at = put_json(out, at, msg.id);
        at = put(out, at, ",");
        at = put_json(out, at, msg.class.name());
        at = put(out, at, ",");
        at = put_json(out, at, msg.template);
        at = put(out, at, "]");
    }
    put(out, at, "]}")
}

/// The index of the first of [`MESSAGES`] at or after `m` that this build
/// has (the conversions' leaves the toolkit's out), or its length.
const fn built_message(mut m: usize) -> usize {
    while m < MESSAGES.len() && MESSAGES[m].toolkit && !cfg!(feature = "toolkit") {
        m += 1;
    }
    m
}

/// The tables as TypeScript declarations; returns their length in bytes.
#[allow(dead_code)]
const fn render(out: &mut [u8]) -> usize {
    let mut at = put(out, 0, "/** One of the 24 Euler sequences: UPPERCASE intrinsic (body axes), lowercase extrinsic (fixed axes). */\nexport type EulerSequenceName =");
    let mut i = 0;
    while i < 2 * AXIS_PATTERNS.len() {
        at = put(out, at, if i == 0 { " '" } else { " | '" });
        at = put_sequence(out, at, i);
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
        at = put_literal(out, at, r == 0, REPRESENTATIONS[r]);
        r += 1;
    }
    at = put(
        out,
        at,
        ";\n/** The ids of the core's messages, what an error it refuses with gives as its `kind`. */\nexport type ErrorKind =",
    );
    let mut m = built_message(0);
    while m < MESSAGES.len() {
        at = put_literal(out, at, m == built_message(0), MESSAGES[m].id);
        m = built_message(m + 1);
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

/// A `&'static str` rendered at compile time by `$render`, which writes
/// into the buffer it is given (none, to count) and returns the length.
/// The pieces are whole `&str`s, so the bytes are UTF-8; the assertion
/// checks it when compiling.
macro_rules! rendered {
    ($render:ident) => {{
        const LEN: usize = $render(&mut []);
        const BYTES: [u8; LEN] = {
            let mut out = [0; LEN];
            $render(&mut out);
            out
        };
        const _: () = assert!(std::str::from_utf8(&BYTES).is_ok());
        match std::str::from_utf8(&BYTES) {
            Ok(s) => s,
            Err(_) => "",
        }
    }};
}
#[cfg_attr(not(feature = "toolkit"), allow(unused_imports))]
pub(crate) use rendered;

/// [`tables`]' JSON.
const TABLES: &str = rendered!(render_json);

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = rendered!(render);
