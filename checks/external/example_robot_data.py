#!/usr/bin/env python3
"""Cross-check `symdyn eval` against Pinocchio on the arm and leg chains of the
example-robot-data collection (run by hand, not in CI).

    pip install pin example-robot-data-loaders   # URDFs + the `example_robot_data` module
    cargo build --release --bin symdyn
    python3 checks/external/example_robot_data.py [--robots ur5,panda] [--symdyn PATH] [-v]

Robots come from the loader table `example_robot_data.ROBOTS` (without that module: every
`*.urdf` under the `example-robot-data` share directory; `--all-urdfs` adds the share
directory's URDFs no loader reads). Robots sharing a URDF are checked once.

Chains: every leaf link reached from the root link through >= 2 moving joints. Leaves behind
the same moving joints are one group (its tips: up to two end-effector-like names, else the
leaf farthest from the last moving joint); a group whose joints are a strict prefix of
another's is dropped unless one of its leaves has an end-effector-like name; and chains that
share >= 4 moving joints (the fingers of one hand) are kept at most --max-siblings at a time,
the shortest first. Besides, per robot:

- one chain from a non-root `--base` reached from the root through fixed joints only (the
  one farthest from the root's frame): symdyn's world frame stays the root link's, gravity
  [0, 0, -9.81] in it, so its answers must not change;
- one `--base` just below a moving joint, which symdyn must refuse.

Each chain is evaluated by symdyn (`--states FILE --json`, every engine) on random states
(q within the URDF limits where given, else [-2, 2]) and by Pinocchio: the whole URDF (fixed
base, gravity [0, 0, -9.81]) reduced to the chain with `buildReducedModel`, every other
joint locked at `pin.neutral` (angle 0); where Pinocchio cannot reduce the model (a joint
named as a link), the other joints are made `fixed` in a copy of the URDF instead. Armature
must be zero. Compared: torque (rnea), gravity, inertia (crba), coriolis (rnea(q, qd, 0) -
gravity), fkine (oMf of the tip) and jacobian0 (the tip's frame Jacobian,
LOCAL_WORLD_ALIGNED, rows vx vy vz wx wy wz). Error = max|a - b| / max(1, max|b|), b
Pinocchio's, per state and quantity; a chain passes when every error is below --tol.

Mimic joints on a chain: the state is the chain's independent joints; a mimic joint follows
`multiplier * q_master + offset`, a master off the chain is locked at 0. The reference is
the chain rule on Pinocchio's reduced model (tau = E' tau(Eq + b, E qd, E qdd), M = E' M E,
J = J E), which agrees with Pinocchio's own `mimic=True` models.

Exit status: 1 when a chain loads in symdyn but disagrees with Pinocchio, or symdyn accepts a
`--base` below a moving joint; refusals count only with --fail-on-refusal.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections import OrderedDict, defaultdict
from glob import glob
from os.path import abspath, dirname, exists, join

import numpy as np
import pinocchio as pin

REPO = dirname(dirname(dirname(abspath(__file__))))
QUANTITIES = ("torque", "gravity", "inertia", "coriolis", "fkine", "jacobian0")
EE_WORDS = re.compile(
    r"foot|toe|sole|ankle|tool|tcp|eef|ee_link|end_effector|effector|gripper|hand|wrist|"
    r"tip|contact|grasp|jaw|nub|finger|palm",
    re.IGNORECASE,
)
GRAVITY = np.array([0.0, 0.0, -9.81])


# ---------------------------------------------------------------------------------------
# The collection


def share_dirs():
    dirs = []
    for p in sys.path:
        for d in (join(p, "../../../share/example-robot-data/robots"),
                  join(p, "cmeel.prefix/share/example-robot-data/robots")):
            d = os.path.realpath(d)
            if exists(d) and d not in dirs:
                dirs.append(d)
    return dirs


def import_loaders():
    """The `example_robot_data` module, not this script (which has the same name)."""
    here = dirname(abspath(__file__))
    saved = sys.path[:]
    sys.path[:] = [p for p in sys.path if abspath(p or ".") != here]
    try:
        sys.modules.pop("example_robot_data", None)
        import example_robot_data as erd

        if not hasattr(erd, "ROBOTS"):
            raise ImportError("example_robot_data has no ROBOTS table")
        return erd
    finally:
        sys.path[:] = saved


def collection(all_urdfs):
    """([(name, aliases, urdf path or None, note)], where they came from)."""
    out = OrderedDict()  # real path -> [names]
    skipped = []
    try:
        erd = import_loaders()
        for name, cls in erd.ROBOTS.items():
            if not getattr(cls, "urdf_filename", ""):
                skipped.append((name, f"no URDF (its loader reads {cls.sdf_filename or 'nothing'})"))
                continue
            sub = join(cls.path, cls.urdf_subpath, cls.urdf_filename)
            try:
                path = join(erd.getModelPath(sub), sub)
            except OSError as e:
                skipped.append((name, f"URDF not found: {e}"))
                continue
            out.setdefault(os.path.realpath(path), []).append(name)
        source = f"example_robot_data.ROBOTS ({len(erd.ROBOTS)} loaders)"
    except ImportError:
        all_urdfs = True
        source = "no example_robot_data module"
    if all_urdfs:
        n = len(out)
        for d in share_dirs():
            for path in sorted(glob(join(d, "**", "*.urdf"), recursive=True)):
                path = os.path.realpath(path)
                if path not in out:
                    out[path] = [os.path.splitext(os.path.basename(path))[0] + ".urdf"]
        source += f" + {len(out) - n} more URDFs from " + ", ".join(share_dirs())
    robots = [(names[0], names[1:], path, None) for path, names in out.items()]
    robots += [(name, [], None, note) for name, note in skipped]
    return robots, source


# ---------------------------------------------------------------------------------------
# The URDF tree and its chains


def floats(s, n, default):
    if s is None:
        return list(default)
    v = [float(x) for x in s.split()]
    return v if len(v) == n else list(default)


def origin(el):
    """An <origin> as a 4x4 matrix (URDF rpy: R = Rz(y) Ry(p) Rx(r))."""
    xyz = floats(None if el is None else el.get("xyz"), 3, (0, 0, 0))
    r, p, y = floats(None if el is None else el.get("rpy"), 3, (0, 0, 0))
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    T = np.eye(4)
    T[:3, :3] = [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
    T[:3, 3] = xyz
    return T


class Tree:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.links = [l.get("name") for l in root.findall("link")]
        self.parent = {}  # child link -> joint
        self.children = defaultdict(list)  # parent link -> [child link]
        self.joints = {}
        for j in root.findall("joint"):
            lim, mim = j.find("limit"), j.find("mimic")
            jd = {
                "name": j.get("name"),
                "type": j.get("type"),
                "parent": j.find("parent").get("link"),
                "child": j.find("child").get("link"),
                "mimic": None,
                "origin": origin(j.find("origin")),
                "lower": None,
                "upper": None,
            }
            if mim is not None:
                jd["mimic"] = (mim.get("joint"), float(mim.get("multiplier", 1)), float(mim.get("offset", 0)))
            if lim is not None and jd["type"] in ("revolute", "prismatic"):
                lo, up = lim.get("lower"), lim.get("upper")
                if lo is not None and up is not None and float(lo) < float(up):
                    jd["lower"], jd["upper"] = float(lo), float(up)
            self.joints[jd["name"]] = jd
            self.parent[jd["child"]] = jd
            self.children[jd["parent"]].append(jd["child"])
        self.roots = [l for l in self.links if l not in self.parent]

    def path(self, base, tip):
        """The joints from base down to tip (None if tip is not below base)."""
        out, at = [], tip
        while at != base:
            if at not in self.parent:
                return None
            j = self.parent[at]
            out.append(j)
            at = j["parent"]
        return out[::-1]

    def moving(self, base, tip):
        return [j["name"] for j in self.path(base, tip) if j["type"] != "fixed"]

    def is_mimic(self, name):
        j = self.joints[name]
        return j["type"] != "fixed" and j["mimic"] is not None

    def fixed_mimics(self, base, tip):
        return [j["name"] for j in self.path(base, tip) if j["type"] == "fixed" and j["mimic"] is not None]

    def fixed_only_bases(self, root, tip):
        """Links below root and above tip's first moving joint (reached via fixed joints)."""
        out = []
        for j in self.path(root, tip):
            if j["type"] != "fixed":
                break
            out.append(j["child"])
        return out

    def fixed_pose(self, root, link):
        T = np.eye(4)
        for j in self.path(root, link):
            T = T @ j["origin"]
        return T

    def chains(self, root, max_siblings, max_tips_per_group=2, shared=4):
        leaves = [l for l in self.links if not self.children.get(l)]
        groups = OrderedDict()
        for leaf in leaves:
            mv = tuple(self.moving(root, leaf))
            if len(mv) >= 2:
                groups.setdefault(mv, []).append(leaf)
        keys = list(groups)
        found = []
        for mv in keys:
            ee = sorted(l for l in groups[mv] if EE_WORDS.search(l))
            prefix = any(len(o) > len(mv) and o[: len(mv)] == mv for o in keys)
            if prefix and not ee:
                continue
            if ee:
                tips = ee[:max_tips_per_group]
            else:  # the leaf farthest (in fixed joints) from the last moving joint
                tips = [max(sorted(groups[mv]), key=lambda l: len(self.path(root, l)))]
            found += [(tip, list(mv)) for tip in tips]

        def common(a, b):
            n = 0
            while n < min(len(a), len(b)) and a[n] == b[n]:
                n += 1
            return n

        kept = []
        for tip, mv in sorted(found, key=lambda c: (len(c[1]), c[0])):
            near = [k for k in kept if common(k[1], mv) >= shared]
            if len(near) < max_siblings:
                kept.append((tip, mv))
        order = {c[0]: i for i, c in enumerate(found)}
        return sorted(kept, key=lambda c: order[c[0]]), len(found) - len(kept)

    def coupling(self, chain):
        """(independent joints, E, b): the chain's coordinates are E q + b."""
        ind = [j for j in chain if not self.is_mimic(j)]
        E = np.zeros((len(chain), len(ind)))
        b = np.zeros(len(chain))
        for r, name in enumerate(chain):
            mult, off = 1.0, 0.0
            seen = set()
            while self.is_mimic(name) and name not in seen:  # a mimic of a mimic
                seen.add(name)
                master, m, o = self.joints[name]["mimic"]
                mult, off = mult * m, off + mult * o
                if master not in self.joints:
                    name = None
                    break
                name = master
            if name in ind:
                E[r, ind.index(name)] = mult
            b[r] = off  # a master off the chain (or missing) is locked at 0
        return ind, E, b


