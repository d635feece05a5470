//! The configuration space of a model whose configuration `q` has `NQ` coordinates and
//! whose velocity `v` has `NV`, Pinocchio's operations on it: [`neutral`], [`integrate`]
//! and [`difference`].
//!
//! Two shapes are meant: a fixed base (`NQ == NV`: `q` is a vector, and these are `0`,
//! `q + v dt` and `q1 − q0`), and a floating base (`NQ == NV + 1`, `NV ≥ 6`: Pinocchio's
//! free-flyer first, `q = [x, y, z, qx, qy, qz, qw, joints…]`, the base origin in the world
//! and the unit quaternion world ← base, and `v = [linear, angular, rates…]`, the base's
//! twist in its own axes). The base moves along its body twist by SE(3)'s exponential,
//! `T · exp(v dt)`, and two poses are compared by its logarithm, `log(T0⁻¹ T1)`. Any other
//! pair of lengths gives NaN: nothing here can panic.
//!
//! This file is written verbatim into every floating-base crate `symdyn build` emits (as
//! `src/configuration.rs`, beside `trig.rs`): it depends on nothing but `libm`.

/// Whether `(nq, nv)` is a floating base's: seven configuration and six velocity
/// coordinates of the base before the joints'.
#[must_use]
pub const fn is_floating(nq: usize, nv: usize) -> bool {
    nq == nv + 1 && nv >= 6
}

/// The reference configuration: every joint at zero, a floating base at the world's origin,
/// unturned (`[0, 0, 0, 0, 0, 0, 1, 0, …]`).
#[must_use]
pub fn neutral<const NQ: usize, const NV: usize>() -> [f64; NQ] {
    let mut q = [0.0; NQ];
    if is_floating(NQ, NV) {
        if let Some(w) = q.get_mut(6) {
            *w = 1.0;
        }
    } else if NQ != NV {
        q = [f64::NAN; NQ];
    }
    q
}

/// `q` moved along the velocity `v` for `dt` (Pinocchio's `integrate(q, v dt)`): the joints
/// by `v dt`, a floating base by the exponential of its body twist, `T · exp(v dt)`, its
/// quaternion normalised (a zero quaternion gives NaN).
#[must_use]
pub fn integrate<const NQ: usize, const NV: usize>(
    q: &[f64; NQ],
    v: &[f64; NV],
    dt: f64,
) -> [f64; NQ] {
    let Some((first, k)) = offsets(NQ, NV) else { return [f64::NAN; NQ] };
    let mut out = *q;
    for (x, dx) in out.iter_mut().skip(first).zip(v.iter().skip(k)) {
        *x += dx * dt;
    }
    if first > 0 {
        let (p0, r0) = pose(q);
        let u = [v[0] * dt, v[1] * dt, v[2] * dt];
        let w = [v[3] * dt, v[4] * dt, v[5] * dt];
        // exp: the rotation by ω (a half-angle quaternion), the translation V(ω) u.
        let t2 = dot(w, w);
        let t = libm::sqrt(t2);
        let (a, b) = if t < 1e-4 {
            (0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0)
        } else {
            let h = libm::sin(0.5 * t);
            (2.0 * h * h / t2, (t - libm::sin(t)) / (t2 * t))
        };
        let wu = cross(w, u);
        let wwu = cross(w, wu);
        let vu: [f64; 3] = core::array::from_fn(|i| u[i] + a * wu[i] + b * wwu[i]);
        let moved = rotate(r0, vu);
        let s = if t < 1e-4 { 0.5 - t2 / 48.0 } else { libm::sin(0.5 * t) / t };
        let dq = [s * w[0], s * w[1], s * w[2], libm::cos(0.5 * t)];
        let r = unit(multiply(r0, dq));
        for i in 0..3 {
            out[i] = p0[i] + moved[i];
        }
        out[3..7].copy_from_slice(&r);
    }
    out
}

