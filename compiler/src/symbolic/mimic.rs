//! Mimic joints in symbols: the chain's functions mapped onto the independent joints by the
//! selection `S` (chain rates = `S qd`): forces `Sᵀ τ`, inertia `Sᵀ M S`, Jacobian `J S`.
//! Without mimic joints `S` is the identity and every map returns its input unchanged.

use crate::expr::{Arena, ExprId};
use crate::model::Robot;

/// The sparse selection: for each chain joint, its independent column and multiplier.
#[derive(Debug)]
pub(crate) struct Selection {
    rows: Vec<(usize, f64)>,
    dof: usize,
    identity: bool,
}

impl Selection {
    pub(crate) fn new(robot: &Robot) -> Selection {
        let s = robot.selection();
        let rows = (0..s.nrows())
            .map(|i| {
                let k = (0..s.ncols()).find(|&k| s[(i, k)] != 0.0).unwrap_or(0);
                (k, s[(i, k)])
            })
            .collect();
        let identity = robot.joints.iter().all(|j| j.mimic.is_none());
        Selection { rows, dof: s.ncols(), identity }
    }

    /// `Sᵀ τ`: each follower's generalised force, times its multiplier, on its leader.
    pub(crate) fn forces(&self, ar: &mut Arena, tau: Vec<ExprId>) -> Vec<ExprId> {
        if self.identity {
            return tau;
        }
        let mut out = vec![ar.zero(); self.dof];
        for (&(k, m), t) in self.rows.iter().zip(tau) {
            let mc = ar.constant(m);
            let term = ar.mul(mc, t);
            out[k] = ar.add(out[k], term);
        }
        out
    }

    /// `Sᵀ M S`, kept symmetric (one node for `[i][j]` and `[j][i]`).
    pub(crate) fn inertia(&self, ar: &mut Arena, m: Vec<Vec<ExprId>>) -> Vec<Vec<ExprId>> {
        if self.identity {
            return m;
        }
        let mut out = vec![vec![ar.zero(); self.dof]; self.dof];
        for (i, &(a, wa)) in self.rows.iter().enumerate() {
            for (j, &(b, wb)) in self.rows.iter().enumerate() {
                // Upper triangle only; the lower is the same node.
                if a <= b && (a < b || i <= j) {
                    let w = ar.constant(if a == b && i != j { 2.0 } else { 1.0 } * wa * wb);
                    let term = ar.mul(w, m[i][j]);
                    out[a][b] = ar.add(out[a][b], term);
                }
            }
        }
        let upper = out.clone();
        for (a, row) in out.iter_mut().enumerate() {
            for (b, v) in row.iter_mut().enumerate().take(a) {
                *v = upper[b][a];
            }
        }
        out
    }

    /// `J S` for a matrix with one column per chain joint.
    pub(crate) fn jacobian(&self, ar: &mut Arena, j: Vec<Vec<ExprId>>) -> Vec<Vec<ExprId>> {
        if self.identity {
            return j;
        }
        j.into_iter()
            .map(|row| {
                let mut out = vec![ar.zero(); self.dof];
                for (&(k, m), v) in self.rows.iter().zip(row) {
                    let mc = ar.constant(m);
                    let term = ar.mul(mc, v);
                    out[k] = ar.add(out[k], term);
                }
                out
            })
            .collect()
    }
}