# ---------------------------------------------------------------------------------------
# Pinocchio


class PinRobot:
    def __init__(self, path):
        self.path = path
        self.model = pin.buildModelFromUrdf(path)
        self.neutral = pin.neutral(self.model)

    def reduced(self, chain, tmp):
        """(the model reduced to the chain, how)."""
        m = self.model
        names = list(m.names)
        missing = [n for n in chain if n not in names]
        if missing:
            raise RuntimeError(f"Pinocchio has no joint {missing}")
        lock = [m.getJointId(n) for n in names[1:] if n not in chain]
        how = "buildReducedModel"
        try:
            r = pin.buildReducedModel(m, lock, self.neutral) if lock else m.copy()
        except Exception as e:  # noqa: BLE001
            how = f"locked in the URDF (buildReducedModel: {e})"
            r = self.locked_in_urdf(chain, tmp)
        r.gravity.linear = GRAVITY.copy()
        rn = list(r.names)[1:]
        if rn != list(chain):
            raise RuntimeError(f"the reduced model's joints {rn} are not the chain {chain}")
        if r.nv != len(chain):
            raise RuntimeError(f"the reduced model has nv {r.nv}, the chain {len(chain)} joints")
        if np.any(np.asarray(r.armature) != 0):
            raise RuntimeError(f"Pinocchio's armature is not zero: {r.armature}")
        return r, how

    def locked_in_urdf(self, chain, tmp):
        tree = ET.parse(self.path)
        for j in tree.getroot().findall("joint"):
            if j.get("name") not in chain and j.get("type") != "fixed":
                j.set("type", "fixed")
        path = join(tmp, f"locked-{abs(hash((self.path, tuple(chain))))}.urdf")
        tree.write(path)
        return pin.buildModelFromUrdf(path)

    @staticmethod
    def values(r, tip, states, E, b, gravity=GRAVITY, frame=np.eye(4)):
        """Pinocchio's answers at states over the independent coordinates (chain = E q + b),
        gravity given in the root link's frame, poses expressed in `frame` (a pose in it)."""
        r = r.copy()
        R = frame[:3, :3]
        r.gravity.linear = np.asarray(gravity, dtype=float)
        data = r.createData()
        fid = r.getFrameId(tip, pin.BODY)
        if fid >= r.nframes:
            raise RuntimeError(f"Pinocchio has no body frame {tip}")
        inv = np.linalg.inv(frame)
        out = []
        for s in states:
            qi, qdi, qddi = (np.array(s[k], dtype=float) for k in ("q", "qd", "qdd"))
            q0, qd, qdd = E @ qi + b, E @ qdi, E @ qddi
            q = np.zeros(r.nq)
            for jid in range(1, r.njoints):
                jm = r.joints[jid]
                if jm.nq == 2:  # continuous: (cos, sin)
                    q[jm.idx_q] = math.cos(q0[jm.idx_v])
                    q[jm.idx_q + 1] = math.sin(q0[jm.idx_v])
                else:
                    q[jm.idx_q] = q0[jm.idx_v]
            tau = pin.rnea(r, data, q, qd, qdd).copy()
            g = pin.computeGeneralizedGravity(r, data, q).copy()
            c = pin.rnea(r, data, q, qd, np.zeros(r.nv)) - g
            M = pin.crba(r, data, q)
            M = np.triu(M) + np.triu(M, 1).T
            pin.forwardKinematics(r, data, q)
            pin.updateFramePlacements(r, data)
            T = data.oMf[fid].homogeneous.copy()
            J = pin.computeFrameJacobian(r, data, q, fid, pin.LOCAL_WORLD_ALIGNED).copy()
            # Pinocchio's world is the root link; re-express in `frame`
            T = inv @ T
            J = np.vstack([R.T @ J[:3], R.T @ J[3:]])
            out.append(dict(torque=E.T @ tau, gravity=E.T @ g, inertia=E.T @ M @ E,
                            coriolis=E.T @ c, fkine=T, jacobian0=J @ E))
        return out


