//! The joint-space inertia matrix built directly by the composite-rigid-body method:
//! composite mass, first moment and rotational inertia accumulated from the leaves, then
//! each column as the force a unit acceleration of joint `j` needs, carried down the joints
//! that support `j` (the other entries of the column are the tree's structural zeros).
//! Symmetric by construction (the lower triangle mirrors the upper).

use super::chain::{self, SymJoint};
use super::inertials::{Body, Inertials};
use super::mimic::Selection;
use super::vector::{self, M3};
use crate::expr::{Arena, ExprId};
use crate::model::{JointKind, Robot};

/// A composite body in some frame: mass, first moment `h = m c` and inertia about the
/// origin — a body's own parameters to start with.
type Composite = Body;

#[allow(clippy::needless_range_loop)] // fills both triangles at once
fn sym_entries(ar: &mut Arena, f: impl Fn(&mut Arena, usize, usize) -> ExprId) -> M3 {
    let mut out = [[ar.zero(); 3]; 3];
    for i in 0..3 {
        for j in i..3 {
            let v = f(ar, i, j);
            out[i][j] = v;
            out[j][i] = v;
        }
    }
    out
}

/// `r a rᵀ` for a symmetric `a`.
fn rotate_sym(ar: &mut Arena, r: &M3, a: &M3) -> M3 {
    let ra = vector::mat_mat(ar, r, a);
    sym_entries(ar, |ar, i, j| {
        let t = [ar.mul(ra[i][0], r[j][0]), ar.mul(ra[i][1], r[j][1]), ar.mul(ra[i][2], r[j][2])];
        ar.sum(t)
    })
}

/// The composite `x` of body `child`'s frame, seen from the parent body's frame.
fn to_parent(ar: &mut Arena, child: &SymJoint, x: &Composite) -> Composite {
    // Through the motion.
    let h1 = vector::mat_vec(ar, &child.rm, x.h);
    let io1 = rotate_sym(ar, &child.rm, &x.io);
    // Shift the reference point by p: I + m(|p|² − ppᵀ) + 2(p·h)I − p hᵀ − h pᵀ.
    let p = child.p;
    let pp = vector::dot(ar, p, p);
    let ph = vector::dot(ar, p, h1);
    let m = x.mass;
    let io2 = sym_entries(ar, |ar, i, j| {
        let mut acc = io1[i][j];
        let ppij = ar.mul(p[i], p[j]);
        let phij = ar.mul(p[i], h1[j]);
        let hpij = ar.mul(h1[i], p[j]);
        if i == j {
            let d = ar.sub(pp, ppij);
            let md = ar.mul(m, d);
            acc = ar.add(acc, md);
            let two = ar.constant(2.0);
            let t = ar.mul(two, ph);
            let t = ar.sub(t, phij);
            let t = ar.sub(t, hpij);
            ar.add(acc, t)
        } else {
            let mp = ar.mul(m, ppij);
            acc = ar.sub(acc, mp);
            let t = ar.add(phij, hpij);
            ar.sub(acc, t)
        }
    });
    let mp = vector::scale(ar, m, p);
    let h2 = vector::add(ar, h1, mp);
    // Through the constant rotation.
    let rf = vector::cmat(ar, &child.rf);
    Composite {
        mass: x.mass,
        h: vector::cmat_vec(ar, &child.rf, h2),
        io: rotate_sym(ar, &rf, &io2),
    }
}

/// `M(q)` of the bodies and motors `inertials` over the independent joints, armature
/// included; `[i][j]` and `[j][i]` are one node, and an entry of two joints on different
/// branches (neither supporting the other) is the literal zero.
pub(crate) fn inertia(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    inertials: &Inertials,
) -> Vec<Vec<ExprId>> {
    let parents: Vec<Option<usize>> = robot.joints.iter().map(|j| j.parent).collect();
    let base = inertials.base.clone();
    let (m, base_blocks) = inertia_of(ar, joints, &parents, inertials.bodies.clone(), base);
    let selection = Selection::new(robot);
    let mut m = selection.inertia(ar, m);
    inertials.add_armature_inertia(ar, &mut m);
    let Some((bb, bc)) = base_blocks else { return m };
    // A floating base: its 6 × 6 block, its rows against the independent joints (`· S`),
    // then the joints' block.
    let bj = selection.jacobian(ar, bc);
    let n = m.len();
    let mut full = vec![vec![ar.zero(); n + 6]; n + 6];
    for r in 0..6 {
        full[r][..6].copy_from_slice(&bb[r]);
        for k in 0..n {
            full[r][6 + k] = bj[r][k];
            full[6 + k][r] = bj[r][k];
        }
    }
    for (i, row) in m.into_iter().enumerate() {
        full[6 + i][6..].copy_from_slice(&row);
    }
    full
}

