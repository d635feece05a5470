"""Named frames: `symdyn eval --frame F --reference R` (both engines) against Pinocchio's
frame algorithms on the Puma (URDF), the Panda, HyQ and Atlas, fixed and floating.

For every frame symdyn lists (Pinocchio's BODY frame of the same link name) and every
reference (LOCAL, WORLD, LOCAL_WORLD_ALIGNED), at random states: `updateFramePlacements`
(`oMf`), `getFrameJacobian`, `getFrameVelocity`, `getFrameAcceleration`,
`getFrameClassicalAcceleration`, and symdyn's `jdot_qd` against the classical acceleration
at zero `a` (its definition); in LOCAL_WORLD_ALIGNED also against
`computeJointJacobiansTimeVariation` + `getFrameJacobianTimeVariation(...) @ v` (`dJ_v`:
Pinocchio's `dJ v` is the classical drift in that reference only; in LOCAL and WORLD it is
the spatial one, symdyn's `acceleration` at zero `qdd`). Conventions as in
floating_pinocchio.py.

    cargo build --release && python3 checks/external/frames_pinocchio.py [-v] [--all-frames]
"""
import json, math, os, subprocess, sys, tempfile
import numpy as np
import pinocchio as pin

SYMDYN = os.environ.get("SYMDYN", "target/release/symdyn")
TMP = tempfile.mkdtemp(prefix="symdyn-frames-")
ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
REFS = {"local": pin.LOCAL, "world": pin.WORLD, "local-world-aligned": pin.LOCAL_WORLD_ALIGNED}