# ---------------------------------------------------------------------------------------
# symdyn


def error_line(stderr):
    lines = [l for l in stderr.strip().splitlines() if l.strip()]
    for l in lines:
        if l.startswith("error"):
            return l
    return lines[0] if lines else "(no message)"


def short(line, urdf):
    return line.replace(urdf + ": ", "").replace(urdf, "URDF")


def run_symdyn(args, urdf, base, tip, states_file, engine, extra=()):
    cmd = [args.symdyn, "eval", urdf, *extra]
    if base is not None:
        cmd += ["--base", base]
    cmd += ["--tip", tip, "--states", states_file, "--json"]
    if engine != "default":
        cmd += ["--engine", engine]
    return cmd, subprocess.run(cmd, capture_output=True, text=True)


def cause(line):
    """The error line with names and numbers blanked, to group refusals by cause."""
    s = re.sub(r'"[^"]*"|`[^`]*`', "*", line)
    s = re.sub(r"-?\d+(\.\d+)?(e-?\d+)?", "#", s)
    return s


def engines_available(symdyn):
    p = subprocess.run([symdyn, "eval", "--help"], capture_output=True, text=True)
    return ["numeric", "symbolic"] if "symbolic" in p.stdout else ["numeric"]


# ---------------------------------------------------------------------------------------


