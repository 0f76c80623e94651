//! Which convention printed these numbers? Given three Euler angles as a
//! tool showed them and the quaternion or matrix it showed for them,
//! [`find_conventions`] lists every convention that turns the one into the
//! other, within what the rounding of the printed digits can explain.
//!
//! A convention ([`Interpretation`]) is: one of the 24 Euler sequences; the
//! order the three angles were shown in (ROS prints roll, pitch, yaw for
//! the sequence `ZYX`, whose sequence order is yaw, pitch, roll); degrees or
//! radians; how the expected numbers are laid out (quaternion `[x, y, z, w]`
//! or `[w, x, y, z]`, matrix or its transpose); active or passive (the
//! passive rotation is the inverse); and whether all three angles are
//! negated (the tool's numbers are rotkit's for `−angles`). That is 24 · 6 ·
//! 2 · 2 · 2 · 2 = 2304 conventions. Negated angles are not a left-handed
//! tool's: Unity, DirectXMath and Babylon.js compute with the standard
//! formulas on their own axes' numbers, so their numbers are rotkit's for
//! the angles as shown (found with `angles_negated: false`); that these
//! numbers turn by the left-hand rule in their worlds is a matter of axes,
//! which [`crate::frame::change_frame`] handles (see [`crate::presets`]). A tool
//! that negates only some of its angles, as Unreal Engine's `FRotator`
//! does (pitch and roll), is none of them and is never found; read its
//! angles with [`Preset::rotation_from_shown_angles`].
//!
//! Many of them are the same function of the printed numbers, for every
//! input, and are reported as one group ([`Interpretation::group`]):
//!
//! * intrinsic `ABC` with `[a, b, c]` is extrinsic `cba` with `[c, b, a]`
//!   (the same turns described from the other frame);
//! * passive intrinsic `ABC` is `(R_A(a) R_B(b) R_C(c))⁻¹ =
//!   R_C(−c) R_B(−b) R_A(−a)`, which is extrinsic `abc` of the negated
//!   angles in the same order — so passive + intrinsic ≡ negated +
//!   extrinsic, same axes, and vice versa;
//! * for a matrix, reading the transpose is reading the inverse: transposed
//!   ≡ passive.
//!
//! These generate groups of 4 conventions for quaternion input (576
//! distinct functions) and of 8 for matrix input (288); no two groups are
//! the same function (tests/convention_finder.rs checks both claims by
//! evaluating all 2304 on random input). Only one member of each group is
//! evaluated. Groups that match only for this particular input (a
//! coincidence, typical of angles that are 0 or of a single-axis rotation)
//! are distinct groups: when more than one group matches, every result has
//! [`Interpretation::ambiguous`] set.

use std::f64::consts::PI;

use crate::error::{ensure_finite, Error};
use crate::euler::{from_euler_in, EulerSequence};
use crate::matrix::{analyze_matrix, from_matrix, ORTHONORMALITY_TOLERANCE};
use crate::presets::{AngleUnit, MatrixLayout, Preset, QuaternionOrder, PRESETS};
use crate::rotation::Rotation;

/// What the tool printed for the rotation.
///
/// See [`find_conventions`] and [`Interpretation::rotation`] for examples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Expected {
    /// Four numbers, order unknown: both `[x, y, z, w]` and `[w, x, y, z]`
    /// are tried. Need not be unit (it is normalized) or canonical.
    Quaternion([f64; 4]),
    /// Four numbers in a known order: `[w, x, y, z]` if `scalar_first`,
    /// else `[x, y, z, w]`.
    QuaternionOrdered { q: [f64; 4], scalar_first: bool },
    /// Nine numbers, row-major; both the matrix (column vectors, `v' = R v`)
    /// and its transpose (row vectors, a column-vector matrix printed column
    /// by column, or a passive tool) are tried.
    Matrix([f64; 9]),
}

/// How the expected numbers are read.
///
/// See [`Interpretation::presets`] for an example.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Layout {
    /// Quaternion `[x, y, z, w]`.
    Xyzw,
    /// Quaternion `[w, x, y, z]`.
    Wxyz,
    /// Matrix for column vectors, row-major.
    Matrix,
    /// The transpose: matrix for row vectors (`v' = v R`), row-major.
    MatrixTransposed,
}

