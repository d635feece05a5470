#!/usr/bin/env python3
"""Whole robots of the example-robot-data collection as kinematic trees on a fixed base:
`symdyn eval` (its default load, no --tip) against Pinocchio (run by hand, not in CI).

    pip install pin example-robot-data-loaders   # Pinocchio, the URDFs, the loader table
    cargo build --release --bin symdyn
    python3 checks/external/example_robot_data_trees.py [--robots ur5,panda] [--symdyn PATH]
        [--states 10] [--tau uniform|accel] [--timeout 1800] [--json-out FILE] [--markdown] [-v]

Robots come from `example_robot_data.ROBOTS`, as in `example_robot_data.py` (whose
collection loader and URDF parser this script reuses); robots sharing a URDF are checked
once. For each one:

- symdyn loads the whole URDF tree below the root link (`symdyn eval URDF --states FILE
  --json --engine E`, both engines); Pinocchio `buildModelFromUrdf(path)` (fixed base,
  gravity [0, 0, -9.81]; its armature must be zero, URDF has none).
- Joints are matched by name: symdyn's `"joints"` (the independent joints, its coordinate
  order) against Pinocchio's `model.names`. symdyn's order is also checked against the
  documented one (depth first from the root, siblings in file order), as a note.
- Mimic joints: `buildModelFromUrdf(path)` makes a follower an independent joint, so the
  reference is the chain rule with the constant map E (Pinocchio's v = E q̇, its angles
  E q + b): tau = E' tau(Eq + b, E qd, E qdd), g = E' g, M = E' M E, nle = E' nle,
  C·q̇ = E' C(Eq + b, E qd) E qd, J = J E, d tau/dq = E' (d tau/dx) E (likewise for q̇),
  forward qdd = (E'ME)^-1 (tau - E' nle), Minverse = (E'ME)^-1, and the forward derivatives
  -(E'ME)^-1 (d tau_reduced / dq, dq̇) at (q, q̇, qdd_forward). Pinocchio 4.1's own
  `buildModelFromUrdf(path, mimic=True)` runs rnea, crba, nonLinearEffects, the gravity,
  the Coriolis matrix and the frame Jacobian (not aba, computeMinverse or the derivatives):
  the chain rule is checked against those, reported as "mimic=True vs chain rule".
  Without mimic joints E is a permutation and Pinocchio's own aba, computeMinverse and
  computeABADerivatives are used.
- 10 random states per robot, seeded by --seed and the robot's name (q uniform within the
  URDF limits where given and within ±10, else in [-2, 2]; continuous joints in [-2, 2] as
  angles, (cos, sin) for Pinocchio; q̇ in [-2, 2], q̈ in [-3, 3]; tau uniform in [-5, 5], or
  with `--tau accel` the torque of a random acceleration in [-3, 3], which keeps q̈ physical
  on light robots whose q̈ under 5 N·m reaches 1e4 to 1e10).
- Compared: rnea (torque), computeGeneralizedGravity (gravity), crba (symmetrised, inertia),
  nonLinearEffects (coriolis + gravity), aba (forward), computeMinverse (inverse_inertia),
  computeRNEADerivatives (torque_dq, torque_dqd), computeABADerivatives (forward_dq,
  forward_dqd), computeCoriolisMatrix (C·q̇ only: the matrix is not unique), and the tool's
  frame placement (fkine) and LOCAL_WORLD_ALIGNED frame Jacobian (jacobian0). The tool is on
  symdyn's `"tip"` joint's child link, or on the unique deepest link below it through fixed
  joints (a tie: the child link itself).
- Error = max|a - b| / max(1, max|b|), b Pinocchio's, worst over the states; pass: symbolic
  < 1e-9, numeric < 1e-6 (its derivative family is central differences, ≈ 1e-8).
- An engine run over the tolerance is diagnosed (`diagnose`): "ill-conditioned" when only
  the forward family (forward, inverse_inertia, forward_dq, forward_dqd) fails and symdyn is
  within n cond(M) eps of the exact rational solution of Pinocchio's own crba system (the
  hint gives both sides' distances from it); "fd round-off" when the numeric engine's
  forward_dq/forward_dqd are off by no more than ten times the same central differences
  (its method: step 1e-6 max(1, |x|) on a Cholesky solve) run on Pinocchio's model;
  otherwise "MISMATCH".

A robot symdyn refuses is listed with symdyn's error line (the reason); one Pinocchio cannot
load likewise. A robot refused only as non-physical (the triangle inequality) is run with
`--allow-nonphysical` instead, marked so. Exit status 1 on a MISMATCH.
"""

