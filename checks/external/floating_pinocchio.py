"""Floating bases: `symdyn eval --floating --engine numeric` against Pinocchio's
`buildModelFromUrdf(path, JointModelFreeFlyer())` on random URDF trees and HyQ.

Conventions are Pinocchio's: q = [x y z qx qy qz qw, joints...] (the base origin in the world
and the unit quaternion world <- base), v = [linear, angular velocity of the base in its own
frame, joint rates...], the base's generalised force the wrench on it in its frame; joints
matched by name (symdyn's "joints" begin with "root_joint"). Compared: rnea, gravity, crba,
nonLinearEffects, aba, computeMinverse, computeRNEADerivatives and computeABADerivatives (in
the tangent space; symdyn's numeric engine by central differences there, about 1e-8),
computeCoriolisMatrix (the matrix, and C·v), the tip's placement and LOCAL_WORLD_ALIGNED frame Jacobian,
centerOfMass, jacobianCenterOfMass, the energies, computeCentroidalMap,
computeCentroidalMapTimeVariation (dAg·v) and ccrba's Ig.

    cargo build --release && python3 checks/external/floating_pinocchio.py [-v] [--erd]

rbd-benchmarks' iiwa, HyQ and Atlas (`robots/external/rbd-benchmarks/`), fixed and floating.

With --erd, also every robot of example-robot-data (as `example_robot_data_trees.py` finds
them) on a free-flyer: the whole tree, the tool symdyn's tip's (as that script picks it).
Robots with mimic joints are left out here (Pinocchio's free-flyer model makes a follower
independent; the fixed-base script covers them through its chain rule); a robot symdyn or
Pinocchio refuses is listed with the reason.
"""
import json, math, os, subprocess, sys, tempfile
import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(__file__))
from trees_pinocchio import make_tree, tool_frame  # noqa: E402

SYMDYN = os.environ.get("SYMDYN", "target/release/symdyn")
TMP = tempfile.mkdtemp(prefix="symdyn-floating-")
ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


ENGINES = ("numeric", "symbolic")


def check(label, path, tool, extra=(), floating=True):
    return max(check_engine(label, path, tool, engine, extra, floating) for engine in ENGINES)


