//! Base parameters: which standard columns of the regressor are independent, and how the
//! others fold into them.
//!
//! Each column is expanded into its sum of products, canonical modulo `S² + C² = 1`, so
//! that two columns are dependent as functions exactly when their coefficient vectors are
//! (monomials `S^a C^b` with `b ≤ 1` in each joint's trigonometry, times powers of `q`, `qd`,
//! `qdd`, are linearly independent functions). Columns are taken in the standard order and
//! kept when independent of those kept before (modified Gram–Schmidt, twice), so the kept
//! parameter of a group is its most proximal one, as Khalil's grouping rules name them
//! (`ZZR1 = ZZ1 + Ia1 + YY2 + …`). A dependent column's coefficients on the kept ones solve
//! the polynomial identity `a_d = Σ β_k a_k` by least squares on those coefficient vectors,
//! which the identity satisfies to rounding (checked), not on sampled states.
//!
//! A model too large to expand within a budget (about nine joints of a general chain), or
//! with a floating base (its rotation divides by the quaternion's squared norm: no
//! polynomial), falls back to the same selection on the regressor sampled at random states;
//! [`Grouping::Sampled`] says so.
//!
//! A matrix with a value that is not finite, or whose columns' norms overflow (a model
//! built in code with a length of 1e308, which the front ends refuse), is an error naming
//! the first such column: no rank decision can be made on it.

use rustc_hash::FxHashMap;

use nalgebra::{DMatrix, DVector};

use crate::expr::{Arena, ExprId, Tape, TapeState};
use crate::sop::{Monomial, expand_within};

/// How the dependencies were found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grouping {
    /// From the sum-of-products coefficients (exact up to the rounding of the coefficients).
    Symbolic,
    /// From the regressor sampled at random states (the model was too large to expand).
    Sampled,
}

/// The outcome: per column, kept or expressed in the kept ones.
#[derive(Debug, Clone)]
pub(crate) struct Dependencies {
    /// Indices (into the columns given) of the kept columns, in order.
    pub kept: Vec<usize>,
    /// Per dependent column: `(column, [(kept position, β)])` with `a_column = Σ β a_kept`
    /// (empty for a column that is identically zero).
    pub dependent: Vec<Folded>,
    pub grouping: Grouping,
}

/// Joint states `(q, qd, qdd)`.
pub(crate) type States = Vec<(Vec<f64>, Vec<f64>, Vec<f64>)>;

/// A column and its coefficients on the kept columns.
type Folded = (usize, Vec<(usize, f64)>);

/// Most terms the columns' expansion may hold at once: beyond (about nine joints of a
/// general chain) the sampled selection is used, whose cost does not grow with the
/// expansion. The Puma 560 needs 11 k, the seven-joint `arm7` 150 k; a nine-joint chain 490 k.
const EXPANSION_BUDGET: usize = 400_000;

/// Most entries of the coefficient matrix (80 MB), whose Gram–Schmidt takes `rows · cols²`.
const COEFFICIENT_LIMIT: usize = 10_000_000;

/// Relative size below which a column's remainder counts as zero.
const RANK_TOLERANCE: f64 = 1e-8;

/// Size relative to the largest column below which a column counts as zero.
const ZERO_COLUMN: f64 = 1e-12;

/// The column (an index into the columns given) whose coefficients or samples are not
/// finite, or whose norm overflows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NotFinite(pub usize);

/// The joint structure the sampled selection evaluates the columns with.
pub(crate) struct Joints<'a> {
    pub dof: usize,
    pub angles: &'a [crate::model::Angle],
    pub revolute: &'a [bool],
    /// How many parameters the torque the columns are derivatives of has.
    pub params: usize,
    /// The columns are polynomials in the joints' trigonometry, which the symbolic
    /// selection expands: not a floating base's, whose rotation divides by `|q|²`.
    pub polynomial: bool,
}

/// Finds the dependencies among `columns` (each the DOF rows of one parameter's column).
pub(crate) fn dependencies(
    ar: &Arena,
    columns: &[Vec<ExprId>],
    joints: &Joints<'_>,
    sample: &dyn Fn(usize) -> States,
) -> Result<Dependencies, NotFinite> {
    let symbolic =
        if joints.polynomial { coefficient_matrix(ar, columns, joints.dof) } else { None };
    match symbolic {
        Some(a) => select(&a, Grouping::Symbolic),
        None => select(&sampled_matrix(ar, columns, joints, sample), Grouping::Sampled),
    }
}