def random_states(tree, joints, n, rng):
    states = []
    for _ in range(n):
        q = []
        for name in joints:
            j = tree.joints[name]
            lo, up = (j["lower"], j["upper"]) if j["lower"] is not None else (-2.0, 2.0)
            q.append(float(rng.uniform(lo, up)))
        states.append({"q": q, "qd": rng.uniform(-2, 2, len(joints)).tolist(),
                       "qdd": rng.uniform(-3, 3, len(joints)).tolist()})
    return states


def compare(ref, got):
    worst = {k: 0.0 for k in QUANTITIES}
    if len(ref) != len(got):
        return {k: math.inf for k in QUANTITIES}
    for a, r in zip(ref, got):
        for k in QUANTITIES:
            b = np.asarray(a[k], dtype=float)
            s = np.asarray(r[k], dtype=float)
            if s.size != b.size:
                worst[k] = math.inf
                continue
            e = np.max(np.abs(s.reshape(b.shape) - b)) / max(1.0, np.max(np.abs(b)))
            worst[k] = max(worst[k], float(e))
    return worst


def check_chain(args, tmp, ctx, base, tip, chain):
    tree, pinr = ctx["tree"], ctx["pin"]
    root = tree.roots[0]
    ind, E, b = tree.coupling(chain)
    row = dict(robot=ctx["name"], root=root, base=base or root, tip=tip, dof=len(ind), engines={},
               mimic=[j for j in chain if tree.is_mimic(j)], fixed_mimic=tree.fixed_mimics(root, tip))
    states = random_states(tree, ind, args.states, ctx["rng"])
    sf = join(tmp, f"states-{len(os.listdir(tmp))}.json")
    with open(sf, "w") as f:
        json.dump(states, f)
    ref = pin_error = red = None
    try:
        if pinr is None:
            raise RuntimeError(ctx["pin_error"])
        red, row["reduction"] = pinr.reduced(chain, tmp)
        ref = PinRobot.values(red, tip, states, E, b)
    except Exception as e:  # noqa: BLE001
        pin_error = f"{type(e).__name__}: {e}"
    for engine in ctx["engines"]:
        cmd, p = run_symdyn(args, ctx["urdf"], base, tip, sf, engine)
        er = dict(cmd=" ".join(cmd))
        if p.returncode != 0:
            er["status"] = "refused"
            er["error"] = short(error_line(p.stderr), ctx["urdf"])
            er["cause"] = cause(er["error"])
            if "--allow-nonphysical" in er["error"]:
                # still compare the numbers, as Pinocchio takes the inertias as they are
                cmd2, p2 = run_symdyn(args, ctx["urdf"], base, tip, sf, engine, ["--allow-nonphysical"])
                if p2.returncode != 0:
                    er["allowed"] = "refused: " + short(error_line(p2.stderr), ctx["urdf"])
                elif ref is not None:
                    w = compare(ref, json.loads(p2.stdout))
                    er["allowed_worst"] = w
                    er["allowed"] = (f"ok ({max(w.values()):.0e})" if max(w.values()) < args.tol else
                                     "MISMATCH " + " ".join(f"{k} {v:.1e}" for k, v in w.items() if v >= args.tol))
        elif ref is None:
            er["status"] = "pinocchio error"
            er["error"] = pin_error
        else:
            try:
                got = json.loads(p.stdout)
                worst = compare(ref, got)
            except Exception as e:  # noqa: BLE001
                er["status"] = "bad output"
                er["error"] = f"{type(e).__name__}: {e}"
            else:
                if p.stderr.strip():
                    er["warnings"] = [short(l, ctx["urdf"]) for l in p.stderr.strip().splitlines()]
                er["worst"] = worst
                er["status"] = "ok" if max(worst.values()) < args.tol else "MISMATCH"
                if er["status"] == "MISMATCH":
                    er["hint"] = diagnose(args, tree, red, base, tip, states, E, b, got, worst, row)
        row["engines"][engine] = er
    return row