import argparse
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import zlib
from collections import OrderedDict
from fractions import Fraction
from os.path import abspath, dirname, exists, join

import numpy as np
import pinocchio as pin

HERE = dirname(abspath(__file__))
REPO = dirname(dirname(HERE))
GRAVITY = np.array([0.0, 0.0, -9.81])
TOL = {"numeric": 1e-6, "symbolic": 1e-9}
GROUPS = OrderedDict(
    dynamics=("torque", "gravity", "inertia", "nle", "coriolis_qd"),
    derivatives=("torque_dq", "torque_dqd", "forward_dq", "forward_dqd"),
    forward=("forward", "inverse_inertia"),
    kinematics=("fkine", "jacobian0"),
)
QUANTITIES = [q for g in GROUPS.values() for q in g]


def load_chain_script():
    """`example_robot_data.py` (collection, Tree, error_line, ...) under another module
    name: its own name is that of the loader package it imports."""
    spec = importlib.util.spec_from_file_location("erd_chains", join(HERE, "example_robot_data.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


ERD = load_chain_script()


# ---------------------------------------------------------------------------------------
# The URDF tree


def preorder(tree, link):
    """The URDF joints below `link`, depth first, children in file order."""
    order = []
    kids = {}
    for j in tree.joints.values():  # dicts keep the file order
        kids.setdefault(j["parent"], []).append(j)
    stack = list(reversed(kids.get(link, [])))
    while stack:
        j = stack.pop()
        order.append(j)
        stack.extend(reversed(kids.get(j["child"], [])))
    return order, kids


def leader(tree, name):
    """(independent leader, multiplier, offset) of a joint: q = m q_leader + offset."""
    mult, off, seen = 1.0, 0.0, set()
    while tree.is_mimic(name) and name not in seen:
        seen.add(name)
        master, m, o = tree.joints[name]["mimic"]
        mult, off = mult * m, off + mult * o
        if master not in tree.joints:
            return None, mult, off
        name = master
    return name, mult, off


def tool_link(tree, kids, tip_joint):
    """symdyn's tool link: the tip joint's child link, or the unique deepest link below it
    through fixed joints."""
    body = tree.joints[tip_joint]["child"]
    level, best = [body], [body]
    while level:
        level = [j["child"] for l in level for j in kids.get(l, []) if j["type"] == "fixed"]
        if level:
            best = level
    return best[0] if len(best) == 1 else body


def leaves(tree, order, kids):
    """Moving joints with no moving joint below them (the ends of the moving tree)."""
    def moving_below(link):
        return any(j["type"] != "fixed" or moving_below(j["child"]) for j in kids.get(link, []))
    return sum(1 for j in order if j["type"] != "fixed" and not moving_below(j["child"]))


# ---------------------------------------------------------------------------------------
# Pinocchio


def configuration(model, x):
    """Pinocchio's q for angles/positions x indexed like v (continuous: cos, sin)."""
    q = np.zeros(model.nq)
    for jid in range(1, model.njoints):
        jm = model.joints[jid]
        if jm.nv == 0:  # a mimic joint of a mimic=True model
            continue
        if jm.nq == 2:
            q[jm.idx_q], q[jm.idx_q + 1] = math.cos(x[jm.idx_v]), math.sin(x[jm.idx_v])
        else:
            q[jm.idx_q] = x[jm.idx_v]
    return q


def sym(m):
    return np.triu(m) + np.triu(m, 1).T


def mapping(tree, model, joints):
    """(E, b): Pinocchio's (mimic=False) v = E q̇ and angles x = E q + b for symdyn's
    independent coordinates `joints`; raises on a joint that does not match."""
    col = {n: i for i, n in enumerate(joints)}
    E, b = np.zeros((model.nv, len(joints))), np.zeros(model.nv)
    names = list(model.names)[1:]
    for name in joints:
        if name not in names:
            raise RuntimeError(f"symdyn's joint {name} is not in Pinocchio's model")
    for jid, name in enumerate(names, start=1):
        jm = model.joints[jid]
        if jm.nv != 1:
            raise RuntimeError(f"Pinocchio joint {name} has nv {jm.nv}")
        if name in col:
            E[jm.idx_v, col[name]] = 1.0
            continue
        if name not in tree.joints or not tree.is_mimic(name):
            raise RuntimeError(f"Pinocchio's joint {name} is neither symdyn's nor a mimic joint")
        lead, mult, off = leader(tree, name)
        if lead not in col:
            raise RuntimeError(f"mimic joint {name}'s leader {lead} is not among symdyn's joints")
        E[jm.idx_v, col[lead]] = mult
        b[jm.idx_v] = off
    return E, b


def reference(model, E, b, fid, states, mimic):
    """Pinocchio's values at the states (symdyn's coordinates), through E."""
    data = model.createData()
    out = []
    for s in states:
        qi, qdi, qddi, taui = (np.array(s[k], dtype=float) for k in ("q", "qd", "qdd", "tau"))
        x, v, a = E @ qi + b, E @ qdi, E @ qddi
        q = configuration(model, x)
        # Every result copied at once: Pinocchio returns views of `data`.
        tau = pin.rnea(model, data, q, v, a).copy()
        g = pin.computeGeneralizedGravity(model, data, q).copy()
        M = sym(pin.crba(model, data, q).copy())
        nle = pin.nonLinearEffects(model, data, q, v).copy()
        C = pin.computeCoriolisMatrix(model, data, q, v).copy()
        dq, dv, _ = (y.copy() for y in pin.computeRNEADerivatives(model, data, q, v, a))
        Mr = E.T @ M @ E
        r = dict(torque=E.T @ tau, gravity=E.T @ g, inertia=Mr, nle=E.T @ nle,
                 coriolis_qd=E.T @ (C @ v), torque_dq=E.T @ dq @ E, torque_dqd=E.T @ dv @ E)
        if mimic:
            fwd = np.linalg.solve(Mr, taui - E.T @ nle)
            Mri = np.linalg.inv(Mr)
            fdq, fdv, _ = (y.copy() for y in pin.computeRNEADerivatives(model, data, q, v, E @ fwd))
            r.update(forward=fwd, inverse_inertia=sym(Mri),
                     forward_dq=-Mri @ (E.T @ fdq @ E), forward_dqd=-Mri @ (E.T @ fdv @ E))
        else:  # E is a permutation: E' E = I
            fwd = pin.aba(model, data, q, v, E @ taui).copy()
            Minv = sym(pin.computeMinverse(model, data, q).copy())
            adq, adv, _ = (y.copy() for y in pin.computeABADerivatives(model, data, q, v, E @ taui))
            r.update(forward=E.T @ fwd, inverse_inertia=E.T @ Minv @ E,
                     forward_dq=E.T @ adq @ E, forward_dqd=E.T @ adv @ E)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        r["fkine"] = data.oMf[fid].homogeneous.copy()
        r["jacobian0"] = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED).copy() @ E
        out.append(r)
    return out


def mimic_true_check(path, joints, tool, states, ref):
    """Pinocchio's own mimic=True model against the chain rule: the worst relative
    difference per quantity its algorithms support, or the reason it cannot run. Also
    `coriolis_self`: its C·q̇ against its own nonLinearEffects - gravity."""
    try:
        m = pin.buildModelFromUrdf(path, mimic=True)
    except Exception as e:  # noqa: BLE001
        return f"mimic=True does not load: {e}"
    m.gravity.linear = GRAVITY.copy()
    d = m.createData()
    names = list(m.names)
    P = np.zeros((m.nv, len(joints)))
    for i, n in enumerate(joints):
        if n not in names or m.joints[names.index(n)].nv != 1:
            return f"mimic=True: no independent joint {n}"
        P[m.joints[names.index(n)].idx_v, i] = 1.0
    if m.nv != len(joints):
        return f"mimic=True: nv {m.nv}, symdyn {len(joints)} joints"
    fid = m.getFrameId(tool, pin.BODY)
    worst = {}
    for s, r in zip(states, ref):
        qi, qdi, qddi = (np.array(s[k], dtype=float) for k in ("q", "qd", "qdd"))
        q, v, a = configuration(m, P @ qi), P @ qdi, P @ qddi
        g = pin.computeGeneralizedGravity(m, d, q).copy()
        nle = pin.nonLinearEffects(m, d, q, v).copy()
        cv = pin.computeCoriolisMatrix(m, d, q, v).copy() @ v
        vals = dict(torque=P.T @ pin.rnea(m, d, q, v, a).copy(), gravity=P.T @ g,
                    inertia=P.T @ sym(pin.crba(m, d, q).copy()) @ P, nle=P.T @ nle, coriolis_qd=P.T @ cv)
        pin.forwardKinematics(m, d, q)
        pin.updateFramePlacements(m, d)
        vals["fkine"] = d.oMf[fid].homogeneous.copy()
        vals["jacobian0"] = pin.computeFrameJacobian(m, d, q, fid, pin.LOCAL_WORLD_ALIGNED).copy() @ P
        for k, x in vals.items():
            worst[k] = max(worst.get(k, 0.0), rel(x, r[k]))
        worst["coriolis_self"] = max(worst.get("coriolis_self", 0.0), rel(cv, nle - g))
    return worst


def mimic_true_text(mt):
    if isinstance(mt, str):
        return mt
    main = max(v for k, v in mt.items() if k not in ("coriolis_qd", "coriolis_self"))
    text = f"mimic=True vs chain rule {fmt(main)}"
    if mt["coriolis_qd"] >= 1e-9:
        text += (f", but its computeCoriolisMatrix·q̇ differs by {fmt(mt['coriolis_qd'])}"
                 f" (from its own nle - g by {fmt(mt['coriolis_self'])})")
    return text


def rel(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.size != b.size:
        return math.inf
    a = a.reshape(b.shape)
    if not np.all(np.isfinite(a)):
        return math.inf
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b))))) if b.size else 0.0


