"""symdyn's derivative family against Pinocchio (pip `pin`): computeRNEADerivatives, aba,
computeABADerivatives, computeMinverse and the Coriolis matrix, at random states.

URDF joints have no motors, so neither side has armature (Pinocchio's model.armature is 0).
symdyn's values come from `symdyn eval --engine symbolic --json` (the analytic DAGs).

    cargo build --release && python3 checks/external/derivatives_pinocchio.py
"""
import json, os, subprocess, sys, tempfile
import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(__file__))
from pinocchio_urdf import configuration, make_urdf  # noqa: E402

SYMDYN = os.environ.get("SYMDYN", "target/release/symdyn")
TMP = tempfile.mkdtemp(prefix="symdyn-derivatives-")


def check(label, path, extra=(), lock=()):
    model = pin.buildModelFromUrdf(path)
    if lock:
        ids = [model.getJointId(name) for name in lock]
        model = pin.buildReducedModel(model, ids, pin.neutral(model))
    model.gravity.linear = np.array([0, 0, -9.81])
    data = model.createData()
    n = model.nv


    rng = np.random.default_rng(5)
    states = []
    for _ in range(20):
        q = rng.uniform(-2, 2, n); qd = rng.uniform(-2, 2, n); qdd = rng.uniform(-3, 3, n)
        tau = pin.rnea(model, data, configuration(model, q), qd, qdd)
        states.append({"q": q.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist(), "tau": tau.tolist()})
    sf = f"{TMP}/{label}.json"
    json.dump(states, open(sf, "w"))
    out = subprocess.run([SYMDYN, "eval", path, "--states", sf, "--json", "--engine", "symbolic", *extra],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{label}: {out.stderr}")
    worst = {}
    for s, r in zip(states, json.loads(out.stdout)):
        q, qd, qdd, tau = (np.array(s[k]) for k in ("q", "qd", "qdd", "tau"))
        qc = configuration(model, q)
        dq, dv, _ = pin.computeRNEADerivatives(model, data, qc, qd, qdd)
        aba = pin.aba(model, data, qc, qd, tau)
        adq, adv, adtau = pin.computeABADerivatives(model, data, qc, qd, tau)
        minv = pin.computeMinverse(model, data, qc)
        minv = np.triu(minv) + np.triu(minv, 1).T
        c = pin.computeCoriolisMatrix(model, data, qc, qd)
        for name, a, b in [("torque_dq", dq, r["torque_dq"]), ("torque_dqd", dv, r["torque_dqd"]),
                           ("forward", aba, r["forward"]), ("forward_dq", adq, r["forward_dq"]),
                           ("forward_dqd", adv, r["forward_dqd"]), ("inverse_inertia", minv, r["inverse_inertia"]),
                           ("coriolis_matrix·qd", c @ qd, np.array(r["coriolis_matrix"]) @ qd)]:
            a, b = np.asarray(a), np.asarray(b)
            err = np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(a)))
            worst[name] = max(worst.get(name, 0.0), err)
    print(f"{label:<14} dof {n}  " + "  ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    return max(worst.values())


def main():
    root = os.path.join(os.path.dirname(__file__), "..", "..", "robots")
    worst = check("puma560.urdf", os.path.join(root, "puma560.urdf"), ["--allow-nonphysical"])
    worst = max(worst, check("arm7.urdf", os.path.join(root, "arm7.urdf"), ["--tip", "tool0"],
                            lock=["finger_joint"]))
    for seed in (3, 8):
        text, _ = make_urdf(2 + seed % 7, seed)
        path = f"{TMP}/random{seed}.urdf"
        open(path, "w").write(text)
        worst = max(worst, check(f"random{seed}", path, ["--allow-nonphysical"]))
    print("worst relative difference:", f"{worst:.1e}")
    sys.exit(0 if worst < 1e-9 else 1)


if __name__ == "__main__":
    main()