/// The floating base's blocks of `M`: its own 6 × 6 (rows and columns linear, then
/// angular) and its rows against each chain joint.
type BaseBlocks = (Vec<Vec<ExprId>>, Vec<Vec<ExprId>>);

/// `M(q)` without armature of the given bodies (one per joint, in its frame) over the tree
/// `parents`, and with a floating base (its body `base`) the base's blocks.
fn inertia_of(
    ar: &mut Arena,
    joints: &[SymJoint],
    parents: &[Option<usize>],
    bodies: Vec<Composite>,
    base: Option<Composite>,
) -> (Vec<Vec<ExprId>>, Option<BaseBlocks>) {
    let n = joints.len();
    // Composite bodies from the leaves in: each body plus its children's composites, which
    // come after it (children after their parents).
    let mut composites: Vec<Option<Composite>> = (0..n).map(|_| None).collect();
    for (i, mut c) in bodies.into_iter().enumerate().rev() {
        for child in (i + 1..n).filter(|&k| parents[k] == Some(i)) {
            let Some(x) = composites[child].as_ref() else { continue };
            let x = to_parent(ar, &joints[child], x);
            add_composite(ar, &mut c, &x);
        }
        composites[i] = Some(c);
    }

    let mut m = vec![vec![ar.zero(); n]; n];
    let mut base_columns = vec![vec![ar.zero(); n]; 6];
    for j in 0..n {
        let Some(c) = composites[j].as_ref() else { continue };
        let joint = &joints[j];
        let (mut f, mut nn) = match joint.kind {
            JointKind::Revolute => {
                (vector::cross(ar, joint.k, c.h), vector::mat_vec(ar, &c.io, joint.k))
            }
            JointKind::Prismatic => {
                (vector::scale(ar, c.mass, joint.k), vector::cross(ar, c.h, joint.k))
            }
        };
        m[j][j] = chain::project(ar, joint, f, nn);
        // Down the joints that support j: the force a unit acceleration of j needs, at each.
        let mut child = j;
        while let Some(i) = parents[child] {
            (f, nn) = chain::to_parent(ar, &joints[child], f, nn);
            let v = chain::project(ar, &joints[i], f, nn);
            m[i][j] = v;
            m[j][i] = v;
            child = i;
        }
        // And on to a floating base: the wrench it must supply, in its axes.
        if base.is_some() {
            (f, nn) = chain::to_parent(ar, &joints[child], f, nn);
            for r in 0..3 {
                base_columns[r][j] = f[r];
                base_columns[3 + r][j] = nn[r];
            }
        }
    }
    let Some(mut total) = base else { return (m, None) };
    // The whole robot as one composite on the base: `f = m a + α × h`, `n = I α + h × a`.
    for root in (0..n).filter(|&k| parents[k].is_none()) {
        let Some(x) = composites[root].as_ref() else { continue };
        let x = to_parent(ar, &joints[root], x);
        add_composite(ar, &mut total, &x);
    }
    let zero = ar.zero();
    let mut bb = vec![vec![zero; 6]; 6];
    let h = total.h;
    for r in 0..3 {
        bb[r][r] = total.mass;
        for c in 0..3 {
            bb[3 + r][3 + c] = total.io[r][c];
        }
    }
    // [h]× in the angular rows' linear columns, its transpose in the linear rows' angular ones.
    let skew = [[zero, ar.neg(h[2]), h[1]], [h[2], zero, ar.neg(h[0])], [ar.neg(h[1]), h[0], zero]];
    for r in 0..3 {
        for c in 0..3 {
            bb[3 + r][c] = skew[r][c];
            bb[c][3 + r] = skew[r][c];
        }
    }
    (m, Some((bb, base_columns)))
}

/// `c += x`, entry by entry.
fn add_composite(ar: &mut Arena, c: &mut Composite, x: &Composite) {
    c.mass = ar.add(c.mass, x.mass);
    c.h = vector::add(ar, c.h, x.h);
    for r in 0..3 {
        for s in 0..3 {
            c.io[r][s] = ar.add(c.io[r][s], x.io[r][s]);
        }
    }
}
