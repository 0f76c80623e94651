// rotkit's toolkit entry, `rotkit/toolkit`: the whole of the conversions'
// API (js/index.js) and the functions beyond conversion, over a wasm
// module built with the `toolkit` feature. A separate entry so that users
// who only convert download only the conversions.

import './toolkit/options.js';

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
export { findConventions, eulerSequences } from './toolkit/conventions.js';
