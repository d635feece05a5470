import json, math, os, random, subprocess, sys, tempfile, warnings
warnings.filterwarnings("ignore")
import numpy as np
import roboticstoolbox as rtb
from spatialmath import SE3

TMP = tempfile.mkdtemp(prefix="symdyn-xcheck-")
SYMDYN = os.environ.get("SYMDYN", "target/release/symdyn")

def spd():
    A = np.random.randn(3, 3)
    return A @ A.T * 0.02 + np.eye(3) * 0.001

def case(seed, modified):
    random.seed(seed); np.random.seed(seed)
    n = 1 + seed % 9
    links, yl = [], []
    for i in range(n):
        prismatic = random.random() < 0.3
        a, alpha, d, theta = (float(x) for x in (np.random.uniform(-0.5, 0.5), np.random.uniform(-3, 3), np.random.uniform(-0.5, 0.5), np.random.uniform(-3, 3)))
        if random.random() < 0.3: alpha = random.choice([0, math.pi / 2, -math.pi / 2])
        m = float(np.random.uniform(0.1, 5)); r = [float(x) for x in np.random.uniform(-0.2, 0.2, 3)]; I = spd().tolist()
        jm, G = float(np.random.uniform(0, 3e-4)), float(np.random.uniform(-100, 100))
        kw = dict(a=a, alpha=alpha, m=m, r=r, I=I, Jm=jm, G=G, B=0.0, Tc=[0.0, 0.0])
        if prismatic:
            kw['I'] = np.array(I); kw['r'] = np.array(r)
            L = (rtb.PrismaticMDH if modified else rtb.PrismaticDH)(theta=theta, offset=d, qlim=[-1, 1], **kw)
        else:
            kw['I'] = np.array(I); kw['r'] = np.array(r)
            L = (rtb.RevoluteMDH if modified else rtb.RevoluteDH)(d=d, offset=theta, **kw)
        links.append(L)
        inertia = repr(I)
        yl.append(f"  - {{joint: {'prismatic' if prismatic else 'revolute'}, a: {a!r}, alpha: {alpha!r}, d: {d!r}, theta: {theta!r}, mass: {m!r}, com: [{r[0]!r}, {r[1]!r}, {r[2]!r}], inertia: {inertia}, motor: {{Jm: {jm!r}, G: {G!r}}}}}")
    bx, br = np.random.uniform(-1, 1, 3), np.random.uniform(-1, 1, 3)
    tx, tr = np.random.uniform(-0.2, 0.2, 3), np.random.uniform(-1, 1, 3)
    grav = np.random.uniform(-10, 10, 3)
    base = SE3(*bx) * SE3.RPY(br, order="zyx")   # roll about x, pitch y, yaw z (fixed axes)
    tool = SE3(*tx) * SE3.RPY(tr, order="zyx")
    robot = rtb.DHRobot(links, base=base, tool=tool, gravity=grav)
    f = lambda v: ", ".join(repr(float(x)) for x in v)
    text = (f"name: r\nconvention: {'modified' if modified else 'standard'}\ngravity: [{f(grav)}]\n"
            f"base: {{xyz: [{f(bx)}], rpy: [{f(br)}]}}\ntool: {{xyz: [{f(tx)}], rpy: [{f(tr)}]}}\nlinks:\n" + "\n".join(yl) + "\n")
    path = f"{TMP}/dh{seed}{'m' if modified else 's'}.yaml"
    open(path, "w").write(text)
    return robot, path, n

def check(seed, modified, engine):
    robot, path, n = case(seed, modified)
    states = [{"q": np.random.uniform(-1, 1, n).tolist(), "qd": np.random.uniform(-2, 2, n).tolist(), "qdd": np.random.uniform(-3, 3, n).tolist()} for _ in range(10)]
    sf = path + ".json"; json.dump(states, open(sf, "w"))
    out = subprocess.run([SYMDYN, "eval", path, "--states", sf, "--json", "--engine", engine], capture_output=True, text=True)
    if out.returncode != 0:
        print("FAIL", path, out.stderr); return 1e9
    worst = 0
    for s, r in zip(states, json.loads(out.stdout)):
        q, qd, qdd = map(np.array, (s["q"], s["qd"], s["qdd"]))
        z = np.zeros(n)
        rp = lambda a, b, c, g=None: robot.rne_python(a, b, c, gravity=g)
        M = np.column_stack([rp(q, z, np.eye(n)[j], [0, 0, 0]) for j in range(n)])
        ref = {
            "torque": rp(q, qd, qdd),
            "gravity": rp(q, z, z),
            "inertia": M,
            "coriolis": rp(q, qd, z, [0, 0, 0]),
            "fkine": robot.fkine(q).A,
            "jacobian0": robot.jacob0(q),
        }
        for k, a in ref.items():
            b = np.asarray(r[k]); a = np.asarray(a).reshape(b.shape)
            err = np.max(np.abs(a - b) / np.maximum(1, np.abs(a)))
            if err > 1e-9:
                print(f"{path} {engine} {k}: {err:.2e}")
                if "-v" in sys.argv: print(a); print(b)
            worst = max(worst, err)
    return worst

seeds = [int(sys.argv[1])] if len(sys.argv) > 1 and sys.argv[1].isdigit() else range(30)
worst = 0
for seed in seeds:
    for modified in (False, True):
        for engine in ("numeric", "symbolic"):
            worst = max(worst, check(seed, modified, engine))
print("worst relative error vs the Robotics Toolbox:", worst)
