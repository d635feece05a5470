"""Kinematic trees on a fixed base: symdyn against Pinocchio (pip `pin`) on random URDF trees.

Each tree has revolute, continuous, prismatic and fixed joints with arbitrary axes, origins
and rotated inertials; every new link hangs from a random earlier one, so the trees have
several branches (and chains of fixed links inside and at the ends of branches). symdyn loads
the whole tree (its default); Pinocchio `buildModelFromUrdf`. Joints are matched by name
(symdyn's `"joints"`, Pinocchio's `model.names`), so the two coordinate orders may differ.

Compared at random states, both engines of `symdyn eval --json`: `rnea` (torque),
`computeGeneralizedGravity`, `crba`, `nonLinearEffects` (coriolis + gravity), `aba`,
`computeMinverse`, `computeRNEADerivatives`, `computeABADerivatives`, `computeCoriolisMatrix`
(as C·q̇: any two factorisations of the Coriolis terms give the same product), and the tip's
frame placement and LOCAL_WORLD_ALIGNED frame Jacobian (symdyn's `"tip"`: its tool frame is
the tip body's, or the unique deepest link below it through fixed joints).

    cargo build --release && python3 checks/external/trees_pinocchio.py [SEED] [-v]
"""
import json, math, os, random, subprocess, sys, tempfile
import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(__file__))
from pinocchio_urdf import inertia_xml  # noqa: E402

SYMDYN = os.environ.get("SYMDYN", "target/release/symdyn")
TMP = tempfile.mkdtemp(prefix="symdyn-trees-")


def rnd(a, b):
    return random.uniform(a, b)


def make_tree(n, seed):
    """A URDF tree with `n` moving joints; returns (text, child link of each joint)."""
    random.seed(seed)
    np.random.seed(seed)
    links, joints, child = ['<link name="base"/>'], [], {}
    names = ["base"]
    moving, k = 0, 0
    while moving < n:
        k += 1
        name = f"l{k}"
        # Mostly from a recent link (long branches), sometimes from any (new branches).
        parent = names[-1] if random.random() < 0.5 else random.choice(names)
        m = rnd(0.1, 5)
        links.append(
            f'<link name="{name}"><inertial><origin xyz="{rnd(-.2,.2)!r} {rnd(-.2,.2)!r} {rnd(-.2,.2)!r}" '
            f'rpy="{rnd(-3,3)!r} {rnd(-1.5,1.5)!r} {rnd(-3,3)!r}"/><mass value="{m!r}"/>{inertia_xml(m)}</inertial></link>')
        r = random.random()
        jt = "fixed" if r < 0.2 else ("prismatic" if r < 0.4 else ("continuous" if r < 0.5 else "revolute"))
        ax = np.random.randn(3)
        ax /= np.linalg.norm(ax)
        if random.random() < 0.4:
            ax = np.eye(3)[random.randrange(3)] * random.choice([1, -1])
        origin = (f'<origin xyz="{rnd(-.4,.4)!r} {rnd(-.4,.4)!r} {rnd(-.4,.4)!r}" '
                  f'rpy="{rnd(-3,3)!r} {rnd(-1.5,1.5)!r} {rnd(-3,3)!r}"/>')
        lim = '<limit lower="-2" upper="2" effort="100" velocity="2"/>' if jt in ("revolute", "prismatic") else ""
        axis = f'<axis xyz="{float(ax[0])!r} {float(ax[1])!r} {float(ax[2])!r}"/>' if jt != "fixed" else ""
        joints.append(f'<joint name="j{k}" type="{jt}"><parent link="{parent}"/><child link="{name}"/>'
                      f'{origin}{axis}{lim}</joint>')
        child[f"j{k}"] = (name, jt, parent)
        names.append(name)
        if jt != "fixed":
            moving += 1
    return '<robot name="tree">' + "".join(links) + "".join(joints) + "</robot>", child


def tool_frame(child, tip_joint):
    """The link symdyn puts the tool on: the unique deepest fixed-joint descendant of the
    tip joint's child link, else that link."""
    link = child[tip_joint][0]
    depth, best = {link: 0}, [link]
    frontier = [link]
    while frontier:
        nxt = []
        for l in frontier:
            for (c, jt, p) in child.values():
                if p == l and jt == "fixed":
                    depth[c] = depth[l] + 1
                    nxt.append(c)
        frontier = nxt
        if nxt:
            best = nxt
    return best[0] if len(best) == 1 else link


def configuration(model, order, q0):
    """Pinocchio's q for symdyn's coordinates `q0` (a continuous joint is (cos, sin))."""
    q = np.zeros(model.nq)
    for i, jid in enumerate(order):
        jm = model.joints[jid]
        if jm.nq == 2:
            q[jm.idx_q], q[jm.idx_q + 1] = math.cos(q0[i]), math.sin(q0[i])
        else:
            q[jm.idx_q] = q0[i]
    return q