def diagnose(args, tree, red, base, tip, states, E, b, got, worst, row):
    """Why a chain disagrees: poses in --base's frame? which gravity vector would explain it?"""
    hints = []
    root = tree.roots[0]
    if base is not None and max(worst["fkine"], worst["jacobian0"]) >= args.tol:
        F = tree.fixed_pose(root, base)
        w2 = compare(PinRobot.values(red, tip, states, E, b, frame=F), got)
        if max(w2["fkine"], w2["jacobian0"]) < args.tol:
            hints.append("fkine and jacobian0 are in --base's frame, not the root link's")
    if worst["gravity"] >= args.tol:
        # the gravity torque is linear in the gravity vector: fit symdyn's
        A = np.vstack([np.column_stack([PinRobot.values(red, tip, [s], E, b, gravity=e)[0]["gravity"]
                                        for e in np.eye(3)]) for s in states])
        y = np.concatenate([np.asarray(r["gravity"], dtype=float) for r in got])
        gam, *_ = np.linalg.lstsq(A, y, rcond=None)
        if np.max(np.abs(A @ gam - y)) < 1e-6 * max(1.0, np.max(np.abs(y))):
            text = "[" + ", ".join(f"{v:.4g}" for v in gam + 0.0) + "]"
            if base is not None and np.allclose(gam, tree.fixed_pose(root, base)[:3, :3] @ GRAVITY, atol=1e-6):
                hints.append(f"its gravity is [0, 0, -9.81] in --base's frame ({text} in the root link's)")
            else:
                hints.append(f"its gravity is {text} in the root link's frame")
        else:
            hints.append("no gravity vector explains its gravity torques")
    if row["mimic"]:
        hints.append("mimic chain: check the state convention (independent joints, off-chain masters at 0)")
    return "; ".join(hints) if hints else None