impl From<MatrixLayout> for Layout {
    /// The layout a tool's printed matrix is read with.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{presets, Layout};
    /// let dx = presets::find("directx-math").unwrap().matrix.unwrap();
    /// assert_eq!(Layout::from(dx.layout), Layout::MatrixTransposed);
    /// ```
    fn from(l: MatrixLayout) -> Self {
        match l {
            MatrixLayout::Matrix => Layout::Matrix,
            MatrixLayout::Transposed => Layout::MatrixTransposed,
        }
    }
}

/// How exact the printed numbers are.
///
/// See [`FinderOptions::decimals`] for an example.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinderOptions {
    /// Decimals the angles were printed with (in their own unit); `None`
    /// for exact angles.
    pub angle_decimals: Option<u32>,
    /// Decimals the quaternion or matrix components were printed with;
    /// `None` for exact ones.
    pub expected_decimals: Option<u32>,
    /// Radians added to every bound, for errors other than the printing's
    /// (the tool's own float arithmetic: 1e-6 covers a float32 tool).
    /// Default [`FinderOptions::DEFAULT_FLOOR`]; negative counts as 0.
    pub floor: f64,
}

impl FinderOptions {
    /// The default floor, 1e-9 rad: far above f64 rounding, far below any
    /// printed digit.
    pub const DEFAULT_FLOOR: f64 = 1e-9;

    /// Angles and components both printed with `d` decimals.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::FinderOptions;
    /// let o = FinderOptions::decimals(3);
    /// assert_eq!((o.angle_decimals, o.expected_decimals, o.floor), (Some(3), Some(3), 1e-9));
    /// ```
    #[must_use]
    pub fn decimals(d: u32) -> Self {
        FinderOptions {
            angle_decimals: Some(d),
            expected_decimals: Some(d),
            floor: Self::DEFAULT_FLOOR,
        }
    }
}

impl Default for FinderOptions {
    /// Exact numbers (no decimals), the default floor.
    fn default() -> Self {
        FinderOptions {
            angle_decimals: None,
            expected_decimals: None,
            floor: Self::DEFAULT_FLOOR,
        }
    }
}

/// One convention that explains the printed numbers. The fields before
/// `residual` are what a tool preset would match.
///
/// See [`Interpretation::rotation`] and [`Interpretation::presets`] for
/// examples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interpretation {
    /// The Euler sequence.
    pub sequence: EulerSequence,
    /// `shown_order[k]` is the place in `sequence` (0, 1, 2) of the `k`-th
    /// angle shown: `[0, 1, 2]` for angles in sequence order, `[2, 1, 0]`
    /// for ROS's roll, pitch, yaw of `ZYX`. (In a hand-built value, an
    /// order that is not a permutation counts as `[0, 1, 2]`.)
    pub shown_order: [usize; 3],
    /// Angles in degrees (else radians).
    pub degrees: bool,
    /// How the expected numbers are read.
    pub layout: Layout,
    /// The tool's rotation is the inverse of the Euler angles' (a frame
    /// transformation rather than a motion).
    pub passive: bool,
    /// The tool's numbers are rotkit's for the negated angles (all three).
    /// Not handedness: a left-handed tool's numbers are rotkit's for its
    /// angles as shown (see the [module docs](self)).
    pub angles_negated: bool,
    /// Radians between the rotation this convention gives and the expected
    /// one ([`Rotation::angle_to`], `q ≡ −q`), in `[0, π]`.
    pub residual: f64,
    /// The bound the residual was held to: what the printing's rounding can
    /// cause for this convention (see [`find_conventions`]), plus the floor.
    pub tolerance: f64,
    /// The equivalence group: interpretations with the same `group` are the
    /// same function of the printed numbers for every input. Groups are
    /// numbered 0, 1, ... best (smallest residual) first.
    pub group: usize,
    /// More than one group matches: the numbers do not decide between
    /// conventions that differ in general.
    pub ambiguous: bool,
}

impl Interpretation {
    /// The angles in sequence order, in radians, negated where
    /// [`Interpretation::angles_negated`]: what [`crate::from_euler`] takes.
    ///
    /// See [`Interpretation::rotation`] for an example.
    #[must_use]
    pub fn sequence_angles(&self, shown: [f64; 3]) -> [f64; 3] {
        convention(self.code()).sequence_angles(shown)
    }

