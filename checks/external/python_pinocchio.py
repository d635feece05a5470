"""The Python packages `symdyn build --python` writes, against Pinocchio's Python bindings,
on batches of random states; then the speed of both from Python (issue 25 §3–§4).

    cargo build --release
    python3 -m venv /tmp/pyv && /tmp/pyv/bin/pip install pin numpy   # (+ jax adam-robotics casadi for JAX)
    /tmp/pyv/bin/python checks/external/python_pinocchio.py [--speed]

Each robot is built with `symdyn build MODEL --python` into a temporary folder and
installed into this interpreter with pip (maturin from PyPI). Joints are matched by name
(`JOINT_NAMES`, a floating base's `root_joint` first); Pinocchio's conventions are symdyn's
(q = [x y z qx qy qz qw, joints], v = [linear, angular in the base frame, rates]). Compared,
on one batch call each: rnea (`torque`), computeGeneralizedGravity, crba (upper triangle,
filled), nonLinearEffects (`bias`), aba (`forward_dynamics`; with a mimic joint, Gᵀ M G
solved against Gᵀ(τ − nle), the coupled joints' dynamics), centerOfMass,
computeKineticEnergy, computePotentialEnergy; relative to max(1, |Pinocchio|).

With --speed: one `torque` call from Python (the package's and `pin.rnea`'s), and 10⁶
states: the package's batch, a Python loop over `pin.rnea` (timed on 10⁴, scaled), and
`jax.vmap` over adam-robotics' JAX `M(q) [0; a] + h(q, v)` (it has no rnea with
accelerations; jit-compiled, CPU) when jax is installed.
"""
import importlib
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import pinocchio as pin

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SYMDYN = os.environ.get("SYMDYN", os.path.join(ROOT, "target", "release", "symdyn"))
TMP = tempfile.mkdtemp(prefix="symdyn-python-")
ROBOTS = [
    ("puma560", "robots/puma560.urdf", False, ["--allow-nonphysical"]),
    ("panda", "robots/external/panda.urdf", False, []),
    ("hyq", "robots/external/hyq.urdf", False, ["--allow-nonphysical"]),
    ("hyq", "robots/external/hyq.urdf", True, ["--allow-nonphysical"]),
]


def install(label, path, floating, extra):
    name = f"{label}_{'floating' if floating else 'fixed'}"
    out = os.path.join(TMP, name)
    flags = (["--floating"] if floating else []) + extra
    subprocess.run([SYMDYN, "build", os.path.join(ROOT, path), "--python", "--name", name,
                    "--out", out, *flags], check=True, capture_output=True)
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", out], check=True)
    return importlib.import_module(name)


def compare(label, path, floating, extra, n=1000):
    m = install(label, path, floating, extra)
    model = (pin.buildModelFromUrdf(os.path.join(ROOT, path), pin.JointModelFreeFlyer())
             if floating else pin.buildModelFromUrdf(os.path.join(ROOT, path)))
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    data = model.createData()
    # Symdyn's coordinates in Pinocchio's: G maps them (a mimic follower, which symdyn does
    # not count, moves with its leader: q_f = k q_l + c); torques go back through Gᵀ.
    import xml.etree.ElementTree as ET
    mimic = {}
    for joint in ET.parse(os.path.join(ROOT, path)).getroot().iter("joint"):
        tag = joint.find("mimic")
        if tag is not None:
            mimic[joint.get("name")] = (tag.get("joint"), float(tag.get("multiplier", 1)), float(tag.get("offset", 0)))
    names = list(m.JOINT_NAMES)
    nb = 6 if floating else 0
    G = np.zeros((model.nv, m.DOF))
    G[:nb, :nb] = np.eye(nb)
    qmap = []  # (pinocchio q index, symdyn q index, multiplier, offset)
    if floating:
        qmap += [(i, i, 1.0, 0.0) for i in range(7)]
    first = 1 if floating else 0
    for jid in range(1, model.njoints):
        jname = model.names[jid]
        if floating and jname == "root_joint":
            continue
        jm = model.joints[jid]
        leader, k, c = (jname, 1.0, 0.0) if jname in names else mimic.get(jname, (None, 0, 0))
        if leader not in names:
            print(f"{label}: joint {jname} has no counterpart in symdyn's model: skipped")
            return 0.0
        col = nb + names.index(leader) - first
        G[jm.idx_v, col] = k
        qmap.append((jm.idx_q, (7 if floating else 0) + names.index(leader) - first, k, c))
    rng = np.random.default_rng(7)
    q = rng.uniform(-2, 2, (n, m.NQ))
    if floating:
        quat = rng.normal(size=(n, 4))
        q[:, 3:7] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
    v, a = rng.uniform(-2, 2, (n, m.DOF)), rng.uniform(-3, 3, (n, m.DOF))
    tau = rng.uniform(-20, 20, (n, m.DOF))
    square = G.shape[0] == G.shape[1]
    ours = {
        "rnea": m.torque(q, v, a), "gravity": m.gravity(q), "crba": m.inertia(q),
        "nle": m.bias(q, v), "aba": m.forward_dynamics(q, v, tau),
        "com": m.com(q), "kinetic": m.kinetic_energy(q, v), "potential": m.potential_energy(q),
    }
    worst = {k: 0.0 for k in ours}
    for k in range(n):
        qp = np.zeros(model.nq)
        for i, j, mult, off in qmap:
            qp[i] = mult * q[k][j] + off
        vp, ap = G @ v[k], G @ a[k]
        mm = pin.crba(model, data, qp)
        mm = np.triu(mm) + np.triu(mm, 1).T
        theirs = {
            "rnea": G.T @ pin.rnea(model, data, qp, vp, ap),
            "gravity": G.T @ pin.computeGeneralizedGravity(model, data, qp),
            "crba": G.T @ mm @ G,
            "nle": G.T @ pin.nonLinearEffects(model, data, qp, vp),
            # aba where G is a permutation; with a mimic joint (constrained) the round trip
            # through rnea instead.
            "aba": G.T @ pin.aba(model, data, qp, vp, G @ tau[k]) if square
            else np.linalg.solve(G.T @ mm @ G, tau[k] - G.T @ pin.nonLinearEffects(model, data, qp, vp)),
            "com": pin.centerOfMass(model, data, qp),
            "kinetic": pin.computeKineticEnergy(model, data, qp, vp),
            "potential": pin.computePotentialEnergy(model, data, qp),
        }
        for key, want in theirs.items():
            got, want = np.asarray(ours[key][k]), np.asarray(want)
            err = np.max(np.abs(got - want)) / max(1.0, np.max(np.abs(want)))
            worst[key] = max(worst[key], err)
    print(f"{label:<8} {'floating' if floating else 'fixed':<8} nv {m.DOF:>2}, {n} states: "
          + " ".join(f"{k} {e:.0e}" for k, e in worst.items()))
    return max(worst.values())


