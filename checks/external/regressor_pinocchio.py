"""symdyn's base regressor against Pinocchio's computeJointTorqueRegressor (pip `pin`).

For each robot: both regressors at the same random states, stacked. Pinocchio's has ten
columns per joint (m, m·c, I about the joint frame origin) and no drive terms, so it is
given the armature (qdd_k on row k) and friction (qd_k, sign qd_k on row k) columns symdyn
has with --friction (URDF joints have no motors: r_k = e_k). The column spaces agree when
rank(pin) = rank(symdyn) = rank([pin | symdyn]); symdyn's count must be that rank, and
Y·π must be Pinocchio's rnea.

On a floating base (`--floating`, Pinocchio's `JointModelFreeFlyer()`): the same on HyQ
and six random trees, rows matched by joint name (symdyn's "joints" from `eval`), the
drive columns on the joints' rows only, Pinocchio's configuration built from symdyn's.

    cargo build --release && python3 checks/external/regressor_pinocchio.py
"""
import json, os, subprocess, sys, tempfile
import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(__file__))
from pinocchio_urdf import configuration, make_urdf  # noqa: E402

SYMDYN = os.environ.get("SYMDYN", "target/release/symdyn")
TMP = tempfile.mkdtemp(prefix="symdyn-regressor-")


def rank(a):
    a = a.copy()
    norms = np.linalg.norm(a, axis=0)
    keep = norms > 1e-12 * norms.max()
    a = a[:, keep] / norms[keep]
    s = np.linalg.svd(a, compute_uv=False)
    return int((s > 1e-9 * s[0]).sum())


