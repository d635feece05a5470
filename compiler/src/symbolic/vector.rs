//! 3-vectors and 3×3 matrices of expressions, and the products the recursions need.
//!
//! Constant matrices (a joint's fixed rotation) stay `f64` so products with them fold:
//! DH rotations are exact 0/±1 and most of their products vanish on construction.

use nalgebra::{Matrix3, Vector3};

use crate::expr::{Arena, ExprId};

/// A vector of expressions.
pub(crate) type V3 = [ExprId; 3];
/// A matrix of expressions, row-major.
pub(crate) type M3 = [[ExprId; 3]; 3];

pub(crate) fn constant(ar: &mut Arena, v: &Vector3<f64>) -> V3 {
    [ar.constant(v.x), ar.constant(v.y), ar.constant(v.z)]
}

pub(crate) fn zero(ar: &Arena) -> V3 {
    [ar.zero(); 3]
}

pub(crate) fn add(ar: &mut Arena, a: V3, b: V3) -> V3 {
    [ar.add(a[0], b[0]), ar.add(a[1], b[1]), ar.add(a[2], b[2])]
}

pub(crate) fn scale(ar: &mut Arena, s: ExprId, a: V3) -> V3 {
    [ar.mul(s, a[0]), ar.mul(s, a[1]), ar.mul(s, a[2])]
}

pub(crate) fn scale_const(ar: &mut Arena, s: f64, a: V3) -> V3 {
    let s = ar.constant(s);
    scale(ar, s, a)
}

pub(crate) fn dot(ar: &mut Arena, a: V3, b: V3) -> ExprId {
    let t = [ar.mul(a[0], b[0]), ar.mul(a[1], b[1]), ar.mul(a[2], b[2])];
    ar.sum(t)
}

pub(crate) fn cross(ar: &mut Arena, a: V3, b: V3) -> V3 {
    let term = |ar: &mut Arena, i: usize, j: usize| {
        let x = ar.mul(a[i], b[j]);
        let y = ar.mul(a[j], b[i]);
        ar.sub(x, y)
    };
    [term(ar, 1, 2), term(ar, 2, 0), term(ar, 0, 1)]
}

/// `m · v` with a constant matrix.
pub(crate) fn cmat_vec(ar: &mut Arena, m: &Matrix3<f64>, v: V3) -> V3 {
    let mut out = zero(ar);
    for (i, o) in out.iter_mut().enumerate() {
        let mut acc = ar.zero();
        for (j, &vj) in v.iter().enumerate() {
            let c = ar.constant(m[(i, j)]);
            let t = ar.mul(c, vj);
            acc = ar.add(acc, t);
        }
        *o = acc;
    }
    out
}

/// `m · v` with a matrix of expressions.
pub(crate) fn mat_vec(ar: &mut Arena, m: &M3, v: V3) -> V3 {
    let mut out = zero(ar);
    for (i, o) in out.iter_mut().enumerate() {
        let t = [ar.mul(m[i][0], v[0]), ar.mul(m[i][1], v[1]), ar.mul(m[i][2], v[2])];
        *o = ar.sum(t);
    }
    out
}

/// `mᵀ · v` with a matrix of expressions.
pub(crate) fn mat_t_vec(ar: &mut Arena, m: &M3, v: V3) -> V3 {
    let mut out = zero(ar);
    for (i, o) in out.iter_mut().enumerate() {
        let t = [ar.mul(m[0][i], v[0]), ar.mul(m[1][i], v[1]), ar.mul(m[2][i], v[2])];
        *o = ar.sum(t);
    }
    out
}

/// `a · b` for matrices of expressions.
pub(crate) fn mat_mat(ar: &mut Arena, a: &M3, b: &M3) -> M3 {
    let mut out = [[ar.zero(); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, o) in row.iter_mut().enumerate() {
            let t = [ar.mul(a[i][0], b[0][j]), ar.mul(a[i][1], b[1][j]), ar.mul(a[i][2], b[2][j])];
            *o = ar.sum(t);
        }
    }
    out
}

pub(crate) fn cmat(ar: &mut Arena, m: &Matrix3<f64>) -> M3 {
    let mut out = [[ar.zero(); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, o) in row.iter_mut().enumerate() {
            *o = ar.constant(m[(i, j)]);
        }
    }
    out
}

/// The rotation by angle `q` about the unit axis `k` with `s = sin q`, `c = cos q`:
/// `R = k kᵀ + (I − k kᵀ) c + [k]× s`, entry by entry so that constant parts fold
/// (about z: `[[c, −s, 0], [s, c, 0], [0, 0, 1]]` exactly).
pub(crate) fn axis_rotation(ar: &mut Arena, k: &Vector3<f64>, s: ExprId, c: ExprId) -> M3 {
    let skew = Matrix3::new(0.0, -k.z, k.y, k.z, 0.0, -k.x, -k.y, k.x, 0.0);
    let kk = k * k.transpose();
    let mut out = [[ar.zero(); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, o) in row.iter_mut().enumerate() {
            let delta = if i == j { 1.0 } else { 0.0 };
            let a = ar.constant(kk[(i, j)]);
            let b = ar.constant(delta - kk[(i, j)]);
            let d = ar.constant(skew[(i, j)]);
            let bc = ar.mul(b, c);
            let ds = ar.mul(d, s);
            let t = ar.add(a, bc);
            *o = ar.add(t, ds);
        }
    }
    out
}

/// `U = [ω̇]× + ω ωᵀ − |ω|² I`, so that `U a = ω̇ × a + ω × (ω × a)`: the acceleration of a
/// point fixed in a body relative to its origin. Built once per body, it serves every such
/// point (the next joint's origin, the centre of mass or first moment) at nine products
/// each, where the two cross products take twelve.
pub(crate) fn spin(ar: &mut Arena, w: V3, wd: V3) -> M3 {
    let [x, y, z] = w;
    let (xx, yy, zz) = (ar.mul(x, x), ar.mul(y, y), ar.mul(z, z));
    let (xy, xz, yz) = (ar.mul(x, y), ar.mul(x, z), ar.mul(y, z));
    let mut diagonal = |a, b| {
        let s = ar.add(a, b);
        ar.neg(s)
    };
    let d = [diagonal(yy, zz), diagonal(xx, zz), diagonal(xx, yy)];
    [
        [d[0], ar.sub(xy, wd[2]), ar.add(xz, wd[1])],
        [ar.add(xy, wd[2]), d[1], ar.sub(yz, wd[0])],
        [ar.sub(xz, wd[1]), ar.add(yz, wd[0]), d[2]],
    ]
}