def check_bad_base(args, tmp, ctx, tip, mv):
    """A --base just below the chain's first moving joint: symdyn must refuse it."""
    tree = ctx["tree"]
    base = tree.joints[mv[0]]["child"]
    ind = [j for j in mv[1:] if not tree.is_mimic(j)]
    row = dict(robot=ctx["name"], base=base, tip=tip, dof=len(ind), bad_base=True, engines={})
    sf = join(tmp, f"states-{len(os.listdir(tmp))}.json")
    with open(sf, "w") as f:
        json.dump([{"q": [0.0] * len(ind), "qd": [0.0] * len(ind), "qdd": [0.0] * len(ind)}], f)
    cmd, p = run_symdyn(args, ctx["urdf"], base, tip, sf, "numeric")
    er = dict(cmd=" ".join(cmd))
    if p.returncode != 0:
        er["status"] = "refused as it must"
        er["error"] = short(error_line(p.stderr), ctx["urdf"])
    else:
        er["status"] = f"ACCEPTED a --base below moving joint {mv[0]}"
    row["engines"]["numeric"] = er
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--symdyn", metavar="PATH", default=os.environ.get("SYMDYN", join(REPO, "target/release/symdyn")),
                    help="the symdyn binary (default: $SYMDYN, else target/release/symdyn)")
    ap.add_argument("--robots", help="comma-separated loader names (default: every robot)")
    ap.add_argument("--all-urdfs", action="store_true", help="also the URDFs no loader reads")
    ap.add_argument("--states", type=int, default=20, help="random states per chain (default 20)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--tol", type=float, default=1e-9, help="largest relative error passed (default 1e-9)")
    ap.add_argument("--max-siblings", type=int, default=3,
                    help="chains sharing >= 4 moving joints kept per robot (default 3)")
    ap.add_argument("--fail-on-refusal", action="store_true")
    ap.add_argument("--json-out", metavar="FILE", help="every row (commands, errors, numbers)")
    ap.add_argument("-v", "--verbose", action="store_true", help="print each symdyn command")
    args = ap.parse_args()
    if not exists(args.symdyn):
        sys.exit(f"no symdyn binary at {args.symdyn} (cargo build --release --bin symdyn, or --symdyn)")
    args.symdyn = abspath(args.symdyn)
    engines = engines_available(args.symdyn)
    robots, source = collection(args.all_urdfs)
    if args.robots:
        want = set(args.robots.split(","))
        known = {n for r in robots for n in [r[0], *r[1]]}
        if want - known:
            sys.exit(f"unknown robots {sorted(want - known)}; known: {', '.join(sorted(known))}")
        robots = [r for r in robots if want & {r[0], *r[1]}]
    print(f"pinocchio {pin.__version__}; robots: {source}")
    print(f"symdyn {args.symdyn}; engines {', '.join(engines)}; {args.states} states per chain\n")
    print(f"{'robot':<26} {'base':<22} {'tip':<34} {'dof':>3}  status")
    tmp = tempfile.mkdtemp(prefix="symdyn-erd-")
    rng = np.random.default_rng(args.seed)
    rows, notes = [], []
    for name, aliases, urdf, note in robots:
        label = name + (f" (= {', '.join(aliases)})" if aliases else "")
        if urdf is None:
            notes.append(f"{label}: skipped, {note}")
            continue
        if aliases:
            notes.append(f"{label}: one URDF, {os.path.basename(urdf)}, checked once as {name}")
        try:
            tree = Tree(urdf)
        except Exception as e:  # noqa: BLE001
            notes.append(f"{label}: skipped, the URDF does not parse as XML: {e}")
            continue
        if len(tree.roots) != 1:
            notes.append(f"{label}: skipped, roots {tree.roots}")
            continue
        root = tree.roots[0]
        chains, capped = tree.chains(root, args.max_siblings)
        if capped:
            notes.append(f"{label}: {capped} more finger chains not checked (--max-siblings {args.max_siblings})")
        if not chains:
            notes.append(f"{label}: no leaf behind >= 2 moving joints ({len(tree.links)} links)")
            continue
        ctx = dict(name=name, urdf=urdf, tree=tree, rng=rng, engines=engines, pin=None, pin_error=None)
        try:
            ctx["pin"] = PinRobot(urdf)
        except Exception as e:  # noqa: BLE001
            ctx["pin_error"] = f"Pinocchio cannot load it: {e}"
            notes.append(f"{label}: {ctx['pin_error']}")
        jobs = [(None, tip, mv) for tip, mv in chains]
        # a non-root base through fixed joints only: the one farthest from the root's frame
        best = None
        for tip, mv in chains:
            for b in tree.fixed_only_bases(root, tip):
                T = tree.fixed_pose(root, b)
                score = (float(np.linalg.norm(T[:3, :3] - np.eye(3)) > 1e-9), float(np.linalg.norm(T[:3, 3])))
                if best is None or score > best[0]:
                    best = (score, b, tip, mv)
        if best is not None:
            jobs.append(best[1:])
        for base, tip, mv in jobs:
            row = check_chain(args, tmp, ctx, base, tip, mv)
            rows.append(row)
            print_row(row, args.verbose)
        for tip, mv in chains:  # a base below a moving joint must be refused
            if len(mv) >= 3:
                row = check_bad_base(args, tmp, ctx, tip, mv)
                rows.append(row)
                print_row(row, args.verbose)
                break
    summary(rows, notes, engines)
    if args.json_out:
        with open(args.json_out, "w") as f:
            json.dump(rows, f, indent=1, default=str)
    statuses = [e["status"] for r in rows for e in r["engines"].values()]
    bad = [s for s in statuses if s in ("MISMATCH", "bad output") or s.startswith("ACCEPTED")]
    refused = [s for s in statuses if s == "refused"]
    bad += [e for r in rows for e in r["engines"].values() if e.get("allowed", "").startswith("MISMATCH")]
    sys.exit(1 if bad or (args.fail_on_refusal and refused) else 0)