def check_engine(label, path, tool, engine, extra, floating=True):
    """One engine against Pinocchio; `floating=False`: the same on the fixed base."""
    if floating:
        model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    else:
        model = pin.buildModelFromUrdf(path)
    model.gravity.linear = np.array([0, 0, -9.81])
    data = model.createData()
    nv = model.nv
    nb, flag = (6, ["--floating"]) if floating else (0, [])
    rng = np.random.default_rng(len(label))
    neutral = (["0"] * 6 + ["1"] if floating else []) + ["0"] * (nv - nb)
    out = subprocess.run([SYMDYN, "eval", path, *flag, "--json", "--q", ",".join(neutral),
                          *extra], capture_output=True, text=True)
    if out.returncode != 0:
        print(f"{label}: symdyn refused: {out.stderr.strip()}")
        return math.inf
    names = json.loads(out.stdout)[0]["joints"]
    order = [model.getJointId(n) for n in names]
    if floating:
        assert names[0] == "root_joint"
        joints = order[1:]
        p = np.concatenate([np.arange(6)] + [[model.joints[j].idx_v] for j in joints]).astype(int)
    else:
        joints = order
        p = np.array([model.joints[j].idx_v for j in joints], dtype=int)
    states = []
    for _ in range(10):
        quat = rng.normal(size=4); quat /= np.linalg.norm(quat)
        qj = rng.uniform(-2, 2, nv - nb)
        base = list(rng.uniform(-1, 1, 3)) + list(quat) if floating else []
        states.append({"q": base + list(qj),
                       "qd": list(rng.uniform(-2, 2, nv)), "qdd": list(rng.uniform(-3, 3, nv)),
                       "tau": list(rng.uniform(-5, 5, nv))})
    sf = f"{TMP}/{label}.json"
    json.dump(states, open(sf, "w"))
    out = subprocess.run([SYMDYN, "eval", path, *flag, "--json", "--states", sf,
                          "--engine", engine, *extra], capture_output=True, text=True)
    if out.returncode != 0:
        print(f"{label}: symdyn refused: {out.stderr.strip()}")
        return math.inf
    fid = model.getFrameId(tool)
    worst, notes = {}, set()
    for s, r in zip(states, json.loads(out.stdout)):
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
        v, a, tau = np.zeros(nv), np.zeros(nv), np.zeros(nv)
        v[p], a[p], tau[p] = s["qd"], s["qdd"], s["tau"]
        vec = lambda x: np.asarray(x)[p]
        mat = lambda x: np.asarray(x)[np.ix_(p, p)]
        sym = lambda m: np.triu(m) + np.triu(m, 1).T
        dq, dv, _ = (x.copy() for x in pin.computeRNEADerivatives(model, data, q, v, a))
        adq, adv, _ = (x.copy() for x in pin.computeABADerivatives(model, data, q, v, tau))
        cm = pin.computeCoriolisMatrix(model, data, q, v).copy()
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        T = data.oMf[fid].homogeneous.copy()
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)[:, p]
        com = pin.centerOfMass(model, data, q).copy()
        Jcom = pin.jacobianCenterOfMass(model, data, q)[:, p]
        kinetic = pin.computeKineticEnergy(model, data, q, v)
        potential = pin.computePotentialEnergy(model, data, q)
        Ag = pin.computeCentroidalMap(model, data, q)[:, p].copy()
        dAg = pin.computeCentroidalMapTimeVariation(model, data, q, v)
        dAgv = dAg @ v
        pin.ccrba(model, data, q, v)
        Ig = data.Ig.matrix().copy()
        # A massless base link with one joint on it (rbd-benchmarks' iiwa, floating: its
        # "world" link) makes the base's rotation and that joint's one motion of one body:
        # M is singular and forward dynamics, M⁻¹ and their derivatives do not exist.
        singular = np.linalg.cond(pin.crba(model, data, q)) > 1e12
        skip = ("aba", "Minverse", "aba_dq", "aba_dv") if singular else ()
        if singular:
            notes.add("M singular: aba, Minverse and their derivatives not compared")
        for name, x, y, tol in [
            ("torque", vec(pin.rnea(model, data, q, v, a)), r["torque"], 1e-9),
            ("gravity", vec(pin.computeGeneralizedGravity(model, data, q)), r["gravity"], 1e-9),
            ("inertia", mat(sym(pin.crba(model, data, q))), r["inertia"], 1e-9),
            ("bias", vec(pin.nonLinearEffects(model, data, q, v)), np.add(r["coriolis"], r["gravity"]), 1e-9),
            ("aba", vec(pin.aba(model, data, q, v, tau)), r["forward"], 1e-9),
            ("Minverse", mat(sym(pin.computeMinverse(model, data, q))), r["inverse_inertia"], 1e-9),
            ("rnea_dq", mat(dq), r["torque_dq"], 1e-6),
            ("rnea_dv", mat(dv), r["torque_dqd"], 1e-6),
            ("aba_dq", mat(adq), r["forward_dq"], 1e-6),
            ("aba_dv", mat(adv), r["forward_dqd"], 1e-6),
            ("coriolis_v", vec(cm @ v), np.asarray(r["coriolis_matrix"]) @ np.asarray(s["qd"]), 1e-6),
            ("coriolis_matrix", mat(cm), r["coriolis_matrix"], 1e-6),
            ("fkine", T, r["fkine"], 1e-9),
            ("jacobian0", J, r["jacobian0"], 1e-9),
            ("com", com, r["com"], 1e-9),
            ("com_jacobian", Jcom, r["com_jacobian"], 1e-9),
            ("kinetic_energy", kinetic, r["kinetic_energy"], 1e-9),
            ("potential_energy", potential, r["potential_energy"], 1e-9),
            ("centroidal_map", Ag, r["centroidal_map"], 1e-9),
            ("centroidal_bias", dAgv, r["centroidal_bias"], 1e-9),
            ("centroidal_inertia", Ig, r["centroidal_inertia"], 1e-9),
        ]:
            if name in skip:
                continue
            x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float).reshape(np.shape(x))
            if x.ndim == 0:
                x, y = x.reshape(1), y.reshape(1)
            err = np.max(np.abs(x - y)) / max(1.0, np.max(np.abs(x)))
            if err > tol and "-v" in sys.argv:
                print(f"{label} {name}: {err:.2e}\n{x}\n{y}")
            worst[name] = max(worst.get(name, (0.0, tol))[0], err), tol
    if engine == "symbolic":  # exact: the derivatives too
        for k in ("rnea_dq", "rnea_dv", "aba_dq", "aba_dv", "coriolis_v", "coriolis_matrix"):
            if k in worst:
                worst[k] = worst[k][0], 1e-9
    print(f"{label:<10} {engine:<8} {'floating' if floating else 'fixed':<8} nv {nv:>2}: "
          + " ".join(f"{k} {e:.0e}" for k, (e, _) in worst.items()) + "".join(f" ({n})" for n in notes))
    return max(e / tol for e, tol in worst.values())