# ---------------------------------------------------------------------------------------
# Why forward dynamics may disagree: an ill-conditioned M, or round-off in finite differences

FORWARD_FAMILY = ("forward", "inverse_inertia", "forward_dq", "forward_dqd")
EPS = np.finfo(float).eps


def exact_solve(A, B):
    """A^-1 B in exact rational arithmetic on the doubles given, rounded once at the end."""
    n = len(A)
    rows = [[Fraction(float(x)) for x in A[i]] + [Fraction(float(x)) for x in B[i]] for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(rows[r][c]))
        rows[c], rows[p] = rows[p], rows[c]
        pv = rows[c][c]
        rows[c] = [x / pv for x in rows[c]]
        for r in range(n):
            if r != c and rows[r][c] != 0:
                f = rows[r][c]
                rows[r] = [x - f * y for x, y in zip(rows[r], rows[c])]
    return np.array([[float(x) for x in row[n:]] for row in rows])


def conditioning(model, E, b, states, ref, got):
    """Per state: cond(M), and symdyn's and Pinocchio's distance (the script's relative error)
    from the exact solution of Pinocchio's own crba system (M^-1, M^-1 (tau - nle), and
    -M^-1 d tau/d(q, qd) at that qdd, E' M E and E' nle for mimic joints)."""
    data = model.createData()
    out = []
    for s, r, g in zip(states, ref, got):
        Mr = r["inertia"]
        n = len(Mr)
        x, v = E @ np.array(s["q"]) + b, E @ np.array(s["qd"])
        q = configuration(model, x)
        rhs = np.array(s["tau"]) - r["nle"]
        X = exact_solve(Mr, np.hstack([np.eye(n), rhs[:, None]]))
        inv, fwd = X[:, :n], X[:, n]
        dq, dv, _ = (y.copy() for y in pin.computeRNEADerivatives(model, data, q, v, E @ fwd))
        D = exact_solve(Mr, np.hstack([E.T @ dq @ E, E.T @ dv @ E]))
        exact = dict(inverse_inertia=inv, forward=fwd, forward_dq=-D[:, :n], forward_dqd=-D[:, n:])
        ev = np.linalg.eigvalsh(Mr)
        out.append(dict(cond=float(ev[-1] / ev[0]) if ev[0] > 0 else math.inf, n=n,
                        symdyn={k: rel(np.asarray(g[k], dtype=float), exact[k]) for k in exact},
                        pinocchio={k: rel(r[k], exact[k]) for k in exact}))
    return out