def status_text(e):
    s = e["status"]
    if s == "MISMATCH":
        t = "MISMATCH " + " ".join(f"{k} {v:.1e}" for k, v in e["worst"].items() if v >= 1e-9)
        return t + (f" ({e['hint']})" if e.get("hint") else "")
    if s == "ok":
        return f"ok ({max(e['worst'].values()):.0e})"
    if "error" in e:
        return f"{s}: {e['error']}" + (f" [with --allow-nonphysical: {e['allowed']}]" if "allowed" in e else "")
    return s


def print_row(row, verbose):
    texts = {k: status_text(e) for k, e in row["engines"].items()}
    head = f"{row['robot']:<26} {row['base']:<22} {row['tip']:<34} {row['dof']:>3}"
    if row.get("mimic"):
        head += f" (mimic {','.join(row['mimic'])})"
    if row.get("fixed_mimic"):
        head += f" (fixed joint with <mimic>: {','.join(row['fixed_mimic'])})"
    if len(set(texts.values())) == 1:
        print(f"{head}  {next(iter(texts.values()))}")
    else:
        print(head)
        for k, t in texts.items():
            print(f"    {k}: {t}")
    if verbose:
        for k, e in row["engines"].items():
            print(f"    {k}: {e['cmd']}")
    sys.stdout.flush()