def best(f, reps, runs=7):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        for _ in range(reps):
            f()
        times.append((time.perf_counter() - start) / reps)
    return min(times)


def speed():
    m = install("puma560", "robots/puma560.urdf", False, ["--allow-nonphysical"])
    model = pin.buildModelFromUrdf(os.path.join(ROOT, "robots/puma560.urdf"))
    data = model.createData()
    rng = np.random.default_rng(1)
    q, v, a = (rng.uniform(-1, 1, m.DOF) for _ in range(3))
    print(f"one torque from Python: symdyn {1e9 * best(lambda: m.torque(q, v, a), 100000):.0f} ns, "
          f"pin.rnea {1e9 * best(lambda: pin.rnea(model, data, q, v, a), 100000):.0f} ns")
    n = 10**6
    Q, V, A = (rng.uniform(-1, 1, (n, m.DOF)) for _ in range(3))
    t = best(lambda: m.torque(Q, V, A), 1)
    print(f"10^6 torques: symdyn batch {1e3 * t:.1f} ms ({n / t / 1e6:.1f} M states/s)")
    k = 10**4
    t = best(lambda: [pin.rnea(model, data, Q[i], V[i], A[i]) for i in range(k)], 1, 3) * n / k
    print(f"10^6 torques: Python loop over pin.rnea {1e3 * t:.0f} ms ({n / t / 1e6:.2f} M states/s)")
    try:
        import jax
        import jax.numpy as jnp
        from adam.jax import KinDynComputations
    except ImportError as e:
        print(f"JAX: not installed ({e})")
        return
    jax.config.update("jax_enable_x64", True)
    kd = KinDynComputations(os.path.join(ROOT, "robots/puma560.urdf"), list(m.JOINT_NAMES),
                            gravity=jnp.array([0.0, 0.0, -9.81, 0.0, 0.0, 0.0]))
    eye, zero = jnp.eye(4), jnp.zeros(6)
    # adam has no rnea with accelerations: what a user calls is M(q) [0; a] + h(q, v).
    def torque(q, v, a):
        return (kd.mass_matrix(eye, q) @ jnp.concatenate([zero, a]) + kd.bias_force(eye, q, zero, v))[6:]
    f = jax.jit(jax.vmap(torque))
    got = np.asarray(f(jnp.asarray(Q[:8]), jnp.asarray(V[:8]), jnp.asarray(A[:8])))
    print(f"adam-robotics agrees with the package to {np.max(np.abs(got - m.torque(Q[:8], V[:8], A[:8]))):.0e} N·m")
    Qj, Vj, Aj = jnp.asarray(Q), jnp.asarray(V), jnp.asarray(A)
    f(Qj, Vj, Aj).block_until_ready()
    t = best(lambda: f(Qj, Vj, Aj).block_until_ready(), 1, 3)
    print(f"10^6 torques: jax.vmap over adam-robotics' M a + h (jit, CPU) {1e3 * t:.0f} ms ({n / t / 1e6:.2f} M states/s)")


def main():
    worst = max(compare(*r) for r in ROBOTS)
    print(f"worst relative difference {worst:.1e}")
    if "--speed" in sys.argv:
        speed()
    sys.exit(0 if worst < 1e-9 else 1)


if __name__ == "__main__":
    main()
