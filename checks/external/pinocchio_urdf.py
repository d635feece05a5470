import json, math, os, random, subprocess, sys, tempfile
import numpy as np
import pinocchio as pin

TMP = tempfile.mkdtemp(prefix="symdyn-xcheck-")
SYMDYN = os.environ.get("SYMDYN", "target/release/symdyn")

def rnd(a, b): return random.uniform(a, b)

def inertia_xml(m):
    # random SPD inertia about COM
    A = np.random.randn(3, 3)
    I = A @ A.T * 0.01 + np.eye(3) * 0.001
    return (f'<inertia ixx="{float(I[0,0])!r}" ixy="{float(I[0,1])!r}" ixz="{float(I[0,2])!r}" iyy="{float(I[1,1])!r}" iyz="{float(I[1,2])!r}" izz="{float(I[2,2])!r}"/>')

def make_urdf(n, seed):
    random.seed(seed); np.random.seed(seed)
    links, joints = [], []
    links.append('<link name="base"/>')
    parent = "base"
    moving = 0
    k = 0
    names = []
    while moving < n:
        k += 1
        name = f"l{k}"
        m = rnd(0.1, 5)
        links.append(f'<link name="{name}"><inertial><origin xyz="{rnd(-.2,.2)!r} {rnd(-.2,.2)!r} {rnd(-.2,.2)!r}" rpy="{rnd(-3,3)!r} {rnd(-1.5,1.5)!r} {rnd(-3,3)!r}"/><mass value="{m!r}"/>{inertia_xml(m)}</inertial></link>')
        r = random.random()
        jt = "fixed" if r < 0.2 else ("prismatic" if r < 0.4 else ("continuous" if r < 0.5 else "revolute"))
        ax = np.random.randn(3); ax /= np.linalg.norm(ax)
        if random.random() < 0.4:
            ax = np.eye(3)[random.randrange(3)] * random.choice([1, -1])
        origin = f'<origin xyz="{rnd(-.4,.4)!r} {rnd(-.4,.4)!r} {rnd(-.4,.4)!r}" rpy="{rnd(-3,3)!r} {rnd(-1.5,1.5)!r} {rnd(-3,3)!r}"/>'
        lim = '<limit lower="-2" upper="2" effort="100" velocity="2"/>' if jt in ("revolute", "prismatic") else ""
        axis = f'<axis xyz="{float(ax[0])!r} {float(ax[1])!r} {float(ax[2])!r}"/>' if jt != "fixed" else ""
        joints.append(f'<joint name="j{k}" type="{jt}"><parent link="{parent}"/><child link="{name}"/>{origin}{axis}{lim}</joint>')
        if jt != "fixed":
            moving += 1
            names.append(f"j{k}")
        parent = name
    # a fixed tool with mass
    links.append(f'<link name="tool"><inertial><origin xyz="0 0 0.05"/><mass value="0.3"/>{inertia_xml(0.3)}</inertial></link>')
    joints.append(f'<joint name="tj" type="fixed"><parent link="{parent}"/><child link="tool"/><origin xyz="0.01 0.02 0.1" rpy="0.1 0.2 0.3"/></joint>')
    return '<robot name="r">' + "".join(links) + "".join(joints) + "</robot>", names

def configuration(model, q0):
    """Pinocchio's configuration for joint angles q0: a continuous joint is (cos, sin)."""
    q = np.zeros(model.nq)
    for jid in range(1, model.njoints):
        jm = model.joints[jid]
        if jm.nq == 2:
            q[jm.idx_q], q[jm.idx_q + 1] = math.cos(q0[jm.idx_v]), math.sin(q0[jm.idx_v])
        else:
            q[jm.idx_q] = q0[jm.idx_v]
    return q

def check(n, seed, engine):
    text, names = make_urdf(n, seed)
    path = f"{TMP}/r{seed}.urdf"
    open(path, "w").write(text)
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    model.gravity.linear = np.array([0, 0, -9.81])
    assert model.nv == n, (model.nv, n)
    states = []
    for _ in range(20):
        q = np.random.uniform(-2, 2, n); qd = np.random.uniform(-2, 2, n); qdd = np.random.uniform(-3, 3, n)
        states.append({"q": q.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist()})
    sf = f"{TMP}/s{seed}.json"
    json.dump(states, open(sf, "w"))
    # Random inertias need not obey the triangle inequality: accepted on purpose.
    out = subprocess.run([SYMDYN, "eval", path, "--states", sf, "--json", "--engine", engine, "--allow-nonphysical"], capture_output=True, text=True)
    if out.returncode != 0:
        print("FAIL run", seed, out.stderr); return 1e9
    res = json.loads(out.stdout)
    worst = 0
    fid = model.getFrameId("tool")
    for s, r in zip(states, res):
        q0, qd, qdd = map(np.array, (s["q"], s["qd"], s["qdd"]))
        q = configuration(model, q0)
        tau = pin.rnea(model, data, q, qd, qdd)
        g = pin.computeGeneralizedGravity(model, data, q)
        M = pin.crba(model, data, q); M = np.triu(M) + np.triu(M, 1).T
        c = pin.rnea(model, data, q, qd, np.zeros(n)) - g
        pin.forwardKinematics(model, data, q); pin.updateFramePlacements(model, data)
        T = data.oMf[fid].homogeneous
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        for name, a, b in [("torque", tau, r["torque"]), ("gravity", g, r["gravity"]), ("inertia", M, r["inertia"]),
                           ("coriolis", c, r["coriolis"]), ("fkine", T, r["fkine"]), ("jacobian0", J, r["jacobian0"])]:
            b = np.asarray(b); a = np.asarray(a).reshape(b.shape)
            err = np.max(np.abs(a - b) / np.maximum(1, np.abs(a)))
            if err > 1e-9:
                print(f"seed {seed} n {n} {engine} {name}: rel err {err:.2e}")
                if "-v" in sys.argv: print(a); print(b)
            worst = max(worst, err)
    return worst

def main():
    if len(sys.argv) > 1:
        seeds = [int(sys.argv[1])]
    else:
        seeds = range(40)
    worst = 0
    for seed in seeds:
        n = 1 + seed % 9
        for engine in ("numeric", "symbolic"):
            worst = max(worst, check(n, seed, engine))
    print("worst relative error vs pinocchio:", worst)

if __name__ == "__main__":
    main()
