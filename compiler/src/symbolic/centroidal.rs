//! The centroidal momentum in symbols (Orin and Goswami; Pinocchio's `computeCentroidalMap`,
//! `computeCentroidalMapTimeVariation` and `data.Ig`): the map `A_G` (6 × nv, linear then
//! angular) with `h_G = A_G v` the robot's momentum about its centre of mass in world axes,
//! the bias `Ȧ_G v`, and the composite rigid-body inertia at the centre of mass.
//!
//! The map goes one column per joint through the composite inertia of the subtree it moves,
//! about the world's origin in world axes (`m`, `h = m c`, `I_O`, summed from the leaves):
//! a joint's twist at the origin `V = (o × z, z)` (revolute) or `(z, 0)` (prismatic) gives the
//! subtree's momentum `p = m v + ω × h`, `k_O = I_O ω + h × v`, and the column
//! `(p, k_O − c × p)`; a floating base's six columns the same for the whole robot and the
//! base's twist, followers onto their leaders (`J S`). The bias is the momentum's rate at
//! `q̈ = 0`, body by body: `Σ m aᵢ` and `Σ (Iᵢ ω̇ᵢ + ωᵢ × Iᵢ ωᵢ + mᵢ cᵢ × aᵢ) − c × Σ mᵢ aᵢ`,
//! the bodies' accelerations from `frames.rs`' outward recursion. Rotors (armature) are not
//! bodies here, as Pinocchio's model has none.

use super::chain::SymJoint;
use super::kinematics::World;
use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId};
use crate::model::{Inertial, JointKind, Robot};

/// The centroidal quantities, as nodes.
#[derive(Debug, Clone)]
pub struct Centroidal {
    /// `A_G`, 6 × nv: `h_G = A_G v`, linear momentum then angular momentum about the centre
    /// of mass, world axes.
    pub map: Vec<Vec<ExprId>>,
    /// `Ȧ_G v`, 6: the momentum's rate at `q̈ = 0`.
    pub bias: Vec<ExprId>,
    /// The composite rigid-body inertia at the centre of mass, world axes, 6 × 6
    /// (`[m 1, 0; 0, I_G]`, Pinocchio's `data.Ig`).
    pub inertia: Vec<Vec<ExprId>>,
}

/// A spatial inertia about the world's origin in world axes: `(m, h = m c, I_O)`.
#[derive(Clone, Copy)]
struct Spatial {
    m: f64,
    h: V3,
    i: M3,
}

fn add(ar: &mut Arena, a: Spatial, b: Spatial) -> Spatial {
    let mut i = a.i;
    for (r, row) in i.iter_mut().enumerate() {
        for (c, x) in row.iter_mut().enumerate() {
            *x = ar.add(*x, b.i[r][c]);
        }
    }
    Spatial { m: a.m + b.m, h: vector::add(ar, a.h, b.h), i }
}

/// `R I Rᵀ` of a symmetric `I`.
fn rotated(ar: &mut Arena, r: &M3, inertia: &M3) -> M3 {
    let ri = vector::mat_mat(ar, r, inertia);
    // Symmetric: the upper triangle, mirrored (one node for `[a][b]` and `[b][a]`).
    let mut out = [[ar.zero(); 3]; 3];
    for a in 0..3 {
        for b in a..3 {
            let x = vector::dot(ar, ri[a], r[b]);
            out[a][b] = x;
            out[b][a] = x;
        }
    }
    out
}

/// A body at `(r, p)`: its centre in the world, `R I_c Rᵀ`, and its spatial inertia about the
/// world's origin, `I_O = R I_c Rᵀ + m (|c|² 1 − c cᵀ)`.
fn body(ar: &mut Arena, b: &Inertial, r: &M3, p: V3) -> (V3, M3, Spatial) {
    let local = vector::constant(ar, &b.com);
    let rc = vector::mat_vec(ar, r, local);
    let c = vector::add(ar, p, rc);
    let constant = vector::cmat(ar, &b.inertia);
    let ic = rotated(ar, r, &constant);
    let m = ar.constant(b.mass);
    let h = vector::scale(ar, m, c);
    // m (|c|² 1 − c cᵀ) = [h]× [c]×ᵀ, entry by entry.
    let cc = vector::dot(ar, c, c);
    let mut i = ic;
    for a in 0..3 {
        for k in a..3 {
            let outer = ar.mul(h[a], c[k]);
            let shift = if a == k {
                let mcc = ar.mul(m, cc);
                ar.sub(mcc, outer)
            } else {
                ar.neg(outer)
            };
            let x = ar.add(ic[a][k], shift);
            i[a][k] = x;
            i[k][a] = x;
        }
    }
    (c, ic, Spatial { m: b.mass, h, i })
}