    /// The rotation this convention gives for the shown angles (inverted if
    /// passive): the one compared with the expected rotation.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `angles`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{find_conventions, from_euler, Expected, FinderOptions};
    /// let shown = [10.0, 20.0, 30.0]; // degrees, in sequence order
    /// let r = from_euler("XYZ".parse().unwrap(), shown.map(f64::to_radians)).unwrap();
    /// let found = find_conventions(shown, Expected::Quaternion(r.to_quaternion(true)), FinderOptions::default()).unwrap();
    /// assert!(found[0].degrees && found[0].rotation(shown).unwrap().angle_to(r) < 1e-15);
    /// assert_eq!(found[0].sequence_angles(shown), shown.map(f64::to_radians));
    /// ```
    pub fn rotation(&self, shown: [f64; 3]) -> Result<Rotation, Error> {
        convention(self.code()).rotation(shown)
    }

    /// The tool presets ([`crate::presets::all`], in table order) whose
    /// convention is this one or an equivalent in its group (see the
    /// [module docs](self)): a preset's Euler convention has this
    /// sequence, shown order, unit and passive flag, its shown signs are
    /// all `+1` (all `−1` for `angles_negated`: a preset with mixed signs,
    /// such as Unreal Engine's, is no interpretation), and its quaternion
    /// order or printed matrix's layout ([`crate::presets::MatrixLayout`]:
    /// DirectXMath's, Babylon.js's, three.js's and Godot's are the
    /// transpose) is the layout's (a preset without one matches either).
    /// Presets without Euler angles (glTF, SciPy) match nothing.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::convention_finder::{find_conventions, Expected, FinderOptions};
    /// // Unity: Quaternion.Euler(30, 45, 10).ToString("F4") prints this.
    /// let q = [0.2704, 0.3474, -0.0209, 0.8976];
    /// let found = find_conventions([30.0, 45.0, 10.0], Expected::Quaternion(q), FinderOptions::decimals(4)).unwrap();
    /// let ids: Vec<&str> = found[0].presets().map(|p| p.id).collect();
    /// assert!(ids.contains(&"unity"));
    /// ```
    pub fn presets(&self) -> impl Iterator<Item = &'static Preset> {
        let (members, n) = convention(self.code()).orbit();
        PRESETS
            .iter()
            .filter(move |p| members[..n].iter().any(|m| m.is_preset(p)))
    }

    fn code(&self) -> usize {
        let c = Convention {
            seq: self.sequence.index(),
            perm: PERMUTATIONS
                .iter()
                .position(|p| *p == self.shown_order)
                .unwrap_or(0),
            degrees: self.degrees,
            second_layout: matches!(self.layout, Layout::Wxyz | Layout::MatrixTransposed),
            matrix: matches!(self.layout, Layout::Matrix | Layout::MatrixTransposed),
            passive: self.passive,
            angles_negated: self.angles_negated,
        };
        c.code()
    }
}

/// The 6 orders the shown angles may be in (see
/// [`Interpretation::shown_order`]); `i` and `5 − i` are each other reversed.
const PERMUTATIONS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/// Number of conventions: 24 sequences · 6 orders · 2 units · 2 layouts ·
/// active/passive · angles negated or not.
const COUNT: usize = 24 * 6 * 2 * 2 * 2 * 2;

/// A convention as small integers; `code` is its index below [`COUNT`].
#[derive(Debug, Clone, Copy)]
struct Convention {
    seq: usize,
    perm: usize,
    degrees: bool,
    second_layout: bool,
    matrix: bool,
    passive: bool,
    angles_negated: bool,
}

fn convention(code: usize) -> Convention {
    Convention {
        angles_negated: code & 1 == 1,
        passive: code & 2 == 2,
        second_layout: code & 4 == 4,
        degrees: code & 8 == 8,
        perm: (code >> 4) % 6,
        seq: (code >> 4) / 6 % 24,
        matrix: code >= COUNT,
    }
}

impl Convention {
    fn code(self) -> usize {
        let bits = self.angles_negated as usize
            | (self.passive as usize) << 1
            | (self.second_layout as usize) << 2
            | (self.degrees as usize) << 3;
        (bits | (self.seq * 6 + self.perm) << 4) + if self.matrix { COUNT } else { 0 }
    }

    fn sequence(self) -> EulerSequence {
        // `seq` < 24 by construction.
        EulerSequence::from_index(self.seq).unwrap_or(EulerSequence::from_valid_axes([0, 1, 2], true))
    }