def check(n, seed, engine):
    text, child = make_tree(n, seed)
    path = f"{TMP}/t{seed}.urdf"
    open(path, "w").write(text)
    model = pin.buildModelFromUrdf(path)
    model.gravity.linear = np.array([0, 0, -9.81])
    data = model.createData()
    assert model.nv == n, (model.nv, n)
    rng = np.random.default_rng(seed)
    states = [{"q": rng.uniform(-2, 2, n).tolist(), "qd": rng.uniform(-2, 2, n).tolist(),
               "qdd": rng.uniform(-3, 3, n).tolist(), "tau": rng.uniform(-5, 5, n).tolist()}
              for _ in range(10)]
    sf = f"{TMP}/s{seed}.json"
    json.dump(states, open(sf, "w"))
    out = subprocess.run([SYMDYN, "eval", path, "--states", sf, "--json", "--engine", engine,
                          "--allow-nonphysical"], capture_output=True, text=True)
    if out.returncode != 0:
        print(f"seed {seed}: symdyn refused: {out.stderr.strip()}")
        return math.inf, 0
    res = json.loads(out.stdout)
    names = res[0]["joints"]
    order = [model.getJointId(name) for name in names]
    # v index in Pinocchio of symdyn's coordinate i.
    p = np.array([model.joints[jid].idx_v for jid in order])
    fid = model.getFrameId(tool_frame(child, res[0]["tip"]))
    worst = {}
    for s, r in zip(states, res):
        q0 = np.array(s["q"])
        q = configuration(model, order, q0)
        qd, qdd, tau = np.zeros(n), np.zeros(n), np.zeros(n)
        qd[p], qdd[p], tau[p] = s["qd"], s["qdd"], s["tau"]
        sym = lambda m: np.triu(m) + np.triu(m, 1).T
        vec = lambda x: np.asarray(x)[p]
        mat = lambda x: np.asarray(x)[np.ix_(p, p)]
        # Copies: Pinocchio returns views of `data`, which the next call overwrites.
        dq, dv, _ = (x.copy() for x in pin.computeRNEADerivatives(model, data, q, qd, qdd))
        adq, adv, _ = (x.copy() for x in pin.computeABADerivatives(model, data, q, qd, tau))
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        T = data.oMf[fid].homogeneous.copy()
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)[:, p]
        cm = pin.computeCoriolisMatrix(model, data, q, qd)
        for name, a, b in [
            ("torque", vec(pin.rnea(model, data, q, qd, qdd)), r["torque"]),
            ("gravity", vec(pin.computeGeneralizedGravity(model, data, q)), r["gravity"]),
            ("inertia", mat(sym(pin.crba(model, data, q))), r["inertia"]),
            ("bias", vec(pin.nonLinearEffects(model, data, q, qd)), np.add(r["coriolis"], r["gravity"])),
            ("aba", vec(pin.aba(model, data, q, qd, tau)), r["forward"]),
            ("Minverse", mat(sym(pin.computeMinverse(model, data, q))), r["inverse_inertia"]),
            ("rnea_dq", mat(dq), r["torque_dq"]),
            ("rnea_dv", mat(dv), r["torque_dqd"]),
            ("aba_dq", mat(adq), r["forward_dq"]),
            ("aba_dv", mat(adv), r["forward_dqd"]),
            ("coriolis_qd", vec(cm @ qd), np.asarray(r["coriolis_matrix"]) @ np.asarray(s["qd"])),
            ("fkine", T, r["fkine"]),
            ("jacobian0", J, r["jacobian0"]),
        ]:
            a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float).reshape(np.shape(a))
            err = np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(a)))
            if err > TOLERANCE[engine] and "-v" in sys.argv:
                print(f"seed {seed} {engine} {name}: {err:.2e}\n{a}\n{b}")
            worst[name] = max(worst.get(name, 0.0), err)
    leaves = len(set(c[2] for c in child.values() if c[1] != "fixed"))
    print(f"seed {seed:>2} {engine:<8} {n} joints: " + " ".join(f"{k} {v:.0e}" for k, v in worst.items()))
    return max(worst.values()), leaves


# The numeric engine's derivative family is central differences (about 1e-8); every other
# quantity, and all of the symbolic engine's, is exact.
TOLERANCE = {"numeric": 1e-6, "symbolic": 1e-9}


def main():
    seeds = [int(a) for a in sys.argv[1:] if a.isdigit()] or range(30)
    worst = {"numeric": 0.0, "symbolic": 0.0}
    for seed in seeds:
        n = 3 + seed % 10
        for engine in worst:
            w, _ = check(n, seed, engine)
            worst[engine] = max(worst[engine], w)
    for engine, w in worst.items():
        print(f"{engine}: worst relative difference vs Pinocchio {w:.1e} (tolerance {TOLERANCE[engine]:.0e})")
    sys.exit(0 if all(w < TOLERANCE[e] for e, w in worst.items()) else 1)


if __name__ == "__main__":
    main()