def fd_forward(model, E, b, states, ref):
    """The numeric engine's method on Pinocchio's model: central differences (step
    1e-6 max(1, |x|)) of the forward dynamics solved by Cholesky from crba and
    nonLinearEffects; the worst error against the analytic forward_dq, forward_dqd."""
    data = model.createData()

    def forward(qi, qdi, taui):
        x, v = E @ qi + b, E @ qdi
        q = configuration(model, x)
        M = sym(pin.crba(model, data, q).copy())
        L = np.linalg.cholesky(E.T @ M @ E)
        y = np.linalg.solve(L, taui - E.T @ pin.nonLinearEffects(model, data, q, v).copy())
        return np.linalg.solve(L.T, y)

    worst = dict(forward_dq=0.0, forward_dqd=0.0)
    for s, r in zip(states, ref):
        qi, qdi, taui = (np.array(s[k], dtype=float) for k in ("q", "qd", "tau"))
        for k, var in (("forward_dq", 0), ("forward_dqd", 1)):
            cols = []
            for j in range(len(qi)):
                y = (qi, qdi)[var]
                h = 1e-6 * max(1.0, abs(y[j]))
                up, dn = y.copy(), y.copy()
                up[j] += h
                dn[j] -= h
                fu = forward(up, qdi, taui) if var == 0 else forward(qi, up, taui)
                fm = forward(dn, qdi, taui) if var == 0 else forward(qi, dn, taui)
                cols.append((fu - fm) / (2 * h))
            worst[k] = max(worst[k], rel(np.column_stack(cols), r[k]))
    return worst