/// The velocity that takes `q0` to `q1` in unit time (Pinocchio's `difference`): the
/// inverse of [`integrate`], `integrate(q0, difference(q0, q1), 1)` is `q1`'s pose (its
/// quaternion possibly `q1`'s negated: the same rotation); a floating base's part is
/// `log(T0⁻¹ T1)`, the shorter way round.
#[must_use]
pub fn difference<const NQ: usize, const NV: usize>(q0: &[f64; NQ], q1: &[f64; NQ]) -> [f64; NV] {
    let Some((first, k)) = offsets(NQ, NV) else { return [f64::NAN; NV] };
    let mut v = [0.0; NV];
    for (i, x) in v.iter_mut().skip(k).enumerate() {
        *x = q1[first + i] - q0[first + i];
    }
    if first > 0 {
        let ((p0, r0), (p1, r1)) = (pose(q0), pose(q1));
        // T0⁻¹ T1: the rotation r0* r1, the translation r0ᵀ (p1 − p0).
        let mut r = multiply(conjugate(r0), r1);
        if r[3] < 0.0 {
            r = r.map(|x| -x);
        }
        let d = rotate(conjugate(r0), [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]]);
        // log of the rotation: θ = 2 atan2(|r_xyz|, r_w), ω = θ r_xyz / |r_xyz|.
        let s = libm::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        let h = libm::atan2(s, r[3]);
        let scale = if s < 1e-8 { 2.0 / r[3] } else { 2.0 * h / s };
        let w = [scale * r[0], scale * r[1], scale * r[2]];
        // V(ω)⁻¹ = I − ½[ω]× + c [ω]×², c = (1 − (θ/2) cot(θ/2)) / θ².
        let t2 = dot(w, w);
        let c = if t2 < 1e-8 { 1.0 / 12.0 + t2 / 720.0 } else { (1.0 - h * r[3] / s) / t2 };
        let wd = cross(w, d);
        let wwd = cross(w, wd);
        for i in 0..3 {
            v[i] = d[i] - 0.5 * wd[i] + c * wwd[i];
            v[3 + i] = w[i];
        }
    }
    v
}

/// The time derivative of the configuration at velocity `v`: `v` itself on a fixed base; a
/// floating base's origin moves at `R v_linear` (world axes), its quaternion at
/// `½ q ⊗ (ω, 0)` (for any norm of `q`, which it keeps to first order). What an integrator
/// of `q` in its coordinates (the runtime's `Arm`, RK4) steps with.
#[must_use]
pub fn rate<const NQ: usize, const NV: usize>(q: &[f64; NQ], v: &[f64; NV]) -> [f64; NQ] {
    let Some((first, k)) = offsets(NQ, NV) else { return [f64::NAN; NQ] };
    let mut out = [0.0; NQ];
    for (x, dx) in out.iter_mut().skip(first).zip(v.iter().skip(k)) {
        *x = *dx;
    }
    if first > 0 {
        let (_, r) = pose(q);
        let p = rotate(r, [v[0], v[1], v[2]]);
        let d = multiply([q[3], q[4], q[5], q[6]], [v[3], v[4], v[5], 0.0]);
        out[..3].copy_from_slice(&p);
        for i in 0..4 {
            out[3 + i] = 0.5 * d[i];
        }
    }
    out
}

/// `q` with a floating base's quaternion scaled to unit norm (a fixed base's unchanged).
#[must_use]
pub fn normalised<const NQ: usize, const NV: usize>(q: &[f64; NQ]) -> [f64; NQ] {
    let mut out = *q;
    if is_floating(NQ, NV) {
        let r = unit([q[3], q[4], q[5], q[6]]);
        out[3..7].copy_from_slice(&r);
    }
    out
}

/// Where the joints start in `q` and in `v`, `None` for lengths that are neither shape.
fn offsets(nq: usize, nv: usize) -> Option<(usize, usize)> {
    if is_floating(nq, nv) {
        Some((7, 6))
    } else if nq == nv {
        Some((0, 0))
    } else {
        None
    }
}

/// The base origin and its quaternion `[x, y, z, w]`, normalised, from `q` (`q.len() ≥ 7`).
fn pose(q: &[f64]) -> ([f64; 3], [f64; 4]) {
    ([q[0], q[1], q[2]], unit([q[3], q[4], q[5], q[6]]))
}

fn unit(r: [f64; 4]) -> [f64; 4] {
    let n = libm::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    let k = if n > 0.0 { 1.0 / n } else { f64::NAN };
    r.map(|x| x * k)
}

fn conjugate(r: [f64; 4]) -> [f64; 4] {
    [-r[0], -r[1], -r[2], r[3]]
}

/// The Hamilton product `a ⊗ b` of quaternions `[x, y, z, w]`.
fn multiply(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let (av, bv) = ([a[0], a[1], a[2]], [b[0], b[1], b[2]]);
    let c = cross(av, bv);
    let xyz: [f64; 3] = core::array::from_fn(|i| a[3] * bv[i] + b[3] * av[i] + c[i]);
    [xyz[0], xyz[1], xyz[2], a[3] * b[3] - dot(av, bv)]
}