    /// The shown angles in sequence order, negated where the convention
    /// says, still in the shown unit.
    fn in_sequence(self, shown: [f64; 3]) -> [f64; 3] {
        let sign = if self.angles_negated { -1.0 } else { 1.0 };
        let mut a = [0.0; 3];
        for (k, &place) in PERMUTATIONS[self.perm].iter().enumerate() {
            a[place] = shown[k] * sign;
        }
        a
    }

    fn sequence_angles(self, shown: [f64; 3]) -> [f64; 3] {
        let unit = if self.degrees { PI / 180.0 } else { 1.0 };
        self.in_sequence(shown).map(|a| a * unit)
    }

    /// In degrees through rotkit's exact degrees (whole turns off, quarter
    /// turns exact), as the presets' angles are: `shown · π/180` put 2.2e-16
    /// where Unity's (90, 90, 0) has exact zeros.
    fn rotation(self, shown: [f64; 3]) -> Result<Rotation, Error> {
        let r = from_euler_in(&self.sequence().plan(), self.in_sequence(shown), self.degrees)?;
        Ok(if self.passive { r.inverse() } else { r })
    }

    /// Intrinsic ↔ extrinsic with the axes and the angles reversed.
    fn reframe_reversed(self) -> Self {
        let reversed = self.sequence().reversed().index();
        Convention {
            seq: reversed,
            perm: 5 - self.perm,
            ..self
        }
    }

    /// Passive ↔ active, with intrinsic ↔ extrinsic (same axes) and the
    /// angles' sign flipped.
    fn invert_negate(self) -> Self {
        Convention {
            seq: (self.seq + 12) % 24,
            passive: !self.passive,
            angles_negated: !self.angles_negated,
            ..self
        }
    }

    /// For a matrix: transposed ↔ not, with passive ↔ active.
    fn transpose(self) -> Self {
        Convention {
            second_layout: !self.second_layout,
            passive: !self.passive,
            ..self
        }
    }

    /// The conventions that are the same function as this one (itself
    /// included), 4 for quaternion layouts and 8 for matrix ones, the most
    /// natural first: active before passive, angles as shown before
    /// negated, untransposed before transposed, then by code.
    fn equivalents(self) -> ([Convention; 8], usize) {
        let (mut out, n) = self.orbit();
        sort(&mut out[..n], |c| {
            (c.passive, c.angles_negated, c.second_layout, c.code())
        });
        (out, n)
    }

    /// [`Convention::equivalents`] unsorted.
    fn orbit(self) -> ([Convention; 8], usize) {
        let mut out = [self; 8];
        out[1] = self.reframe_reversed();
        out[2] = self.invert_negate();
        out[3] = out[1].invert_negate();
        let n = if self.matrix {
            for i in 0..4 {
                out[4 + i] = out[i].transpose();
            }
            8
        } else {
            4
        };
        (out, n)
    }

    /// Whether `p`'s Euler convention is exactly this one (see
    /// [`Interpretation::presets`]).
    fn is_preset(self, p: &Preset) -> bool {
        let Some(e) = p.euler else { return false };
        let sign = if self.angles_negated { -1.0 } else { 1.0 };
        let order_fits = |o: QuaternionOrder| p.quaternion_order.is_none_or(|q| q == o);
        let matrix_fits = |l: MatrixLayout| p.matrix.is_none_or(|m| m.layout == l);
        e.seq.index() == self.seq
            && e.shown
                .iter()
                .zip(PERMUTATIONS[self.perm])
                .all(|(s, place)| s.index == place && s.sign == sign)
            && (e.unit == AngleUnit::Degrees) == self.degrees
            && p.passive == self.passive
            && match self.layout() {
                Layout::Xyzw => order_fits(QuaternionOrder::Xyzw),
                Layout::Wxyz => order_fits(QuaternionOrder::Wxyz),
                Layout::Matrix => matrix_fits(MatrixLayout::Matrix),
                Layout::MatrixTransposed => matrix_fits(MatrixLayout::Transposed),
            }
    }

    fn layout(self) -> Layout {
        match (self.matrix, self.second_layout) {
            (false, false) => Layout::Xyzw,
            (false, true) => Layout::Wxyz,
            (true, false) => Layout::Matrix,
            (true, true) => Layout::MatrixTransposed,
        }
    }
}

