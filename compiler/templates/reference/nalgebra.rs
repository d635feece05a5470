use nalgebra::{SMatrix, SVector};

/// Built entry by entry, not by the conversion under test.
fn vector<const N: usize>(a: &[f64; N]) -> SVector<f64, N> {
    SVector::from_fn(|i, _| a[i])
}

/// Built entry by entry: `m[(i, j)] = a[i][j]` (no function takes a matrix today).
#[allow(dead_code)]
fn matrix<const R: usize, const C: usize>(a: &[[f64; C]; R]) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|i, j| a[i][j])
}

/// Bit for bit: the wrapper only copies.
fn same_vector<const N: usize>(what: &str, k: usize, got: &SVector<f64, N>, want: &[f64; N]) {
    for i in 0..N {
        let (g, w) = (got[i], want[i]);
        assert_eq!(g.to_bits(), w.to_bits(), "{what}, state {k}, entry {i}: {g} vs {w}");
    }
}

/// Bit for bit, `got[(i, j)]` against `want[i][j]`.
fn same_matrix<const R: usize, const C: usize>(
    what: &str,
    k: usize,
    got: &SMatrix<f64, R, C>,
    want: &[[f64; C]; R],
) {
    for i in 0..R {
        for j in 0..C {
            let (g, w) = (got[(i, j)], want[i][j]);
            assert_eq!(g.to_bits(), w.to_bits(), "{what}, state {k}, entry ({i}, {j}): {g} vs {w}");
        }
    }
}