/// `x` rotated by the unit quaternion `r`: `x + 2w (r × x) + 2 r × (r × x)`.
fn rotate(r: [f64; 4], x: [f64; 3]) -> [f64; 3] {
    let rv = [r[0], r[1], r[2]];
    let t = cross(rv, x);
    let u = cross(rv, t);
    core::array::from_fn(|i| x[i] + 2.0 * (r[3] * t[i] + u[i]))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn difference_inverts_integrate_on_a_floating_base() {
        let q0 =
            integrate::<9, 8>(&neutral::<9, 8>(), &[0.3, -0.2, 0.5, 0.4, -1.1, 0.7, 0.1, 0.2], 1.0);
        for scale in [1e-9, 1e-3, 0.5, 1.5] {
            let v: [f64; 8] = core::array::from_fn(|i| scale * libm::sin((i as f64) * 0.7 + 0.3));
            let q1 = integrate(&q0, &v, 1.0);
            let back: [f64; 8] = difference(&q0, &q1);
            for (a, b) in back.iter().zip(&v) {
                assert!((a - b).abs() < 1e-12, "{back:?} vs {v:?}");
            }
        }
    }

    /// Past half a turn the logarithm goes the shorter way: the same pose, its quaternion
    /// possibly negated.
    #[test]
    fn difference_takes_the_shorter_way_round() {
        let q0 = integrate::<7, 6>(&neutral::<7, 6>(), &[0.3, -0.2, 0.5, 0.4, -1.1, 0.7], 1.0);
        let v = [0.2, 0.1, -0.3, 2.0, -2.5, 1.0]; // |ω| = 3.35 rad > π
        let q1 = integrate(&q0, &v, 1.0);
        let back: [f64; 6] = difference(&q0, &q1);
        let angle = libm::sqrt(dot([back[3], back[4], back[5]], [back[3], back[4], back[5]]));
        assert!(angle < core::f64::consts::PI, "{angle}");
        let again = integrate(&q0, &back, 1.0);
        let sign = if again[6] * q1[6] < 0.0 { -1.0 } else { 1.0 };
        for i in 0..7 {
            let want = if (3..7).contains(&i) { sign * q1[i] } else { q1[i] };
            assert!((again[i] - want).abs() < 1e-12, "{again:?} vs {q1:?}");
        }
    }

    #[test]
    fn a_fixed_base_is_a_vector_space_and_other_shapes_are_nan() {
        let q = integrate(&[1.0, 2.0], &[0.5, -1.0], 2.0);
        assert_eq!(q, [2.0, 0.0]);
        assert_eq!(difference::<2, 2>(&[1.0, 2.0], &[2.0, 0.0]), [1.0, -2.0]);
        assert_eq!(neutral::<2, 2>(), [0.0, 0.0]);
        assert!(neutral::<3, 1>().iter().all(|x| x.is_nan()));
        assert!(integrate(&[0.0; 3], &[0.0; 1], 1.0).iter().all(|x| x.is_nan()));
        assert_eq!(neutral::<7, 6>(), [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        // A seven-joint arm is not a floating base: nothing of its q is a quaternion.
        let q = [0.5; 7];
        assert_eq!(normalised::<7, 7>(&q), q);
        assert_eq!(rate(&q, &[0.25; 7]), [0.25; 7]);
    }

    #[test]
    fn the_rate_is_the_derivative_of_integrate() {
        let q = [0.1, 0.2, 0.3, 0.2, -0.1, 0.3, 0.9, 0.4];
        let v = [0.4, -0.3, 0.2, 0.9, -0.5, 1.3, -0.7];
        let h = 1e-6;
        let (a, b) = (integrate(&q, &v, h), integrate(&q, &v, -h));
        // integrate normalises the quaternion; the rate is of the normalised q.
        let qn = normalised::<8, 7>(&q);
        let r = rate(&qn, &v);
        for i in 0..8 {
            let d = (a[i] - b[i]) / (2.0 * h);
            assert!((d - r[i]).abs() < 1e-8, "{i}: {d} vs {}", r[i]);
        }
    }

    #[test]
    fn a_constant_body_twist_is_the_limit_of_small_steps() {
        // Moving in the body frame for unit time by one exponential or by many small ones.
        let v = [0.4, -0.3, 0.2, 0.9, -0.5, 1.3];
        let q0 = [0.1, 0.2, 0.3, 0.2, -0.1, 0.3, 0.9];
        let once = integrate(&q0, &v, 1.0);
        let mut q = q0;
        for _ in 0..1000 {
            q = integrate(&q, &v, 1e-3);
        }
        for (a, b) in once.iter().zip(&q) {
            assert!((a - b).abs() < 1e-12, "{once:?} vs {q:?}");
        }
        // The base rotates about its own axis ω: the axis is fixed by the motion.
        let w = [v[3], v[4], v[5]];
        let (_, r0) = pose(&q0);
        let (_, r1) = pose(&once);
        let (a, b) = (rotate(r0, w), rotate(r1, w));
        for i in 0..3 {
            assert!((a[i] - b[i]).abs() < 1e-12);
        }
    }
}