def example_robot_data():
    """Every example-robot-data URDF without mimic joints, floating; the worst ratio."""
    import example_robot_data_trees as trees  # noqa: E402 (its loaders, Tree, tool_link)
    worst = 0.0
    entries, _ = trees.ERD.collection(False)
    for name, _aliases, path, _note in entries:
        label = name[:10]
        if path is None:
            continue
        try:
            tree = trees.ERD.Tree(path)
        except Exception as e:  # noqa: BLE001
            print(f"{label}: cannot parse: {e}")
            continue
        if len(tree.roots) != 1 or any(tree.is_mimic(n) for n in tree.joints):
            print(f"{label}: left out ({'mimic joints' if len(tree.roots) == 1 else 'several roots'})")
            continue
        extra = []
        probe = lambda extra: subprocess.run([SYMDYN, "eval", path, "--json", "--q", "0", *extra],
                                             capture_output=True, text=True)
        # Floating, the base link's own inertia counts too: probe that for non-physical ones.
        if "--allow-nonphysical" in probe(["--floating"]).stderr:
            extra = ["--allow-nonphysical"]
        out = probe(extra)
        # The probe's q has the wrong length on purpose: the error names the joints' count.
        try:
            dof = int(out.stderr.split("expected ")[1].split()[0].rstrip(","))
        except (IndexError, ValueError):
            print(f"{label}: symdyn refused: {out.stderr.strip()}")
            continue
        out = subprocess.run([SYMDYN, "eval", path, "--json", "--q", ",".join(["0"] * dof), *extra],
                             capture_output=True, text=True)
        if out.returncode != 0:
            print(f"{label}: symdyn refused: {out.stderr.strip()}")
            continue
        tip = json.loads(out.stdout)[0]["tip"]
        order, kids = trees.preorder(tree, tree.roots[0])
        tool = trees.tool_link(tree, kids, tip)
        try:
            worst = max(worst, check(label, path, tool, extra))
        except Exception as e:  # noqa: BLE001
            print(f"{label}: Pinocchio cannot load or run it: {e}")
    return worst


def main():
    worst = 0.0
    for seed in range(12):
        text, child = make_tree(3 + seed % 8, 100 + seed)
        # A trunk with mass: a massless base link with one joint on it would make the base's
        # rotation and that joint's the same motion of one body, and M singular.
        trunk = ('<link name="base"><inertial><origin xyz="0.01 -0.02 0.03" rpy="0.1 0.2 0.3"/>'
                 '<mass value="7.5"/><inertia ixx="0.2" ixy="0.01" ixz="-0.02" iyy="0.3" iyz="0.015" izz="0.25"/>'
                 '</inertial></link>')
        text = text.replace('<link name="base"/>', trunk)
        path = f"{TMP}/t{seed}.urdf"
        open(path, "w").write(text)
        out = subprocess.run([SYMDYN, "eval", path, "--json", "--q", ",".join(["0"] * (3 + seed % 8)),
                              "--allow-nonphysical"], capture_output=True, text=True)
        tip = json.loads(out.stdout)[0]["tip"]
        worst = max(worst, check(f"tree{seed}", path, tool_frame(child, tip), ["--allow-nonphysical"]))
    hyq = os.path.join(ROOT, "robots", "external", "hyq.urdf")
    worst = max(worst, check("hyq", hyq, "rh_foot", ["--allow-nonphysical"]))
    # rbd-benchmarks' three robots, fixed and floating (the tool: symdyn's tip, its last joint's
    # child link).
    rbd = os.path.join(ROOT, "robots", "external", "rbd-benchmarks")
    for name, tool in (("iiwa", "lbr_iiwa_link_7"), ("hyq", "rh_lowerleg"), ("atlas", "r_foot")):
        for floating in (False, True):
            label = f"rbd-{name}{'-f' if floating else ''}"
            worst = max(worst, check(label, os.path.join(rbd, f"{name}.urdf"), tool, (), floating))
    if "--erd" in sys.argv:
        worst = max(worst, example_robot_data())
    print(f"worst error / tolerance: {worst:.1e}")
    sys.exit(0 if worst < 1 else 1)


if __name__ == "__main__":
    main()