/// The momentum `(p, k_O)` of `s` moving with the twist `(v, ω)` at the world's origin.
fn momentum(ar: &mut Arena, s: &Spatial, v: V3, w: V3) -> (V3, V3) {
    let m = ar.constant(s.m);
    let mv = vector::scale(ar, m, v);
    let wh = vector::cross(ar, w, s.h);
    let iw = vector::mat_vec(ar, &s.i, w);
    let hv = vector::cross(ar, s.h, v);
    (vector::add(ar, mv, wh), vector::add(ar, iw, hv))
}

/// The centroidal quantities of `robot` (of total mass `total`).
///
/// On a floating base none of them depends on where the base is, and they turn with it (the
/// equations are the same in any axes): they are built in the base's frame — every body's
/// pose relative to the base, the base's coordinates and quaternion in no node — and turned
/// into the world's axes at the end by the base's `R` (`A_G` and `Ȧ_G v` per column, `I_G`
/// as `R I_G Rᵀ`); HyQ's map 1616 → 1256 multiplications, its bias 1855 → 1442.
pub(crate) fn centroidal(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    world: &World,
    total: f64,
) -> Centroidal {
    let moved;
    let (world, turn) = if robot.floating.is_some() {
        moved = World::in_base_frame(ar, robot, joints);
        (&moved, Some(world.base.0))
    } else {
        (world, None)
    };
    let n = robot.joints.len();
    let bodies: Vec<(V3, M3, Spatial)> = robot
        .joints
        .iter()
        .zip(&world.bodies)
        .map(|(j, (r, p, _))| body(ar, &j.body, r, *p))
        .collect();
    let base = robot.floating.as_ref().map(|b| body(ar, b, &world.base.0, world.base.1));
    // Composite inertias of the subtrees, leaves first.
    let mut composite: Vec<Spatial> = bodies.iter().map(|b| b.2).collect();
    for i in (0..n).rev() {
        if let Some(p) = robot.joints[i].parent {
            composite[p] = add(ar, composite[p], composite[i]);
        }
    }
    let zero = vector::zero(ar);
    let nothing = Spatial { m: 0.0, h: zero, i: [[ar.zero(); 3]; 3] };
    let mut all = base.map_or(nothing, |b| b.2);
    for i in (0..n).filter(|&i| robot.joints[i].parent.is_none()) {
        all = add(ar, all, composite[i]);
    }
    // The centre of mass in these frames, `h / m` (the origin where nothing has mass).
    let com = if total > 0.0 { vector::scale_const(ar, 1.0 / total, all.h) } else { zero };
    let column = |ar: &mut Arena, s: &Spatial, v: V3, w: V3| -> [ExprId; 6] {
        let (p, k) = momentum(ar, s, v, w);
        let cp = vector::cross(ar, com, p);
        let ncp = cp.map(|x| ar.neg(x));
        let k = vector::add(ar, k, ncp);
        [p[0], p[1], p[2], k[0], k[1], k[2]]
    };
    let chain: Vec<[ExprId; 6]> = (0..n)
        .map(|j| {
            let (_, o, z) = world.bodies[j];
            let (v, w) = match joints[j].kind {
                JointKind::Revolute => (vector::cross(ar, o, z), z),
                JointKind::Prismatic => (z, zero),
            };
            column(ar, &composite[j], v, w)
        })
        .collect();
    let rows: Vec<Vec<ExprId>> = (0..6).map(|r| chain.iter().map(|c| c[r]).collect()).collect();
    let rows = super::mimic::Selection::new(robot).jacobian(ar, rows);
    let map = if robot.floating.is_some() {
        let (r, p) = world.base;
        let mut out = vec![vec![ar.zero(); robot.nv()]; 6];
        for k in 0..3 {
            let axis = [r[0][k], r[1][k], r[2][k]];
            let linear = column(ar, &all, axis, zero);
            let v = vector::cross(ar, p, axis);
            let angular = column(ar, &all, v, axis);
            for row in 0..6 {
                out[row][k] = linear[row];
                out[row][3 + k] = angular[row];
                out[row][6..].copy_from_slice(&rows[row]);
            }
        }
        out
    } else {
        rows
    };

    // The bias: each body's momentum rate at q̈ = 0.
    let mut force = zero;
    let mut moment = zero;
    let mut rate = |ar: &mut Arena, mass: f64, c: V3, ic: &M3, m: (V3, V3, V3, V3)| {
        let (w, _, wd, a) = m;
        let mc = ar.constant(mass);
        let f = vector::scale(ar, mc, a);
        let iwd = vector::mat_vec(ar, ic, wd);
        let iw = vector::mat_vec(ar, ic, w);
        let gyro = vector::cross(ar, w, iw);
        let cf = vector::cross(ar, c, f);
        let t = vector::add(ar, iwd, gyro);
        let t = vector::add(ar, t, cf);
        force = vector::add(ar, force, f);
        moment = vector::add(ar, moment, t);
    };
    if let (Some(b), Some((c, ic, _))) = (&robot.floating, &base)
        && (b.mass != 0.0 || b.inertia != nalgebra::Matrix3::zeros())
    {
        let m = super::frames::motion(ar, robot, joints, world, None, *c, false);
        rate(ar, b.mass, *c, ic, m);
    }
    for (i, (c, ic, _)) in bodies.iter().enumerate() {
        let b = &robot.joints[i].body;
        if b.mass == 0.0 && b.inertia == nalgebra::Matrix3::zeros() {
            continue;
        }
        let m = super::frames::motion(ar, robot, joints, world, Some(i), *c, false);
        rate(ar, b.mass, *c, ic, m);
    }
    let cf = vector::cross(ar, com, force);
    let ncf = cf.map(|x| ar.neg(x));
    let k = vector::add(ar, moment, ncf);
    let bias = force.into_iter().chain(k).collect();

    // [m 1, 0; 0, I_G] with I_G = I_O − m (|c|² 1 − c cᵀ).
    let mut inertia = vec![vec![ar.zero(); 6]; 6];
    let m = ar.constant(total);
    for (d, row) in inertia.iter_mut().take(3).enumerate() {
        row[d] = m;
    }
    let cc = vector::dot(ar, com, com);
    for a in 0..3 {
        for b in a..3 {
            let mc = ar.mul(m, com[b]);
            let outer = ar.mul(mc, com[a]);
            let shift = if a == b {
                let mcc = ar.mul(m, cc);
                ar.sub(mcc, outer)
            } else {
                ar.neg(outer)
            };
            let x = ar.sub(all.i[a][b], shift);
            inertia[3 + a][3 + b] = x;
            inertia[3 + b][3 + a] = x;
        }
    }
    let Some(r) = turn else {
        return Centroidal { map, bias, inertia };
    };
    let turned = |ar: &mut Arena, x: [ExprId; 6]| {
        let lin = vector::mat_vec(ar, &r, [x[0], x[1], x[2]]);
        let ang = vector::mat_vec(ar, &r, [x[3], x[4], x[5]]);
        [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]]
    };
    let mut world_map = map.clone();
    for c in 0..map[0].len() {
        let column = turned(ar, core::array::from_fn(|k| map[k][c]));
        for (k, x) in column.into_iter().enumerate() {
            world_map[k][c] = x;
        }
    }
    let bias = turned(ar, core::array::from_fn(|k| bias[k])).to_vec();
    let ig: M3 = core::array::from_fn(|a| core::array::from_fn(|b| inertia[3 + a][3 + b]));
    let ig = rotated(ar, &r, &ig);
    for (row, turned) in inertia[3..].iter_mut().zip(ig) {
        row[3..].copy_from_slice(&turned);
    }
    Centroidal { map: world_map, bias, inertia }
}