/// The triangular factor `R` of the coefficient matrix `A = Q R` (rows `(joint row,
/// monomial)`, one column per parameter; `None` if the expansion fails). `Q` is orthonormal,
/// so `R`'s columns have `A`'s lengths and inner products: every question `select` asks
/// (which columns are independent, and how the others combine) has the same answer on
/// `R`, a square matrix of the parameters' count, as on `A`, which has a row per monomial
/// (the seven-joint `arm7`: tens of thousands).
fn coefficient_matrix(ar: &Arena, columns: &[Vec<ExprId>], dof: usize) -> Option<DMatrix<f64>> {
    let roots: Vec<ExprId> = columns.iter().flatten().copied().collect();
    let polys = expand_within(ar, &roots, dof, EXPANSION_BUDGET).ok()?;
    let mut keys: FxHashMap<(usize, Monomial), usize> = FxHashMap::default();
    let mut rows: Vec<Vec<(usize, f64)>> = Vec::new();
    for (c, column) in polys.chunks(dof).enumerate() {
        for (row, poly) in column.iter().enumerate() {
            for &(m, coeff) in &poly.terms {
                let next = keys.len();
                let k = *keys.entry((row, m)).or_insert(next);
                if k == rows.len() {
                    rows.push(Vec::new());
                }
                rows[k].push((c, coeff));
            }
        }
    }
    if keys.len().saturating_mul(columns.len()) > COEFFICIENT_LIMIT {
        return None;
    }
    Some(triangular(&rows, columns.len()))
}

/// `R` of `A = Q R` for the sparse rows of `A` (each `(column, value)`, columns ascending
/// within a column's entries summed), by Givens rotations row by row: each row is rotated
/// into the rows of `R` it meets, so the work is the rows' fill-in, never `A` densely.
fn triangular(rows: &[Vec<(usize, f64)>], cols: usize) -> DMatrix<f64> {
    let mut r = DMatrix::<f64>::zeros(cols, cols);
    // Row j of R holds anything yet (its pivot may be zero for a dependent column).
    let mut used = vec![false; cols];
    let mut w = vec![0.0; cols];
    for row in rows {
        w.iter_mut().for_each(|x| *x = 0.0);
        for &(c, v) in row {
            w[c] += v;
        }
        for j in 0..cols {
            if w[j] == 0.0 {
                continue;
            }
            if !used[j] {
                for k in j..cols {
                    r[(j, k)] = w[k];
                }
                used[j] = true;
                break;
            }
            // Rotate (R_j, w) so that w_j vanishes.
            let (a, b) = (r[(j, j)], w[j]);
            let h = a.hypot(b);
            let (cs, sn) = (a / h, b / h);
            r[(j, j)] = h;
            w[j] = 0.0;
            for k in j + 1..cols {
                let (x, y) = (r[(j, k)], w[k]);
                r[(j, k)] = cs * x + sn * y;
                w[k] = cs * y - sn * x;
            }
        }
    }
    r
}

/// The columns evaluated at random states, stacked (`states × dof` rows). A column of a
/// torque linear in its parameters holds none of them; one that still does (the algebra
/// broken by a constant that overflowed: `∞·p − ∞·p` is not folded to zero) reads NaN for
/// them, and is refused as not finite.
fn sampled_matrix(
    ar: &Arena,
    columns: &[Vec<ExprId>],
    joints: &Joints<'_>,
    sample: &dyn Fn(usize) -> States,
) -> DMatrix<f64> {
    let Joints { dof, angles, revolute, params, .. } = *joints;
    let params = vec![f64::NAN; params];
    let roots: Vec<ExprId> = columns.iter().flatten().copied().collect();
    let tape = Tape::new(ar, &roots);
    let states = sample((3 * columns.len()).div_ceil(dof.max(1)).max(40));
    let mut a = DMatrix::zeros(states.len() * dof, columns.len());
    let mut out = vec![0.0; roots.len()];
    let mut scratch = Vec::new();
    for (s, (q, qd, qdd)) in states.iter().enumerate() {
        let (sin, cos) = crate::model::trig(angles, revolute, q);
        let st = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: &params };
        tape.eval(&st, &mut scratch, &mut out);
        for c in 0..columns.len() {
            for r in 0..dof {
                a[(s * dof + r, c)] = out[c * dof + r];
            }
        }
    }
    a
}