def symdyn_at(label, path, states, extra):
    """`symdyn regressor --friction --json --states` at `states`: its JSON and base values."""
    sf = f"{TMP}/{label}.json"
    json.dump(states, open(sf, "w"))
    out = subprocess.run([SYMDYN, "regressor", path, "--friction", "--json", "--states", sf, *extra],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{label}: {out.stderr}")
    res = json.loads(out.stdout)
    return res, np.array([b["value"] for b in res["base"]])


def report(label, n, res, yp, yo, worst, tol=float("inf")):
    """Ranks of Pinocchio's (with the drive columns), symdyn's and both, printed; whether
    the column spaces agree and symdyn's count is the rank (and Y·π within `tol`)."""
    yp, yo = np.vstack(yp), np.vstack(yo)
    rp, ro, rb = rank(yp), rank(yo), rank(np.hstack([yp, yo]))
    ok = rp == ro == rb == res["params"] and worst < tol
    print(f"{label:<14} nv {n:>2}  standard {len(res['standard']):>3}  symdyn base {res['params']:>3}  "
          f"rank pin+drive {rp:>3}  rank symdyn {ro:>3}  rank both {rb:>3}  "
          f"Y·π vs rnea {worst:.1e}  {'same column space' if ok else 'MISMATCH'}")
    return ok


def check(label, path, extra=(), lock=()):
    model = pin.buildModelFromUrdf(path)
    if lock:
        # Joints off symdyn's chain are locked at zero, as symdyn locks them.
        ids = [model.getJointId(name) for name in lock]
        model = pin.buildReducedModel(model, ids, pin.neutral(model))
    data = model.createData()
    model.gravity.linear = np.array([0, 0, -9.81])
    n = model.nv

    rng = np.random.default_rng(4)
    states = [{"q": rng.uniform(-2, 2, n).tolist(), "qd": rng.uniform(-2, 2, n).tolist(),
               "qdd": rng.uniform(-3, 3, n).tolist()} for _ in range(max(40, 120 // n))]
    res, values = symdyn_at(label, path, states, extra)
    yp, yo, worst = [], [], 0.0
    for s, r in zip(states, res["at"]):
        q, qd, qdd = (np.array(s[k]) for k in ("q", "qd", "qdd"))
        q = configuration(model, q)
        y = pin.computeJointTorqueRegressor(model, data, q, qd, qdd)
        drive = np.hstack([np.diag(qdd), np.diag(qd), np.diag(np.sign(qd))])
        yp.append(np.hstack([y, drive]))
        ours = np.array(r["regressor"])
        yo.append(ours)
        tau = pin.rnea(model, data, q, qd, qdd)
        worst = max(worst, np.max(np.abs(ours @ values - tau) / np.maximum(1, np.abs(tau))))
    return report(label, n, res, yp, yo, worst)


def check_floating(label, path, extra=()):
    import math
    model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    data = model.createData()
    model.gravity.linear = np.array([0, 0, -9.81])
    nv = model.nv
    neutral = ["0"] * 6 + ["1"] + ["0"] * (nv - 6)
    out = subprocess.run([SYMDYN, "eval", path, "--floating", "--json", "--q", ",".join(neutral),
                          *extra], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{label}: {out.stderr}")
    names = json.loads(out.stdout)[0]["joints"]
    order = [model.getJointId(n) for n in names]
    p = np.concatenate([np.arange(6)] + [[model.joints[j].idx_v] for j in order[1:]]).astype(int)
    rng = np.random.default_rng(11)
    states = []
    for _ in range(max(40, 200 // nv)):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        states.append({"q": list(rng.uniform(-1, 1, 3)) + list(quat) + list(rng.uniform(-2, 2, nv - 6)),
                       "qd": list(rng.uniform(-2, 2, nv)), "qdd": list(rng.uniform(-3, 3, nv))})
    res, values = symdyn_at(label, path, states, ["--floating", *extra])
    yp, yo, worst = [], [], 0.0
    for s, r in zip(states, res["at"]):
        q = np.zeros(model.nq)
        q[:7] = s["q"][:7]
        for i, jid in enumerate(order[1:]):
            jm = model.joints[jid]
            x = s["q"][7 + i]
            if jm.nq == 2:
                q[jm.idx_q], q[jm.idx_q + 1] = math.cos(x), math.sin(x)
            else:
                q[jm.idx_q] = x
        v, a = np.zeros(nv), np.zeros(nv)
        v[p], a[p] = s["qd"], s["qdd"]
        y = pin.computeJointTorqueRegressor(model, data, q, v, a)[p]
        qd, qdd = np.array(s["qd"]), np.array(s["qdd"])
        joint = lambda x: np.vstack([np.zeros((6, nv - 6)), np.diag(x[6:])])
        drive = np.hstack([joint(qdd), joint(qd), joint(np.sign(qd))])
        yp.append(np.hstack([y, drive]))
        ours = np.array(r["regressor"])
        yo.append(ours)
        tau = pin.rnea(model, data, q, v, a)[p]
        worst = max(worst, np.max(np.abs(ours @ values - tau) / np.maximum(1, np.abs(tau))))
    return report(label, nv, res, yp, yo, worst, 1e-9)


def main():
    root = os.path.join(os.path.dirname(__file__), "..", "..", "robots")
    if "--floating" in sys.argv:
        from trees_pinocchio import make_tree  # noqa: E402
        ok = check_floating("hyq", os.path.join(root, "external", "hyq.urdf"), ["--allow-nonphysical"])
        for seed in range(6):
            text, _ = make_tree(3 + seed % 6, 200 + seed)
            trunk = ('<link name="base"><inertial><origin xyz="0.01 -0.02 0.03" rpy="0.1 0.2 0.3"/>'
                     '<mass value="7.5"/><inertia ixx="0.2" ixy="0.01" ixz="-0.02" iyy="0.3" iyz="0.015" izz="0.25"/>'
                     '</inertial></link>')
            path = f"{TMP}/tree{seed}.urdf"
            open(path, "w").write(text.replace('<link name="base"/>', trunk))
            ok &= check_floating(f"tree{seed}", path, ["--allow-nonphysical"])
        sys.exit(0 if ok else 1)
    ok = check("puma560.urdf", os.path.join(root, "puma560.urdf"), ["--allow-nonphysical"])
    ok &= check("arm7.urdf", os.path.join(root, "arm7.urdf"), ["--tip", "tool0"], lock=["finger_joint"])
    ok &= check("workcell.urdf", os.path.join(root, "workcell.urdf"))
    for seed in (3, 7, 8):
        text, _ = make_urdf(2 + seed % 7, seed)
        path = f"{TMP}/random{seed}.urdf"
        open(path, "w").write(text)
        ok &= check(f"random{seed}", path, ["--allow-nonphysical"])
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