def diagnose(engine, worst, model, E, b, states, ref, got):
    """(status, hint) for an engine run that fails the tolerance. "ill-conditioned": only the
    forward family fails, each within n cond(M) eps (a backward-stable solve's error) of the
    exact solution of Pinocchio's system at every state; "fd round-off"
    (numeric): the forward derivatives fail by at most ten times the error of the numeric
    engine's method (central differences of a Cholesky solve) run on Pinocchio's model."""
    failing = [k for k, v in worst.items() if v >= TOL[engine]]
    hints, why = [], {}  # quantity -> the explanation that covers it
    if engine == "numeric" and {"forward_dq", "forward_dqd"} & set(failing):
        fd = fd_forward(model, E, b, states, ref)
        for k in ("forward_dq", "forward_dqd"):
            if k in failing:
                hints.append(f"{k}: the same central differences of Pinocchio's forward dynamics are off by {fmt(fd[k])}")
                if worst[k] <= max(TOL[engine], 10 * fd[k]):
                    why[k] = "fd round-off"
    if set(failing) <= set(FORWARD_FAMILY) and set(failing) - set(why):
        c = conditioning(model, E, b, states, ref, got)
        sd = {k: max(x["symdyn"][k] for x in c) for k in FORWARD_FAMILY}
        pd = {k: max(x["pinocchio"][k] for x in c) for k in FORWARD_FAMILY}
        hints.append(f"cond(M) up to {max(x['cond'] for x in c):.1e}; from the exact solution of Pinocchio's "
                     "crba system: symdyn " + " ".join(f"{k} {fmt(v)}" for k, v in sd.items())
                     + ", Pinocchio " + " ".join(f"{k} {fmt(v)}" for k, v in pd.items()))
        for k in failing:
            if k not in why and all(x["symdyn"][k] <= max(TOL[engine], x["n"] * x["cond"] * EPS) for x in c):
                why[k] = "ill-conditioned"
    if not set(failing) <= set(why):
        status = "MISMATCH"
    else:
        status = "ill-conditioned" if "ill-conditioned" in why.values() else "fd round-off"
    return status, "; ".join(hints)


# ---------------------------------------------------------------------------------------
# symdyn