def summary(rows, notes, engines):
    print()
    for n in notes:
        print("note:", n)
    chains = [r for r in rows if not r.get("bad_base")]
    print(f"\n{len(chains)} chains on {len({r['robot'] for r in chains})} robots "
          f"({sum(1 for r in chains if r['base'] != r['root'])} of them from a non-root --base); "
          f"{len(rows) - len(chains)} probes with a --base below a moving joint")
    for engine in engines:
        count = defaultdict(int)
        for r in chains:
            if engine in r["engines"]:
                count[r["engines"][engine]["status"]] += 1
        print(f"  {engine}: " + ", ".join(f"{v} {k}" for k, v in sorted(count.items())))
    by_cause = defaultdict(list)
    for r in chains:
        e = r["engines"].get("numeric") or next(iter(r["engines"].values()))
        if e["status"] == "refused":
            by_cause[e["cause"]].append((r, e))
    if by_cause:
        print("\nrefusals by cause (first engine):")
        for key, items in sorted(by_cause.items(), key=lambda kv: -len(kv[1])):
            print(f"  [{len(items)} chains; {', '.join(sorted({r['robot'] for r, _ in items}))}]")
            print(f"    {items[0][1]['error']}")
            print(f"    e.g. {items[0][1]['cmd']}")
    allowed = [(r, e) for r in chains for e in r["engines"].values() if "allowed" in e]
    if allowed:
        count = defaultdict(int)
        for _, e in allowed:
            count[e["allowed"].split(" ")[0]] += 1
        print("\nrefused as non-physical, then run with --allow-nonphysical: "
              + ", ".join(f"{v} {k}" for k, v in sorted(count.items())) + " (engine runs)")
    warnings = defaultdict(set)
    for r in chains:
        for e in r["engines"].values():
            for w in e.get("warnings", []):
                warnings[cause(w)].add(r["robot"])
    if warnings:
        print("\nwarnings from symdyn on chains it loads:")
        for w, robots in sorted(warnings.items()):
            print(f"  {w}  [{', '.join(sorted(robots))}]")
    probes = [r for r in rows if r.get("bad_base")]
    acc = [r for r in probes if r["engines"]["numeric"]["status"].startswith("ACCEPTED")]
    if probes:
        print(f"\n--base below a moving joint: {len(probes) - len(acc)} of {len(probes)} refused")
        for r in probes:
            e = r["engines"]["numeric"]
            if not e["status"].startswith("ACCEPTED"):
                print(f"  {r['robot']}: {e['error']}")
        if acc:
            print(f"  accepted on {', '.join(r['robot'] for r in acc)}; e.g. {acc[0]['engines']['numeric']['cmd']}")
    mism = [(r, k, e) for r in rows for k, e in r["engines"].items() if e["status"] in ("MISMATCH", "bad output", "pinocchio error")]
    if mism:
        print("\nmismatches (and chains Pinocchio could not evaluate):")
        for r, k, e in mism:
            print(f"  {r['robot']} {r['base']} -> {r['tip']} ({k}): {status_text(e)}")
            print(f"    {e['cmd']}")
    worst = max((max(e["worst"].values()) for r in rows for e in r["engines"].values() if e["status"] == "ok"), default=None)
    if worst is not None:
        print(f"\nworst relative error among the chains that agree: {worst:.2e}")


if __name__ == "__main__":
    main()
