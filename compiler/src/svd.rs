//! A singular value decomposition that is accurate on every matrix the rank decisions see.
//!
//! nalgebra 0.33's `svd` occasionally returns factors that do not recompose their matrix
//! (dimforge/nalgebra#1172, open): on the base-parameter selection of a random five-joint
//! URDF, `U Σ Vᵀ` missed the 55 × 35 matrix by 6e-4, so a column that is exactly dependent
//! left a least-squares residual of 6e-7 and was kept as a base parameter (46 against a
//! rank of 45). This one is Householder QR (`A = Q R`, nalgebra's, backward stable) and
//! then one-sided Jacobi on the small square `R` (Demmel and Veselić, *Jacobi's method is
//! more accurate than QR*, SIAM J. Matrix Anal. Appl. 13, 1992): columns are rotated in
//! pairs until every pair is orthogonal to working precision, so `R V = U_R Σ` holds to
//! rounding by construction and the singular values are the columns' norms.

use nalgebra::{DMatrix, DVector};

/// `A = U Σ Vᵀ`, thin: `U` is `m × k`, `Σ` descending, `V` is `n × k`, `k = min(m, n)`.
#[derive(Debug, Clone)]
pub(crate) struct Svd {
    pub u: DMatrix<f64>,
    pub singular_values: DVector<f64>,
    pub v: DMatrix<f64>,
}

/// Most sweeps over all column pairs; Jacobi converges quadratically, in well under twenty.
const SWEEPS: usize = 60;

/// The decomposition of `a` (any shape; a matrix with a value that is not finite gives
/// non-finite factors, which the callers refuse beforehand).
pub(crate) fn svd(a: &DMatrix<f64>) -> Svd {
    if a.nrows() < a.ncols() {
        let t = svd(&a.transpose());
        return Svd { u: t.v, singular_values: t.singular_values, v: t.u };
    }
    let n = a.ncols();
    let qr = a.clone().qr();
    let q = qr.q();
    let mut w = qr.r();
    let mut v = DMatrix::<f64>::identity(n, n);
    for _ in 0..SWEEPS {
        let mut rotated = false;
        for i in 0..n {
            for j in i + 1..n {
                let alpha = w.column(i).norm_squared();
                let beta = w.column(j).norm_squared();
                let gamma = w.column(i).dot(&w.column(j));
                if gamma == 0.0 || gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                // The rotation that zeroes the pair's inner product (Rutishauser's form).
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                rotate(&mut w, i, j, c, s);
                rotate(&mut v, i, j, c, s);
            }
        }
        if !rotated {
            break;
        }
    }
    let norms: Vec<f64> = w.column_iter().map(|c| c.norm()).collect();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&x, &y| norms[y].total_cmp(&norms[x]));
    let mut u_r = DMatrix::<f64>::zeros(n, n);
    let mut v_sorted = DMatrix::<f64>::zeros(n, n);
    let mut s = DVector::<f64>::zeros(n);
    for (k, &c) in order.iter().enumerate() {
        s[k] = norms[c];
        v_sorted.set_column(k, &v.column(c));
        if norms[c] > 0.0 {
            u_r.set_column(k, &(w.column(c) / norms[c]));
        }
    }
    complete(&mut u_r, &s);
    Svd { u: q * u_r, singular_values: s, v: v_sorted }
}

/// Columns `i` and `j` of `m` rotated: `(cᵢ, cⱼ) ← (c cᵢ − s cⱼ, s cᵢ + c cⱼ)`.
fn rotate(m: &mut DMatrix<f64>, i: usize, j: usize, c: f64, s: f64) {
    for r in 0..m.nrows() {
        let (x, y) = (m[(r, i)], m[(r, j)]);
        m[(r, i)] = c * x - s * y;
        m[(r, j)] = s * x + c * y;
    }
}

