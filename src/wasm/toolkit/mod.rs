//! The toolkit's raw exports (the `toolkit` feature, which the npm
//! package's `rotkit/toolkit` entry is built with), one module per concern,
//! under the protocol of [`super`]: numbers in, the output area or batch
//! buffers out, a status, and the refusal from [`super::take_error`].

pub mod align;
pub mod convention_finder;
pub mod davenport;
pub mod euler_track;
pub mod frames;
pub mod interpolation;
pub mod look;
pub mod mean;
pub mod mrp;
pub mod presets;
pub mod rotations;

use super::tables::{opt, Opt, OptionSet, OptionType, DEGREES, OUT, SCALAR_FIRST};

/// The toolkit's option sets, after the conversions' in
/// [`super::tables::OPTION_SETS`] (rendered into the same JSON and
/// TypeScript).
pub const OPTION_SETS: &[OptionSet] = &[
    OptionSet {
    name: "SplineOptions",
    doc: "Options of `new RotationSpline`.",
    options: &[opt(
        "maxIterations",
        OptionType::Iterations,
        "How many times at most the spline's angular rates are solved for, a whole number from 0 to 1000. \
         Default 10, SciPy's: often too few for large steps (`converged` is then false and the angular \
         acceleration jumps at keyframes); more iterations stop as soon as the rates meet SciPy's tolerance \
         (in radians per longest gap between keyframes, whatever the unit of time).",
    )],
},
    OptionSet {
        name: "UnwrapEulerOptions",
        doc: "Options of `unwrapEuler`.",
        options: &[DEGREES, OUT],
    },
    OptionSet {
        name: "RotationsEulerOptions",
        doc: "Options of `Rotations.prototype.toEuler`.",
        options: &[
            DEGREES,
            opt(
                "continuous",
                OptionType::Boolean,
                "Unwrap the angles along the set as a motion track (`unwrapEuler`): each rotation's triple is the one closest to the one before, so that outer angles run on past ±180° and a Tait-Bryan middle angle past ±90°, instead of each rotation's canonical angles. Default false.",
            ),
        ],
    },
    OptionSet {
    name: "DavenportArrayOptions",
    doc: "Options of `DavenportAxes.prototype.quaternionsFromAngles` and `anglesFromQuaternions`.",
    options: &[DEGREES, SCALAR_FIRST],
},
    look::OPTION_SETS[0],
    look::OPTION_SETS[1],
    OptionSet {
        name: "AlignOptions",
        doc: "Options of `alignVectors`.",
        options: &[opt(
            "weights",
            OptionType::Weights,
            "One weight per pair, each ≥ 0 (at most one `Infinity`: that pair is matched exactly in direction). Default: all 1.",
        )],
    },
    OptionSet {
        name: "MeanOptions",
        doc: "Options of `mean` and `Rotations.prototype.mean`.",
        options: &[MEAN_WEIGHTS, SCALAR_FIRST_OF_QUATERNIONS],
    },
    OptionSet {
    name: "FindConventionsOptions",
    doc: "How `findConventions` reads the printed numbers: the decimals they were rounded to (default: exact), and the tool's own arithmetic error.",
    options: &[
        opt(
            "decimals",
            OptionType::Decimals,
            "Decimals both the angles and the quaternion or matrix were printed with (0 to 20). Default: exact numbers.",
        ),
        opt(
            "angleDecimals",
            OptionType::Decimals,
            "Decimals the angles were printed with, in their own unit (0 to 20); overrides `decimals`.",
        ),
        opt(
            "expectedDecimals",
            OptionType::Decimals,
            "Decimals the quaternion or matrix components were printed with (0 to 20); overrides `decimals`.",
        ),
        opt(
            "floor",
            OptionType::NonNegative,
            "Radians added to every tolerance for errors other than the printing's: the tool's own arithmetic. \
             A finite number ≥ 0. Default 1e-9, far below any printed digit; for a tool that computes in float32 \
             (DirectXMath, Unity, anything in a Float32Array) pass 1e-6 or so, or its last digits match nothing.",
        ),
    ],
},
];

const MEAN_WEIGHTS: Opt = opt(
    "weights",
    OptionType::Weights,
    "One weight per rotation, each finite and ≥ 0, not all 0. Default: all 1.",
);
const SCALAR_FIRST_OF_QUATERNIONS: Opt = Opt {
    doc: "Only for quaternions in a Float64Array or Float32Array: they are `[w, x, y, z]` instead of `[x, y, z, w]`. Default false.",
    ..SCALAR_FIRST
};