def run(args):
    out = subprocess.run([SYMDYN, "eval", *args], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(out.stderr.strip())
    return json.loads(out.stdout)


def check(label, path, floating, extra=(), frames_limit=6):
    model = (pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if floating
             else pin.buildModelFromUrdf(path))
    data = model.createData()
    nv = model.nv
    nb, flag = (6, ["--floating"]) if floating else (0, [])
    flag = flag + list(extra)
    # symdyn's joint count (the probe's q is too short on purpose: the error names it).
    probe = subprocess.run([SYMDYN, "eval", path, *flag, "--json", "--q", "0"],
                           capture_output=True, text=True).stderr
    nq_sym = int(probe.split("expected ")[1].split()[0].rstrip(","))
    dof = nq_sym - (7 if floating else 0)
    neutral = (["0"] * 6 + ["1"] if floating else []) + ["0"] * dof
    first = run([path, *flag, "--json", "--q", ",".join(neutral)])[0]
    names = first["joints"]
    order = [model.getJointId(n) for n in names]
    joints = order[1:] if floating else order
    p = np.concatenate(([np.arange(6)] if floating else []) +
                       [[model.joints[j].idx_v] for j in joints]).astype(int)
    # symdyn's frames: the links (every BODY frame of Pinocchio's model).
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    if "--all-frames" not in sys.argv and len(links) > frames_limit:
        step = len(links) / frames_limit
        links = [links[int(k * step)] for k in range(frames_limit)] + [links[-1]]
    rng = np.random.default_rng(len(label))
    states = []
    for _ in range(4):
        quat = rng.normal(size=4); quat /= np.linalg.norm(quat)
        base = list(rng.uniform(-1, 1, 3)) + list(quat) if floating else []
        states.append({"q": base + list(rng.uniform(-2, 2, dof)),
                       "qd": list(rng.uniform(-2, 2, nb + dof)),
                       "qdd": list(rng.uniform(-3, 3, nb + dof))})
    sf = f"{TMP}/{label}.json"
    json.dump(states, open(sf, "w"))
    worst = {}
    for engine in ("numeric", "symbolic"):
        for link in links:
            fid = model.getFrameId(link, pin.FrameType.BODY)
            for ref, rf in REFS.items():
                try:
                    out = run([path, *flag, "--json", "--states", sf, "--engine", engine,
                               "--frame", link, "--reference", ref])
                except RuntimeError as e:
                    print(f"{label} {link}: symdyn refused: {e}")
                    worst["refused"] = (math.inf, 1)
                    continue
                for s, r in zip(states, out):
                    q = np.zeros(model.nq)
                    nqb = 7 if floating else 0
                    q[:nqb] = s["q"][:nqb]
                    for i, jid in enumerate(joints):
                        jm = model.joints[jid]
                        x = s["q"][nqb + i]
                        if jm.nq == 2:
                            q[jm.idx_q], q[jm.idx_q + 1] = math.cos(x), math.sin(x)
                        else:
                            q[jm.idx_q] = x
                    v, a = np.zeros(nv), np.zeros(nv)
                    v[p], a[p] = s["qd"], s["qdd"]
                    pin.computeJointJacobiansTimeVariation(model, data, q, v)
                    pin.forwardKinematics(model, data, q, v, np.zeros(nv))
                    pin.updateFramePlacements(model, data)
                    drift = pin.getFrameClassicalAcceleration(model, data, fid, rf).vector.copy()
                    dJv = pin.getFrameJacobianTimeVariation(model, data, fid, rf) @ v
                    pin.forwardKinematics(model, data, q, v, a)
                    pin.updateFramePlacements(model, data)
                    pin.computeJointJacobians(model, data, q)
                    J = pin.getFrameJacobian(model, data, fid, rf)[:, p]
                    for name, x, y in [
                        ("pose", data.oMf[fid].homogeneous, r["pose"]),
                        ("jacobian", J, r["jacobian"]),
                        ("velocity", pin.getFrameVelocity(model, data, fid, rf).vector, r["velocity"]),
                        ("acceleration", pin.getFrameAcceleration(model, data, fid, rf).vector, r["acceleration"]),
                        ("classical", pin.getFrameClassicalAcceleration(model, data, fid, rf).vector, r["classical_acceleration"]),
                        ("jdot_qd", drift, r["jdot_qd"]),
                    ] + ([("dJ_v", dJv, r["jdot_qd"])] if ref == "local-world-aligned" else []):
                        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float).reshape(np.shape(x))
                        err = np.max(np.abs(x - y)) / max(1.0, np.max(np.abs(x)))
                        if err > 1e-9 and "-v" in sys.argv:
                            print(f"{label} {engine} {link} {ref} {name}: {err:.2e}\n{x}\n{y}")
                        key = f"{name}"
                        worst[key] = max(worst.get(key, (0.0, 1e-9))[0], err), 1e-9
    print(f"{label:<14} {'floating' if floating else 'fixed':<8} nv {nv:>2}, {len(links)} frames × 3 references × 2 engines: "
          + " ".join(f"{k} {e:.0e}" for k, (e, _) in worst.items()))
    return max(e / tol for e, tol in worst.values())


def main():
    rbd = os.path.join(ROOT, "robots", "external", "rbd-benchmarks")
    cases = [
        ("puma560", os.path.join(ROOT, "robots", "puma560.urdf"), False, ("--allow-nonphysical",)),
        # The fingers (one a mimic, which Pinocchio makes independent) locked at zero.
        ("panda", os.path.join(ROOT, "robots", "external", "panda.urdf"), False, ("--tip", "panda_hand_tcp")),
        ("hyq", os.path.join(ROOT, "robots", "external", "hyq.urdf"), False, ("--allow-nonphysical",)),
        ("hyq", os.path.join(ROOT, "robots", "external", "hyq.urdf"), True, ("--allow-nonphysical",)),
        ("atlas", os.path.join(rbd, "atlas.urdf"), False, ()),
        ("atlas", os.path.join(rbd, "atlas.urdf"), True, ()),
    ]
    worst = 0.0
    for label, path, floating, extra in cases:
        worst = max(worst, check(label, path, floating, extra))
    print("worst error / tolerance:", f"{worst:.2g}")
    sys.exit(0 if worst <= 1 else 1)


if __name__ == "__main__":
    main()
