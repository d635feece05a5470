//! Fixed-size matrices as arrays of rows: the products, the transpose, and the three
//! solvers the models need (Cholesky for an inertia matrix, Gaussian elimination for a
//! general square system and for the leading block of an augmented one).

/// `a · b`.
pub(crate) fn dot<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The identity matrix.
pub(crate) fn identity<const N: usize>() -> [[f64; N]; N] {
    let mut m = [[0.0; N]; N];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    m
}

/// `m v`.
pub(crate) fn mat_vec<const N: usize>(m: &[[f64; N]; N], v: &[f64; N]) -> [f64; N] {
    m.map(|row| dot(&row, v))
}

/// `a b`.
pub(crate) fn mat_mul<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut c = [[0.0; N]; N];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, cij) in row.iter_mut().enumerate() {
            *cij = (0..N).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// `aᵀ`.
pub(crate) fn transpose<const N: usize>(a: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut t = [[0.0; N]; N];
    for (i, row) in a.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            t[j][i] = *x;
        }
    }
    t
}

/// Every entry finite.
pub(crate) fn all_finite<const R: usize, const C: usize>(m: &[[f64; C]; R]) -> bool {
    m.iter().flatten().all(|x| x.is_finite())
}

/// Solves `m x = b` for a symmetric positive-definite `m` (Cholesky); `None` if `m` is not
/// positive definite (or not finite).
#[allow(clippy::needless_range_loop)] // triangular index arithmetic reads best as loops
pub fn solve_spd<const N: usize>(m: &[[f64; N]; N], b: &[f64; N]) -> Option<[f64; N]> {
    let mut l = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..=i {
            let mut s = m[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if s.is_nan() || s <= 0.0 || !s.is_finite() {
                    return None;
                }
                l[i][i] = libm::sqrt(s);
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    let mut y = [0.0; N];
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let mut s = y[i];
        for k in i + 1..N {
            s -= l[k][i] * x[k];
        }
        x[i] = s / l[i][i];
    }
    Some(x)
}

/// `m⁻¹` of a symmetric positive-definite `m`, column by column through [`solve_spd`];
/// NaN if `m` is not positive definite.
pub(crate) fn inverse_spd<const N: usize>(m: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut out = [[f64::NAN; N]; N];
    for j in 0..N {
        let e: [f64; N] = core::array::from_fn(|i| if i == j { 1.0 } else { 0.0 });
        if let Some(x) = solve_spd(m, &e) {
            for (row, v) in out.iter_mut().zip(x) {
                row[j] = v;
            }
        }
    }
    out
}

/// `A x = b` by Gaussian elimination with partial pivoting; `None` if (numerically)
/// singular: a pivot at most `1e-12` of the largest entry.
pub(crate) fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    let scale = a.iter().flatten().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for col in 0..N {
        let p =
            (col..N).max_by(|&i, &j| libm::fabs(a[i][col]).total_cmp(&libm::fabs(a[j][col])))?;
        let pivot = libm::fabs(a[p][col]);
        if pivot.is_nan() || pivot <= 1e-12 * scale {
            return None;
        }
        a.swap(col, p);
        b.swap(col, p);
        let (top, rest) = a.split_at_mut(col + 1);
        let (pivot_row, bc) = (&top[col], b[col]);
        for (row, bi) in rest.iter_mut().zip(b[col + 1..].iter_mut()) {
            let f = row[col] / pivot_row[col];
            for (x, y) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *x -= f * y;
            }
            *bi -= f * bc;
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let acc = b[row] - (row + 1..N).map(|k| a[row][k] * x[k]).sum::<f64>();
        x[row] = acc / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Gaussian elimination with partial pivoting on the leading `n × (n+1)` block of `m`, an
/// augmented system (the right-hand side in column `n`; `n < C`, `n ≤ R`): `x[..n]`, the
/// rest zero; `None` if singular (a pivot of at most 1e-300) or not finite.
pub(crate) fn solve_augmented<const R: usize, const C: usize>(
    m: &mut [[f64; C]; R],
    n: usize,
) -> Option<[f64; R]> {
    if n >= C || n > R {
        return None;
    }
    for col in 0..n {
        let pivot =
            (col..n).max_by(|&i, &j| libm::fabs(m[i][col]).total_cmp(&libm::fabs(m[j][col])))?;
        if libm::fabs(m[pivot][col]).partial_cmp(&1e-300) != Some(core::cmp::Ordering::Greater) {
            return None;
        }
        m.swap(col, pivot);
        let (top, rest) = m.split_at_mut(col + 1);
        let p = &top[col];
        for r in rest.iter_mut().take(n - col - 1) {
            let f = r[col] / p[col];
            for (rk, pk) in r[col..=n].iter_mut().zip(&p[col..=n]) {
                *rk -= f * pk;
            }
        }
    }
    let mut x = [0.0; R];
    for row in (0..n).rev() {
        let mut acc = m[row][n];
        for (mk, xk) in m[row][row + 1..n].iter().zip(&x[row + 1..n]) {
            acc -= mk * xk;
        }
        x[row] = acc / m[row][row];
        if !x[row].is_finite() {
            return None;
        }
    }
    Some(x)
}
