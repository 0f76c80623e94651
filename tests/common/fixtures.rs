//! The SciPy fixtures, read from `tests/fixtures`.

use rotkit::Rotation;
use serde_json::Value;

/// The fixture `tests/fixtures/{name}.json` (written by
/// `scripts/fixtures/{name}.py` from SciPy), parsed.
pub fn fixture(name: &str) -> serde_json::Value {
    let path = format!("{}/tests/fixtures/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The cases of fixture `name`, checked to be SciPy 1.17's.
pub fn scipy_cases(name: &str) -> Vec<Value> {
    let v = fixture(name);
    assert!(
        v["scipy"].as_str().unwrap().starts_with("1.17"),
        "{name}: {}",
        v["scipy"]
    );
    v["cases"].as_array().unwrap().clone()
}

/// A JSON array of numbers.
pub fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// A JSON array of quaternions `[x, y, z, w]` (SciPy's order), as rotations.
pub fn quats(v: &Value) -> Vec<Rotation> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|q| {
            let q = numbers(q);
            Rotation::from_quaternion([q[0], q[1], q[2], q[3]], false).unwrap()
        })
        .collect()
}
