//! The toolkit's raw exports behind `alignVectors` and `mean`
//! (src/wasm/toolkit/align.rs, src/wasm/toolkit/mean.rs), called inside
//! wasm as the façade calls them (`wasm-pack test --node -- --features
//! toolkit`): the inputs copied into `Buffers`, the calls (for `mean`, a
//! chunk at a time), the results in the output area and the status,
//! refusals from `take_error` with the façade's parameter names. The values are checked bit for bit against
//! the pure core, which tests/align_vectors.rs and tests/mean.rs check
//! against SciPy; no length or value may panic.
#![cfg(all(target_arch = "wasm32", feature = "toolkit"))]

use rotkit::align::align_vectors;
use rotkit::mean::mean_of_quaternions;
use rotkit::wasm::batch::Buffers;
use rotkit::wasm::toolkit::mean::MeanSums;
use rotkit::wasm::{take_error, FAILED};
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::{bits, number, out, refusal};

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

/// The mean of the `n` quaternions of `q` with `weights`, as the façade
/// streams them: `chunk` items at a time through one set of buffers.
fn streamed_mean(q: &[f64], scalar_first: bool, weights: Option<&[f64]>, chunk: usize) -> i32 {
    let n = q.len() / 4;
    let nw = weights.map_or(0, <[f64]>::len);
    let Some(mut sums) = MeanSums::start(n, nw, weights.is_some()) else {
        return FAILED;
    };
    let mut b = Buffers::allocate(5 * chunk, 0, 0).unwrap();
    if let Some(w) = weights {
        for w in w.chunks(chunk) {
            b.input().subarray(0, w.len() as u32).copy_from(w);
            if sums.weigh(&mut b, w.len()) != 0 {
                return FAILED;
            }
        }
        if sums.scale_weights() != 0 {
            return FAILED;
        }
    }
    for (i, q) in q.chunks(4 * chunk).enumerate() {
        let k = q.len() / 4;
        let mut input = q.to_vec();
        input.extend(weights.map_or(&[][..], |w| &w[i * chunk..i * chunk + k]));
        b.input().subarray(0, input.len() as u32).copy_from(&input);
        if sums.add(&mut b, k) != 0 {
            return FAILED;
        }
    }
    sums.mean(scalar_first)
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
                // Chunks of an even number of items give the core's bits.
                for chunk in [2, 4, 6] {
                    assert_eq!(streamed_mean(&q[..4 * n], scalar_first, weights, chunk), 0);
                    assert_eq!(
                        bits(&out::<4>()),
                        bits(&want.to_quaternion(false)),
                        "{n} {scalar_first} {chunk}"
                    );
                }
            }
        }
    }
    assert!(take_error().is_undefined());
}

#[test]
fn mean_refusals_name_the_facade_parameters() {
    let one = [0.0, 0.0, 0.0, 1.0];
    assert!(MeanSums::start(0, 0, false).is_none());
    refusal("empty", "rotations");
    // An item's refusal keeps the core's name for it, with its index in
    // the chunk added (the façade names `rotations` and the whole index).
    assert_eq!(streamed_mean(&[one, [0.0; 4]].concat(), false, None, 2), FAILED);
    assert_eq!(number(&refusal("zeroNorm", "q"), "item"), 1.0);
    assert!(MeanSums::start(1, 2, true).is_none());
    refusal("length", "opts.weights");
    assert_eq!(streamed_mean(&one, false, Some(&[-1.0]), 2), FAILED);
    refusal("invalidWeight", "opts.weights");
    assert_eq!(
        streamed_mean(&[one, one].concat(), false, Some(&[0.0, 0.0]), 1),
        FAILED
    );
    refusal("zeroWeights", "opts.weights");
    // A bad item in a later chunk, and the odd item out.
    let mut long = [one; 7].concat();
    long[26] = f64::NAN;
    assert_eq!(streamed_mean(&long, false, None, 2), FAILED);
    assert_eq!(number(&refusal("nonFinite", "q"), "item"), 0.0);
    // Counts past the buffers are refused, never read.
    let mut sums = MeanSums::start(1, 0, false).unwrap();
    let mut b = buffers(&one);
    assert_eq!(sums.add(&mut b, 2), FAILED);
    refusal("length", "input");
    assert_eq!(sums.add(&mut b, usize::MAX / 4 + 1), FAILED);
    refusal("length", "input");
    let mut weighted = MeanSums::start(1, 1, true).unwrap();
    assert_eq!(weighted.weigh(&mut b, 5), FAILED);
    refusal("length", "input");
    assert_eq!(weighted.add(&mut b, 1), FAILED);
    refusal("length", "input");
}
