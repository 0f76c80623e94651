//! The toolkit's raw exports behind `alignVectors` and `mean`
//! (src/wasm/toolkit/align.rs, src/wasm/toolkit/mean.rs), called inside
//! wasm as the façade calls them (`wasm-pack test --node -- --features
//! toolkit`): the inputs copied into `Buffers`, one call, the results in
//! the output area and the status, refusals from `take_error` with the
//! façade's parameter names. The values are checked bit for bit against
//! the pure core, which tests/align_vectors.rs and tests/mean.rs check
//! against SciPy; no length or value may panic.
#![cfg(all(target_arch = "wasm32", feature = "toolkit"))]

use rotkit::align::align_vectors;
use rotkit::mean::mean_of_quaternions;
use rotkit::wasm::batch::Buffers;
use rotkit::wasm::{take_error, FAILED};
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::{bits, out, refusal};

/// Buffers holding `input`, as the façade fills them.
fn buffers(input: &[f64]) -> Buffers {
    let mut b = Buffers::allocate(input.len(), 0, 0).unwrap();
    b.input().copy_from(input);
    b
}

/// A case: the `a` and `b` vectors and the weights.
type Case<'a> = (&'a [[f64; 3]], &'a [[f64; 3]], Option<&'a [f64]>);

fn flat(v: &[[f64; 3]]) -> Vec<f64> {
    v.iter().flatten().copied().collect()
}

#[test]
fn align_vectors_passes_the_core_through() {
    let a = [[0.0, 1.0, 0.0], [0.0, 1.0, 1.0], [0.0, 1.0, 1.0]];
    let b = [[1.0, 0.0, 0.0], [1.0, 1.1, 0.0], [1.0, 0.9, 0.0]];
    let cases: [Case; 5] = [
        (&a, &b, None),
        (&a, &b, Some(&[1.0, 2.0, 0.5])),
        (&a[..1], &b[..1], None),
        (&a[..2], &b[..2], Some(&[f64::INFINITY, 1.0])),
        // Collinear: not unique, no sensitivity.
        (
            &[[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
            &[[0.0, 1.0, 0.0], [0.0, 3.0, 0.0]],
            None,
        ),
    ];
    for (a, b, w) in cases {
        let want = align_vectors(a, b, w).unwrap();
        let mut input = flat(a);
        input.extend(flat(b));
        input.extend(w.unwrap_or(&[]));
        let mut buf = buffers(&input);
        let status = buf.align_vectors(a.len(), b.len(), w.map_or(0, <[f64]>::len), w.is_some());
        assert_eq!(
            status,
            i32::from(want.unique) | (i32::from(want.sensitivity.is_some()) << 1)
        );
        let got: [f64; 14] = out();
        assert_eq!(bits(&got[..4]), bits(&want.rotation.to_quaternion(false)));
        assert_eq!(got[4].to_bits(), want.rssd.to_bits());
        match want.sensitivity {
            Some(s) => assert_eq!(bits(&got[5..]), bits(&s)),
            None => assert!(got[5..].iter().all(|x| x.is_nan())),
        }
    }
    assert!(take_error().is_undefined());
}

#[test]
fn align_vectors_refusals_name_the_facade_parameters() {
    let mut b = buffers(&[
        1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, -1.0,
    ]);
    assert_eq!(b.align_vectors(0, 0, 0, false), FAILED);
    refusal("empty", "a");
    assert_eq!(b.align_vectors(2, 1, 0, false), FAILED);
    refusal("length", "b");
    assert_eq!(b.align_vectors(2, 2, 1, true), FAILED);
    refusal("length", "opts.weights");
    assert_eq!(b.align_vectors(2, 2, 2, true), FAILED);
    refusal("invalidWeight", "opts.weights");
    // More numbers than the buffer holds: a length refusal, never a panic.
    assert_eq!(b.align_vectors(usize::MAX, usize::MAX, usize::MAX, true), FAILED);
    refusal("length", "input");
    assert_eq!(b.align_vectors(3, 2, 0, false), FAILED);
    refusal("length", "input");
    let mut inf = buffers(&[
        1.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        1.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        f64::INFINITY,
        f64::INFINITY,
    ]);
    assert_eq!(inf.align_vectors(2, 2, 2, true), FAILED);
    refusal("infiniteWeights", "opts.weights");
    let mut zero = buffers(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    assert_eq!(zero.align_vectors(1, 1, 0, false), FAILED);
    refusal("zeroNorm", "a");
    let mut nan = buffers(&[f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0]);
    assert_eq!(nan.align_vectors(1, 1, 0, false), FAILED);
    refusal("nonFinite", "a");
}

#[test]
fn mean_passes_the_core_through() {
    let q = [
        0.0, 0.0, 0.3, 0.9, 0.1, -0.2, 0.0, 1.0, 0.0, 0.0, -2.0, -2.0, 0.5, 0.5, 0.5, 0.5, 0.0, 1.0, 0.0, 0.1,
    ];
    let w = [1.0, 2.0, 0.5, 0.0, 3.0];
    for n in 1..=5 {
        for scalar_first in [false, true] {
            for weights in [None, Some(&w[..n])] {
                let want = mean_of_quaternions(&q[..4 * n], scalar_first, weights).unwrap();
                let mut input = q[..4 * n].to_vec();
                input.extend(weights.unwrap_or(&[]));
                let mut b = buffers(&input);
                assert_eq!(b.mean_of_quaternions(n, n, scalar_first, weights.is_some()), 0);
                assert_eq!(
                    bits(&out::<4>()),
                    bits(&want.to_quaternion(false)),
                    "{n} {scalar_first}"
                );
            }
        }
    }
    assert!(take_error().is_undefined());
}

#[test]
fn mean_refusals_name_the_facade_parameters() {
    let mut b = buffers(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, -1.0]);
    assert_eq!(b.mean_of_quaternions(0, 0, false, false), FAILED);
    refusal("empty", "rotations");
    assert_eq!(b.mean_of_quaternions(2, 0, false, false), FAILED);
    refusal("zeroNorm", "rotations");
    assert_eq!(b.mean_of_quaternions(1, 2, false, true), FAILED);
    refusal("length", "opts.weights");
    let mut w = buffers(&[0.0, 0.0, 0.0, 1.0, -1.0]);
    assert_eq!(w.mean_of_quaternions(1, 1, false, true), FAILED);
    refusal("invalidWeight", "opts.weights");
    let mut z = buffers(&[0.0, 0.0, 0.0, 1.0, 0.0]);
    assert_eq!(z.mean_of_quaternions(1, 1, false, true), FAILED);
    refusal("zeroWeights", "opts.weights");
    let mut nan = buffers(&[0.0, f64::NAN, 0.0, 1.0]);
    assert_eq!(nan.mean_of_quaternions(1, 0, false, false), FAILED);
    refusal("nonFinite", "rotations");
    assert_eq!(
        nan.mean_of_quaternions(usize::MAX, usize::MAX, true, true),
        FAILED
    );
    refusal("length", "input");
    assert_eq!(
        nan.mean_of_quaternions(usize::MAX / 4 + 1, 0, false, false),
        FAILED
    );
    refusal("length", "input");
}
