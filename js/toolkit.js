// rotkit's toolkit entry, `rotkit/toolkit`: the whole of the conversions'
// API (js/index.js) and the functions beyond conversion, over a wasm
// module built with the `toolkit` feature. A separate entry so that users
// who only convert download only the conversions.

import './toolkit/options.js';

// The toolkit's types, for `import type { … } from 'rotkit/toolkit'`.
/** @typedef {import('./toolkit/presets.js').Preset} Preset */
/** @typedef {import('./rotkit_raw.js').PresetId} PresetId */
/** @typedef {import('./rotkit_raw.js').EulerPresetId} EulerPresetId */
/** @typedef {import('./rotkit_raw.js').QuaternionPresetId} QuaternionPresetId */
/** @typedef {import('./rotkit_raw.js').WorldPresetId} WorldPresetId */
/** @typedef {import('./toolkit/frames.js').FrameName} FrameName */
/** @typedef {import('./toolkit/conventions.js').ConventionMatch} ConventionMatch */
/** @typedef {import('./toolkit/conventions.js').ExpectedRotation} ExpectedRotation */
/** @typedef {import('./rotkit_raw.js').FindConventionsOptions} FindConventionsOptions */
/** @typedef {import('./toolkit/align.js').Alignment} Alignment */
/** @typedef {import('./toolkit/align.js').VectorsInput} VectorsInput */
/** @typedef {import('./rotkit_raw.js').AlignOptions} AlignOptions */
/** @typedef {import('./rotkit_raw.js').MeanOptions} MeanOptions */
/** @typedef {import('./toolkit/davenport.js').DavenportOrder} DavenportOrder */
/** @typedef {import('./toolkit/davenport.js').DavenportAxesInput} DavenportAxesInput */
/** @typedef {import('./rotkit_raw.js').DavenportArrayOptions} DavenportArrayOptions */
/** @typedef {import('./toolkit/interpolation.js').Times} Times */
/** @typedef {import('./rotkit_raw.js').SplineOptions} SplineOptions */
/** @typedef {import('./rotkit_raw.js').UnwrapEulerOptions} UnwrapEulerOptions */
/** @typedef {import('./rotkit_raw.js').RotationsEulerOptions} RotationsEulerOptions */
/** @typedef {import('./rotkit_raw.js').LookAtOptions} LookAtOptions */
/** @typedef {import('./rotkit_raw.js').LookAxesName} LookAxesName */
/** @typedef {import('./rotkit_raw.js').SignedAxisName} SignedAxisName */
/** @typedef {import('./rotkit_raw.js').PerpendicularAxes} PerpendicularAxes */

export * from './index.js';
export { default } from './index.js';
export { Rotations } from './toolkit/rotations.js';
export { Slerp, RotationSpline } from './toolkit/interpolation.js';
export { fromDavenport, toDavenport, DavenportAxes } from './toolkit/davenport.js';
export { changeFrame, changeFrameVector, changeFrames, changeFrameVectors } from './toolkit/frames.js';
export { presets, preset, fromShownAngles, toShownAngles, readQuaternion, writeQuaternion } from './toolkit/presets.js';
export { lookAt, rotateTowards } from './toolkit/look.js';
export { fromMrp, toMrp, pow } from './toolkit/mrp.js';
export { alignVectors } from './toolkit/align.js';
export { mean } from './toolkit/mean.js';
export { findConventions, eulerSequences, isEulerSequence } from './toolkit/conventions.js';
export { unwrapEuler } from './toolkit/tracks.js';