/// Greedy selection in column order, then each dependent column in the kept ones.
fn select(a: &DMatrix<f64>, grouping: Grouping) -> Result<Dependencies, NotFinite> {
    if let Some(c) = (0..a.ncols()).find(|&c| !a.column(c).norm().is_finite()) {
        return Err(NotFinite(c));
    }
    let mut basis: Vec<DVector<f64>> = Vec::new();
    let mut kept = Vec::new();
    let mut rest = Vec::new();
    // A column this far below the largest is rounding (a `cos(π/2)` of 6e-17 in a URDF's
    // rpy): nothing in the torque depends on its parameter.
    let largest = a.column_iter().map(|c| c.norm()).fold(0.0, f64::max);
    let negligible = |c: usize| a.column(c).norm() <= ZERO_COLUMN * largest;
    for c in 0..a.ncols() {
        let col = a.column(c).into_owned();
        let norm = col.norm();
        if negligible(c) {
            rest.push(c);
            continue;
        }
        let mut v = col.clone();
        for _ in 0..2 {
            for b in &basis {
                let d = b.dot(&v);
                v.axpy(-d, b, 1.0);
            }
        }
        let r = v.norm();
        if r > RANK_TOLERANCE * norm {
            basis.push(v / r);
            kept.push(c);
        } else {
            rest.push(c);
        }
    }
    // Each dependent column in the kept ones; one whose identity does not hold to rounding
    // (it was independent after all, just below the tolerance) is kept instead.
    loop {
        let (dependent, failed) = fold(a, &kept, &rest, &negligible);
        match failed {
            None => return Ok(Dependencies { kept, dependent, grouping }),
            Some(c) => {
                rest.retain(|&r| r != c);
                kept.push(c);
                kept.sort_unstable();
            }
        }
    }
}

/// `β` for every column of `rest` on the `kept` ones by least squares on unit-norm columns
/// (the parameters' units differ by orders), or the first column whose residual is not
/// rounding.
fn fold(
    a: &DMatrix<f64>,
    kept: &[usize],
    rest: &[usize],
    negligible: &dyn Fn(usize) -> bool,
) -> (Vec<Folded>, Option<usize>) {
    if kept.is_empty() {
        // Every column is zero (nothing to decompose): none is identifiable.
        return (rest.iter().map(|&c| (c, Vec::new())).collect(), None);
    }
    let mut ak = a.select_columns(kept);
    let norms: Vec<f64> = ak.column_iter().map(|c| c.norm()).collect();
    for (mut c, n) in ak.column_iter_mut().zip(&norms) {
        c /= *n;
    }
    let svd = crate::svd::svd(&ak);
    let eps = 1e-13 * svd.singular_values.max();
    let mut dependent = Vec::with_capacity(rest.len());
    for &c in rest {
        let col = a.column(c).into_owned();
        if negligible(c) {
            dependent.push((c, Vec::new()));
            continue;
        }
        let gamma = svd.solve(&col, eps);
        if (&ak * &gamma - &col).norm() > 1e-9 * col.norm() {
            return (dependent, Some(c));
        }
        let beta: Vec<f64> = gamma.iter().zip(&norms).map(|(g, n)| g / n).collect();
        let scale = beta.iter().fold(1.0f64, |m, b| m.max(b.abs()));
        let terms = beta
            .iter()
            .enumerate()
            .filter_map(|(k, &b)| {
                let b = snap(b, scale);
                (b != 0.0).then_some((k, b))
            })
            .collect();
        dependent.push((c, terms));
    }
    (dependent, None)
}

/// `b` with the least-squares rounding removed: zero below `1e-11·scale`, an integer within
/// `1e-11` relative (a structural ±1 or 2), else the shortest
/// decimal within 4e-14 relative (DH lengths are decimals, so their products are: `0.3001`
/// rather than `0.3000999999999989`); a coefficient with no short decimal stays as solved.
fn snap(b: f64, scale: f64) -> f64 {
    if b.abs() < 1e-11 * scale {
        return 0.0;
    }
    let whole = b.round();
    if (whole - b).abs() <= 1e-11 * b.abs() {
        return whole;
    }
    for digits in 0..13 {
        let r: f64 = format!("{b:.digits$e}").parse().unwrap_or(b);
        if (r - b).abs() <= 4e-14 * b.abs() {
            return r;
        }
    }
    b
}