def run_symdyn(args, urdf, states, engine, extra=()):
    with tempfile.NamedTemporaryFile("w", suffix=".json", dir=args.tmp, delete=False) as f:
        json.dump(states, f)
    cmd = [args.symdyn, "eval", urdf, *extra, "--states", f.name, "--json", "--engine", engine]
    t0 = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    except subprocess.TimeoutExpired:
        return cmd, None, f"timed out after {args.timeout} s", time.time() - t0
    if p.returncode != 0:
        return cmd, None, ERD.short(ERD.error_line(p.stderr), urdf), time.time() - t0
    # serde writes NaN as null
    return cmd, json.loads(p.stdout, parse_constant=float), None, time.time() - t0


def random_states(tree, joints, n, rng):
    """q, qd, qdd and a tau uniform in [-5, 5] (--tau uniform; --tau accel replaces it by the
    torque of a random acceleration in [-3, 3], see main)."""
    states = []
    for _ in range(n):
        q = []
        for name in joints:
            j = tree.joints[name]
            lo, up = j["lower"], j["upper"]
            if lo is None or max(abs(lo), abs(up)) > 10:
                lo, up = -2.0, 2.0
            q.append(float(rng.uniform(lo, up)))
        k = len(joints)
        states.append({"q": q, "qd": rng.uniform(-2, 2, k).tolist(), "qdd": rng.uniform(-3, 3, k).tolist(),
                       "tau": rng.uniform(-5, 5, k).tolist()})
    return states


def compare(ref, got):
    worst = {k: 0.0 for k in QUANTITIES}
    for r, s in zip(ref, got):
        symdyn = dict(s)
        symdyn["nle"] = np.add(s["coriolis"], s["gravity"])
        symdyn["coriolis_qd"] = np.asarray(s["coriolis_matrix"], dtype=float) @ np.asarray(s["__qd"])
        for k in QUANTITIES:
            v = symdyn.get(k)
            e = math.inf if v is None else rel(np.asarray(v, dtype=float), r[k])
            worst[k] = max(worst[k], e)
    return worst


def group_worst(worst):
    return {g: max(worst[k] for k in ks) for g, ks in GROUPS.items()}


# ---------------------------------------------------------------------------------------


def check_robot(args, name, urdf, rng):
    row = dict(robot=name, urdf=urdf, engines={}, notes=[])
    tree = ERD.Tree(urdf)
    if len(tree.roots) != 1:
        row["refused"] = f"the URDF has roots {tree.roots}"
        return row
    root = tree.roots[0]
    order, kids = preorder(tree, root)
    moving = [j["name"] for j in order if j["type"] != "fixed"]
    predicted = [n for n in moving if not tree.is_mimic(n)]
    row.update(moving=len(moving), mimic=[n for n in moving if tree.is_mimic(n)],
               leaves=leaves(tree, order, kids), dof=len(predicted))
    try:
        model = pin.buildModelFromUrdf(urdf)
    except Exception as e:  # noqa: BLE001
        model, row["pinocchio"] = None, f"Pinocchio cannot load it: {e}"
    # symdyn's coordinates, from a probe at one zero state
    probe = [{"q": [0.0] * len(predicted), "qd": [0.0] * len(predicted), "qdd": [0.0] * len(predicted)}]
    cmd, out, err, _ = run_symdyn(args, urdf, probe, "numeric")
    extra = []
    if err and "--allow-nonphysical" in err:
        row["nonphysical"] = err
        extra = ["--allow-nonphysical"]
        cmd, out, err, _ = run_symdyn(args, urdf, probe, "numeric", extra)
    if err:
        row["refused"] = err
        row["cmd"] = " ".join(cmd)
        return row
    joints, tip = out[0]["joints"], out[0]["tip"]
    row.update(dof=len(joints), tip=tip, tool=tool_link(tree, kids, tip))
    if joints != predicted:
        row["notes"].append(f"symdyn's order {joints} is not the depth-first file order {predicted}")
    if model is None:
        return row
    model.gravity.linear = GRAVITY.copy()
    if np.any(np.asarray(model.armature) != 0):
        row["pinocchio"] = f"Pinocchio's armature is not zero: {model.armature}"
        return row
    try:
        E, b = mapping(tree, model, joints)
    except RuntimeError as e:
        row["pinocchio"] = f"joints do not match: {e}"
        return row
    fid = model.getFrameId(row["tool"], pin.BODY)
    if fid >= model.nframes:
        row["pinocchio"] = f"Pinocchio has no body frame {row['tool']}"
        return row
    states = random_states(tree, joints, args.states, rng)
    if args.tau == "accel":  # the torque that gives a random acceleration in [-3, 3]
        data = model.createData()
        for st in states:
            x, v = E @ np.array(st["q"]) + b, E @ np.array(st["qd"])
            a = E @ rng.uniform(-3, 3, len(joints))
            st["tau"] = (E.T @ pin.rnea(model, data, configuration(model, x), v, a)).tolist()
    ref = reference(model, E, b, fid, states, bool(row["mimic"]))
    if row["mimic"]:
        row["mimic_true"] = mimic_true_check(urdf, joints, row["tool"], states, ref)
    for engine in args.engines:
        cmd, got, err, dt = run_symdyn(args, urdf, states, engine, extra)
        er = dict(cmd=" ".join(cmd), seconds=round(dt, 1))
        if err:
            er.update(status="refused", error=err)
        else:
            for s, g in zip(states, got):
                g["__qd"] = s["qd"]
            w = compare(ref, got)
            er.update(worst=w, status="ok")
            if max(w.values()) >= TOL[engine]:
                er["status"], er["hint"] = diagnose(engine, w, model, E, b, states, ref, got)
                if args.verbose:
                    print(f"  {engine} {er['status']}: " + " ".join(f"{k} {fmt(v)}" for k, v in w.items()
                                                                    if v >= TOL[engine]) + f" ({er['hint']})")
        row["engines"][engine] = er
    return row