/// Sorts `v` by `key` (insertion sort: at most 576 groups, and a few
/// hundred bytes of wasm where the standard library's sorts are kilobytes).
fn sort<T: Copy, K: PartialOrd>(v: &mut [T], key: impl Fn(&T) -> K) {
    for i in 1..v.len() {
        let x = v[i];
        let k = key(&x);
        let mut j = i;
        while j > 0 && k < key(&v[j - 1]) {
            v[j] = v[j - 1];
            j -= 1;
        }
        v[j] = x;
    }
}

/// A residual ordered by [`f64::total_cmp`].
#[derive(Clone, Copy)]
struct Residual(f64);

impl PartialEq for Residual {
    fn eq(&self, other: &Self) -> bool {
        self.0.total_cmp(&other.0).is_eq()
    }
}

impl PartialOrd for Residual {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.0.total_cmp(&other.0))
    }
}

/// Half a unit in the `d`-th decimal (0 for `None`).
fn half_unit(decimals: Option<u32>) -> f64 {
    decimals.map_or(0.0, |d| 0.5 * 10f64.powi(-(d.min(400) as i32)))
}

/// Every convention (see the [module docs](self)) that turns the shown
/// `angles` into the `expected` rotation within the rounding `opts`
/// describes, best first, each equivalence group together (numbered by
/// [`Interpretation::group`], best first, the most natural member first);
/// an empty list when none does. A convention matches when its
/// [`Interpretation::residual`] is at most its
/// [`Interpretation::tolerance`], the sum of:
///
/// * **angles**: rounding each of the three to `angle_decimals` moves it by
///   at most `h = ½·10^−d` (times π/180 for degrees), and a product of
///   elemental rotations moves by at most the sum of its factors' moves
///   (the rotation angle is a bi-invariant metric): `3h`;
/// * **quaternion**: rounding each component by at most `h` moves the
///   unit quaternion `q` by `|e| ≤ 2h`, which turns its direction by
///   `φ ≤ asin(2h)`, its rotation by `2φ`: `2·asin(2h)`;
/// * **matrix**: rounding each entry moves `R` by `‖E‖_F ≤ 3h`; the nearest
///   rotation `Q` of `R + E` is at most as far from it as `R`, so
///   `‖Q − R‖_F ≤ 6h`, and `‖Q − R‖_F = 2√2·sin(θ/2)`: `2·asin(3h/√2)`;
/// * the floor, plus `8ε` times the sum of the angles' magnitudes (the
///   arithmetic's own error on large angles).
///
/// The sum is capped at π, where every convention matches. A small
/// residual alone does not prove a convention: with few decimals, or for
/// special rotations (a single-axis turn, gimbal lock, a half turn), many
/// match, and [`Interpretation::ambiguous`] says so.
///
/// # Errors
/// [`Error::NonFinite`] naming `angles`, `expected` or `opts` (the floor);
/// [`Error::ZeroNorm`] naming `expected` for a zero quaternion;
/// [`Error::NotRotation`] naming `expected` for a matrix with `det ≤ 0`;
/// [`Error::NotRotationWithinRounding`] naming `expected` for one with
/// `‖MᵀM − I‖_F` above both [`ORTHONORMALITY_TOLERANCE`] and what rounding
/// to `expected_decimals` can cause (`6h + 9h²`), which it reports;
/// [`Error::Overflow`] naming `expected` for a matrix whose entries' squares
/// pass f64 (1e200·I), as [`crate::analyze_matrix`].
///
/// # Examples
///
/// ```
/// use rotkit::convention_finder::{find_conventions, Expected, FinderOptions, Layout};
/// // ROS: roll, pitch, yaw in radians; tf2 prints the quaternion x, y, z, w.
/// let q = [0.0342708, 0.1060205, 0.1435722, 0.9833474];
/// let found = find_conventions([0.1, 0.2, 0.3], Expected::Quaternion(q), FinderOptions::decimals(7)).unwrap();
/// let best = found[0];
/// assert!(!best.ambiguous && best.group == 0);
/// assert_eq!((best.sequence.name(), best.shown_order), ("ZYX".to_string(), [2, 1, 0]));
/// assert_eq!((best.degrees, best.layout, best.passive, best.angles_negated), (false, Layout::Xyzw, false, false));
/// // Its group also holds the same convention said as extrinsic xyz, angles in order.
/// assert!(found.iter().any(|i| i.group == 0 && i.sequence.name() == "xyz" && i.shown_order == [0, 1, 2]));
/// ```
pub fn find_conventions(
    angles: [f64; 3],
    expected: Expected,
    opts: FinderOptions,
) -> Result<Vec<Interpretation>, Error> {
    ensure_finite("angles", &angles)?;
    ensure_finite("opts", &[opts.floor])?;
    let h_expected = half_unit(opts.expected_decimals);
    let capped = |x: f64| 2.0 * x.min(1.0).asin();
    // The expected rotation in each of its two readings, and its bound.
    let (readings, layouts, is_matrix, expected_bound) = match expected {
        Expected::Quaternion(q) => {
            let r = |scalar_first| Rotation::from_quaternion(q, scalar_first);
            let (a, b) = (r(false), r(true));
            let a = a.map_err(|e| e.renamed("expected"))?;
            let b = b.map_err(|e| e.renamed("expected"))?;
            ([a, b], 3, false, capped(2.0 * h_expected))
        }
        Expected::QuaternionOrdered { q, scalar_first } => {
            let r = Rotation::from_quaternion(q, scalar_first).map_err(|e| e.renamed("expected"))?;
            // Only the given layout is tried: bit 0 is xyzw, bit 1 wxyz.
            (
                [r, r],
                if scalar_first { 2 } else { 1 },
                false,
                capped(2.0 * h_expected),
            )
        }
        Expected::Matrix(m) => {
            let a = analyze_matrix(m).map_err(|e| e.renamed("expected"))?;
            let allowed = ORTHONORMALITY_TOLERANCE.max(6.0 * h_expected + 9.0 * h_expected * h_expected);
            if a.determinant <= 0.0 {
                return Err(Error::NotRotation {
                    param: "expected",
                    determinant: a.determinant,
                    orthonormality_error: a.orthonormality_error,
                    positive_determinant: false,
                });
            }
            // Its own refusal: `from_matrix`'s names a tolerance and an option
            // the finder has not. (Both numbers are finite: `analyze_matrix`
            // refuses what would overflow.)
            if a.orthonormality_error > allowed {
                return Err(Error::NotRotationWithinRounding {
                    param: "expected",
                    orthonormality_error: a.orthonormality_error,
                    tolerance: allowed,
                });
            }
            let r = from_matrix(m, true).map_err(|e| e.renamed("expected"))?;
            ([r, r.inverse()], 3, true, capped(3.0 * h_expected / 2f64.sqrt()))
        }
    };
    let h_angles = half_unit(opts.angle_decimals);
    let size = angles.iter().map(|a| a.abs()).sum::<f64>();
    let floor = opts.floor.max(0.0) + 8.0 * f64::EPSILON * size;
    let angles_bound = |degrees: bool| (3.0 * h_angles * if degrees { PI / 180.0 } else { 1.0 }).min(PI);

    // One representative per group: the member of lowest code.
    let mut hits: Vec<(f64, usize, f64)> = Vec::new();
    for base in 0..COUNT {
        let c = convention(base + if is_matrix { COUNT } else { 0 });
        if layouts & (1 << c.second_layout as usize) == 0 {
            continue;
        }
        let (members, n) = c.orbit();
        if members[..n].iter().any(|m| m.code() < c.code()) {
            continue;
        }
        let tolerance = (expected_bound + angles_bound(c.degrees) + floor).min(PI);
        let residual = c.rotation(angles)?.angle_to(readings[c.second_layout as usize]);
        if residual <= tolerance {
            hits.push((residual, c.code(), tolerance));
        }
    }
    // Codes are unique, so the order is total.
    sort(&mut hits, |h| (Residual(h.0), h.1));
    let ambiguous = hits.len() > 1;
    let mut out = Vec::with_capacity(hits.len() * if is_matrix { 8 } else { 4 });
    for (group, &(residual, code, tolerance)) in hits.iter().enumerate() {
        let (members, n) = convention(code).equivalents();
        out.extend(members[..n].iter().map(|m| Interpretation {
            sequence: m.sequence(),
            shown_order: PERMUTATIONS[m.perm],
            degrees: m.degrees,
            layout: m.layout(),
            passive: m.passive,
            angles_negated: m.angles_negated,
            residual,
            tolerance,
            group,
            ambiguous,
        }));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_belong_to_their_group() {
        for code in 0..2 * COUNT {
            let c = convention(code);
            assert_eq!(c.code(), code);
            let (m, n) = c.equivalents();
            assert!(m[..n].iter().any(|x| x.code() == code));
        }
    }
}