/// The columns of `u` whose singular value is zero, which Jacobi leaves zero, made
/// orthonormal to the others (Gram–Schmidt against the unit vectors), so `U` is always
/// orthonormal.
fn complete(u: &mut DMatrix<f64>, s: &DVector<f64>) {
    let n = u.ncols();
    let mut e = 0;
    for k in 0..n {
        if s[k] > 0.0 {
            continue;
        }
        while e < n {
            let mut x = DVector::<f64>::zeros(n);
            x[e] = 1.0;
            e += 1;
            for _ in 0..2 {
                for j in 0..n {
                    if j != k {
                        let d = u.column(j).dot(&x);
                        x.axpy(-d, &u.column(j).into_owned(), 1.0);
                    }
                }
            }
            let r = x.norm();
            if r > 0.5 {
                u.set_column(k, &(x / r));
                break;
            }
        }
    }
}

impl Svd {
    /// The least-squares solution of `A x = b` with singular values at or below `eps`
    /// treated as zero (the minimum-norm one).
    pub fn solve(&self, b: &DVector<f64>, eps: f64) -> DVector<f64> {
        let utb = self.u.tr_mul(b);
        let mut x = DVector::zeros(self.v.nrows());
        for (k, &s) in self.singular_values.iter().enumerate() {
            if s > eps {
                x.axpy(utb[k] / s, &self.v.column(k).into_owned(), 1.0);
            }
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic pseudo-random matrix (xorshift), entries in (−1, 1).
    fn random(m: usize, n: usize, seed: u64) -> DMatrix<f64> {
        let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        DMatrix::from_fn(m, n, |_, _| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
    }

    fn check(a: &DMatrix<f64>) {
        let d = svd(a);
        let k = a.nrows().min(a.ncols());
        assert_eq!(
            (d.u.nrows(), d.u.ncols(), d.v.nrows(), d.v.ncols()),
            (a.nrows(), k, a.ncols(), k)
        );
        let scale = a.norm().max(1.0);
        let back = &d.u * DMatrix::from_diagonal(&d.singular_values) * d.v.transpose();
        assert!(
            (&back - a).norm() <= 1e-14 * scale * k as f64,
            "recomposed {:e}",
            (&back - a).norm()
        );
        let i = DMatrix::<f64>::identity(k, k);
        assert!((d.u.tr_mul(&d.u) - &i).norm() < 1e-13);
        assert!((d.v.tr_mul(&d.v) - &i).norm() < 1e-13);
        assert!(d.singular_values.as_slice().windows(2).all(|w| w[0] >= w[1]));
        // The singular values are the square roots of AᵀA's eigenvalues (a second way).
        let ata = a.tr_mul(a);
        let mut eig: Vec<f64> =
            ata.symmetric_eigenvalues().iter().map(|&l| l.max(0.0).sqrt()).collect();
        eig.sort_by(|x, y| y.total_cmp(x));
        for (s, e) in d.singular_values.iter().zip(&eig) {
            assert!((s - e).abs() <= 1e-7 * scale, "{s} against {e}");
        }
    }

    #[test]
    fn recomposes_tall_wide_and_rank_deficient_matrices() {
        for seed in 0..20 {
            check(&random(12 + seed as usize, 7, seed));
            check(&random(5, 9, seed + 100));
            // Rank 3 of 8 columns, with columns of very different sizes.
            let b = random(30, 3, seed + 200) * random(3, 8, seed + 300);
            let mut c = b.clone();
            for (k, mut col) in c.column_iter_mut().enumerate() {
                col *= 10f64.powi(k as i32 - 4);
            }
            check(&b);
            check(&c);
            let d = svd(&b);
            assert!(d.singular_values[3] < 1e-13 * d.singular_values[0]);
        }
        check(&DMatrix::zeros(6, 4));
    }

    #[test]
    fn solves_least_squares_like_the_normal_equations() {
        for seed in 0..10 {
            let a = random(40, 6, seed);
            let b = DVector::from_column_slice(random(40, 1, seed + 50).as_slice());
            let x = svd(&a).solve(&b, 1e-13);
            let normal = a.tr_mul(&a).cholesky().unwrap().solve(&a.tr_mul(&b));
            assert!((x - normal).norm() < 1e-10);
        }
    }
}