def fmt(x):
    return "inf" if x == math.inf else f"{x:.1e}"


def row_text(row):
    head = f"{row['robot']:<26} {row.get('dof', '-'):>3} {row.get('leaves', '-'):>3} {len(row.get('mimic', [])):>3}"
    if "refused" in row:
        return f"{head}  refused: {row['refused']}"
    if "pinocchio" in row:
        return f"{head}  {row['pinocchio']}"
    parts = []
    for engine, e in row["engines"].items():
        if e["status"] == "refused":
            parts.append(f"{engine}: refused: {e['error']}")
        else:
            g = group_worst(e["worst"])
            parts.append(f"{engine} {e['status']} " + " ".join(fmt(v) for v in g.values()) + f" ({e['seconds']} s)")
    text = f"{head}  " + "; ".join(parts)
    if "nonphysical" in row:
        text += "  [--allow-nonphysical]"
    if row.get("mimic_true"):
        text += f"  [{mimic_true_text(row['mimic_true'])}]"
    return text


# a cell over the tolerance: explained (see diagnose) or not
MARK = {"ill-conditioned": " (c)", "fd round-off": " (fd)", "MISMATCH": " ✗"}


def markdown(rows, skipped):
    lines = ["| robot | dof | leaves | mimic | dynamics | derivatives | forward | kinematics | numeric |",
             "|---|---|---|---|---|---|---|---|---|"]
    refusals = []
    for r in rows:
        label = r["robot"] + (f" (= {', '.join(r['aliases'])})" if r.get("aliases") else "")
        if "nonphysical" in r and "refused" not in r:
            label += " †"
        dof = r.get("dof", "—")
        mim = len(r.get("mimic", []))
        if "refused" in r or "pinocchio" in r:
            why = r.get("refused") or r["pinocchio"]
            who = "symdyn" if "refused" in r else "Pinocchio"
            lines.append(f"| {label} | {dof} | {r.get('leaves', '—')} | {mim} | refused ({who}, below) | | | | |")
            refusals.append(f"- **{r['robot']}** ({who}): {why}")
            continue
        s, n = r["engines"].get("symbolic"), r["engines"].get("numeric")
        if s and s["status"] != "refused":
            g = group_worst(s["worst"])
            cells = [fmt(v) + ("" if v < TOL["symbolic"] else MARK[s["status"]]) for v in g.values()]
        else:
            cells = ["refused: " + (s or {}).get("error", "no symbolic engine"), "", "", ""]
        if n and n["status"] != "refused":
            nw = max(n["worst"].values())
            ncell = fmt(nw) + ("" if nw < TOL["numeric"] else MARK[n["status"]])
        else:
            ncell = "refused"
        lines.append(f"| {label} | {dof} | {r['leaves']} | {mim} | " + " | ".join(cells) + f" | {ncell} |")
    return "\n".join(lines), refusals + [f"- **{n}**: {why}" for n, why in skipped]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--symdyn", metavar="PATH", default=os.environ.get("SYMDYN", join(REPO, "target/release/symdyn")))
    ap.add_argument("--robots", help="comma-separated loader names (default: every robot)")
    ap.add_argument("--states", type=int, default=10, help="random states per robot (default 10)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--tau", choices=("uniform", "accel"), default="uniform",
                    help="forward dynamics' torque: uniform in [-5, 5] (default), or the torque of a random "
                         "acceleration in [-3, 3] (physical accelerations, whatever the robot's masses)")
    ap.add_argument("--timeout", type=float, default=1800, help="seconds per symdyn run (default 1800)")
    ap.add_argument("--json-out", metavar="FILE", help="every row (commands, errors, numbers)")
    ap.add_argument("--markdown", action="store_true", help="also print the README table")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    if not exists(args.symdyn):
        sys.exit(f"no symdyn binary at {args.symdyn} (cargo build --release --bin symdyn, or --symdyn)")
    args.symdyn = abspath(args.symdyn)
    args.engines = ERD.engines_available(args.symdyn)
    args.tmp = tempfile.mkdtemp(prefix="symdyn-erd-trees-")
    robots, source = ERD.collection(False)
    if args.robots:
        want = set(args.robots.split(","))
        robots = [r for r in robots if want & {r[0], *r[1]}]
    print(f"pinocchio {pin.__version__}; robots: {source}; symdyn {args.symdyn}, engines {', '.join(args.engines)}; "
          f"{args.states} states each, tau {args.tau}")
    print("groups: " + ", ".join(f"{g} ({', '.join(ks)})" for g, ks in GROUPS.items()))
    print(f"{'robot':<26} dof lvs mim  worst per group (dynamics derivatives forward kinematics)")
    rows, skipped = [], []
    for name, aliases, urdf, note in robots:
        if urdf is None:
            skipped.append((name, note))
            continue
        # a robot's states do not depend on which other robots run
        row = check_robot(args, name, urdf, np.random.default_rng([args.seed, zlib.crc32(name.encode())]))
        row["aliases"] = aliases
        rows.append(row)
        print(row_text(row), flush=True)
        for n in row["notes"]:
            print("    note:", n)
    for n, why in skipped:
        print(f"{n}: skipped, {why}")
    bad = [(r, k) for r in rows for k, e in r["engines"].items() if e["status"] == "MISMATCH"]
    explained = [(r, k) for r in rows for k, e in r["engines"].items() if e["status"] in ("ill-conditioned", "fd round-off")]
    print(f"\n{len(rows)} URDFs: {len({r['robot'] for r in rows if r['engines']})} compared, "
          f"{sum(1 for r in rows if 'refused' in r)} refused by symdyn, "
          f"{sum(1 for r in rows if 'pinocchio' in r)} without a Pinocchio reference; {len(bad)} mismatching engine runs")
    for engine in args.engines:
        w = [max(e["worst"].values()) for r in rows for k, e in r["engines"].items() if k == engine and "worst" in e]
        if w:
            print(f"  {engine}: worst relative difference {max(w):.1e} (tolerance {TOL[engine]:.0e})")
    for r, k in explained + bad:
        e = r["engines"][k]
        print(f"  {e['status']} {r['robot']} ({k}): " + " ".join(
            f"{q} {fmt(v)}" for q, v in e["worst"].items() if v >= TOL[k]))
        print(f"    {e['hint']}")
        print(f"    {e['cmd']}")
    if args.markdown:
        table, refusals = markdown(rows, skipped)
        print("\n" + table + "\n\n" + "\n".join(refusals))
    if args.json_out:
        with open(args.json_out, "w") as f:
            json.dump(rows, f, indent=1, default=str)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
