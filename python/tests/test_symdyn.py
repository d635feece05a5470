"""The `symdyn` Python package: `symdyn.build` writes a URDF's crate (and its Python package);
`symdyn.load` evaluates the same model through the interpreted engine, one state and batched,
against the reference data the build wrote (symdyn's numeric engine, an independent
recursion); bad input raises ValueError. Run: python python/tests/test_symdyn.py"""
import os
import re
import sys
import tempfile

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "compiler", "templates", "python"))
import helpers  # noqa: E402  (the generated packages' test helpers)
from helpers import check_batch, check_reference, raises, report  # noqa: E402

import symdyn  # noqa: E402


def robot(path, **selection):
    out = os.path.join(tempfile.mkdtemp(prefix="symdyn-py-"), "crate")
    files = symdyn.build(path, out, python=True, **selection)
    for f in ("Cargo.toml", "src/lib.rs", "pyproject.toml", "tests/reference/data.rs"):
        if f not in files:
            helpers.fail(f"symdyn.build wrote no {f}: {files}")
    d = helpers.reference_data(os.path.join(out, "tests", "reference", "data.rs"))
    m = symdyn.load(path, **selection)
    n = len(d["Q"])
    s = lambda k: (d["Q"][k], d["QD"][k], d["QDD"][k])  # noqa: E731
    check_reference("torque", lambda k: m.torque(*s(k)), lambda k: d["TORQUE"][k], n, 1e-9)
    check_reference("gravity", lambda k: m.gravity(d["Q"][k]), lambda k: d["GRAVITY"][k], n, 1e-9)
    check_reference("coriolis", lambda k: m.coriolis(d["Q"][k], d["QD"][k]), lambda k: d["CORIOLIS"][k], n, 1e-9)
    check_reference("inertia", lambda k: m.inertia(d["Q"][k]), lambda k: d["INERTIA"][k], n, 1e-9)
    check_reference("jacobian0", lambda k: m.jacobian0(d["Q"][k]), lambda k: d["JACOBIAN0"][k], n, 1e-9)
    check_reference("fkine", lambda k: m.fkine(d["Q"][k]), lambda k: d["FKINE"][k], n, 1e-9)
    check_reference("com", lambda k: m.com(d["Q"][k]), lambda k: d["COM"][k], n, 1e-9)
    check_reference("kinetic_energy", lambda k: m.kinetic_energy(d["Q"][k], d["QD"][k]), lambda k: d["KINETIC_ENERGY"][k], n, 1e-9)
    check_reference("potential_energy", lambda k: m.potential_energy(d["Q"][k]), lambda k: d["POTENTIAL_ENERGY"][k], n, 1e-9)
    check_reference("torque_derivatives", lambda k: m.torque_derivatives(*s(k)), lambda k: (d["TORQUE_DQ"][k], d["TORQUE_DQD"][k]), n, 1e-6)
    check_reference("forward_dynamics", lambda k: m.forward_dynamics(d["Q"][k], d["QD"][k], d["TORQUE"][k]), lambda k: d["QDD"][k], n, 1e-9)
    q, qd, qdd = d["Q"], d["QD"], d["QDD"]
    for name, args in [("torque", [q, qd, qdd]), ("gravity", [q]), ("inertia", [q]), ("coriolis", [q, qd]),
                       ("jacobian0", [q]), ("fkine", [q]), ("com", [q]), ("kinetic_energy", [q, qd]),
                       ("torque_derivatives", [q, qd, qdd]), ("forward_dynamics", [q, qd, qdd]),
                       ("inverse_inertia", [q])]:
        check_batch(name, getattr(m, name), args)
    check_reference("centroidal_map", lambda k: m.centroidal_map(d["Q"][k]), lambda k: d["CENTROIDAL_MAP"][k], n, 1e-9)
    check_reference("centroidal_bias", lambda k: m.centroidal_bias(d["Q"][k], d["QD"][k]), lambda k: d["CENTROIDAL_BIAS"][k], n, 1e-9)
    # Each tip frame (the build's default and load's) against the data, in the three references.
    if not m.FRAMES:
        helpers.fail(f"{m!r}: no FRAMES")
    for f in m.FRAMES:
        key = re.sub(r"[^a-z0-9]", "_", f.lower()).upper()
        key = "F_" + key if key[0].isdigit() else key
        check_reference(f"frame_pose {f}", lambda k: m.frame_pose(f, d["Q"][k]), lambda k: d["POSE_" + key][k], n, 1e-9)
        for r, ref in enumerate(["local", "world", "local_world_aligned"]):
            def motion(i):
                return lambda k: d["MOTION_" + key][k][r][i]
            check_reference(f"frame_jacobian {f} {ref}", lambda k: m.frame_jacobian(f, d["Q"][k], ref), lambda k: d["JACOBIAN_" + key][k][r], n, 1e-9)
            check_reference(f"frame_velocity {f} {ref}", lambda k: m.frame_velocity(f, d["Q"][k], d["QD"][k], ref), motion(0), n, 1e-9)
            check_reference(f"frame_acceleration {f} {ref}", lambda k: m.frame_acceleration(f, *s(k), ref), motion(1), n, 1e-9)
            check_reference(f"frame_classical_acceleration {f} {ref}", lambda k: m.frame_classical_acceleration(f, *s(k), ref), motion(2), n, 1e-9)
            check_reference(f"frame_jdot_qd {f} {ref}", lambda k: m.frame_jdot_qd(f, d["Q"][k], d["QD"][k], ref), motion(3), n, 1e-9)
        # The task-space inertia against the data (NaN where the reference found the task
        # singular), and against its definition through frame_jacobian and inverse_inertia.
        for r, ref in enumerate(["local", "world", "local_world_aligned"]):
            for label, linear, dim in [("TASK_", False, 6), ("LINEAR_TASK_", True, 3)]:
                if label + key not in d:
                    continue
                for k in range(n):
                    lam, bar = m.frame_operational_inertia(f, d["Q"][k], ref, linear)
                    got = np.concatenate([lam.ravel(), bar.ravel()])
                    want = np.asarray(d[label + key][k][r])
                    name = f"frame_operational_inertia {f} {ref} linear={linear}"
                    if np.isnan(want[0]):
                        if not np.isnan(got).all():
                            helpers.fail(f"{name}: state {k}: finite where the reference is singular")
                        continue
                    helpers.close(name, k, got, want, 1e-9)
                    j = m.frame_jacobian(f, d["Q"][k], ref)[:dim]
                    minv = m.inverse_inertia(d["Q"][k])
                    helpers.close(name + " (J M⁻¹ Jᵀ)", k, np.linalg.inv(lam), j @ minv @ j.T, 1e-8)
                    helpers.close(name + " (M⁻¹ Jᵀ Λ)", k, bar, minv @ j.T @ lam, 1e-8)
    check_batch("frame_operational_inertia", lambda *a: m.frame_operational_inertia(m.FRAMES[0], *a), [q])
    check_batch("frame_jacobian", lambda *a: m.frame_jacobian(0, *a), [q])
    check_batch("frame_jdot_qd", lambda *a: m.frame_jdot_qd(m.FRAMES[-1], *a, "local"), [q, qd])
    check_batch("centroidal_map", m.centroidal_map, [q])
    if not m.FLOATING:
        # The centre of mass's Jacobian against central differences of com.
        h = 1e-6
        for k in range(n):
            fd = np.stack([(m.com(q[k] + h * e) - m.com(q[k] - h * e)) / (2 * h) for e in np.eye(m.NQ)], axis=1)
            helpers.close("com_jacobian (differences)", k, m.com_jacobian(q[k]), fd, 1e-6)
    raises("an unknown frame", lambda: m.frame_pose("no_such_frame", q[0]), ["no_such_frame", m.FRAMES[0]])
    raises("a frame index past FRAMES", lambda: m.frame_pose(len(m.FRAMES), q[0]), [f"{len(m.FRAMES)} FRAMES"])
    raises("an unknown reference", lambda: m.frame_jacobian(0, q[0], "global"), ["reference", "global"])
    raises("a wrong length", lambda: m.gravity(np.zeros(m.NQ + 1)), ["q", f"({m.NQ},)"])
    raises("a list", lambda: m.torque([0.0] * m.NQ, np.zeros(m.DOF), np.zeros(m.DOF)), ["q", "list"])
    raises("mixed batches", lambda: m.coriolis(q, qd[0]), ["qd", "batch"])
    if m.DOF != len(d["QD"][0]) or len(m.JOINT_NAMES) == 0:
        helpers.fail(f"{m!r}: DOF or JOINT_NAMES wrong")
    return m


def main():
    robot(os.path.join(ROOT, "robots", "puma560.urdf"), allow_nonphysical=True)
    robot(os.path.join(ROOT, "robots", "puma560.yaml"))
    robot(os.path.join(ROOT, "robots", "external", "hyq.urdf"), floating=True, allow_nonphysical=True)
    bad = os.path.join(tempfile.mkdtemp(), "bad.yaml")
    with open(bad, "w") as f:
        f.write("name: bad\njoints:\n  - {a: 1, alpha: 0, d: 0, theta: 0, sigma: 7}\n")
    raises("a bad model file", lambda: symdyn.load(bad), ["bad.yaml"])
    raises("a missing file", lambda: symdyn.load(os.path.join(ROOT, "no-such.urdf")), ["no-such.urdf"])
    # frames='all' gives every frame, in the model's order; a name it lacks is an error.
    puma = os.path.join(ROOT, "robots", "puma560.yaml")
    every = symdyn.load(puma, frames="all")
    if every.FRAMES[0] != "base" or every.FRAMES[-1] != "tool" or len(every.FRAMES) != 8:
        helpers.fail(f"frames='all': {every.FRAMES}")
    named = symdyn.load(puma, frames=["elbow"])
    if named.FRAMES != ["elbow"]:
        helpers.fail(f"frames=['elbow']: {named.FRAMES}")
    helpers.close("elbow alone and among all", 0, named.frame_pose("elbow", np.full(6, 0.3)),
                  every.frame_pose("elbow", np.full(6, 0.3)), 1e-15)
    raises("a frame the model lacks", lambda: symdyn.load(puma, frames="no_such_frame"), ["no_such_frame", "tool"])
    # A kinematics-only model (the Puma URDF without its inertials): what needs M⁻¹ is an
    # error, the rest works.
    kinematic = os.path.join(tempfile.mkdtemp(), "kinematic.urdf")
    with open(os.path.join(ROOT, "robots", "puma560.urdf")) as f:
        text = re.sub(r"<inertial>.*?</inertial>", "", f.read(), flags=re.S)
    with open(kinematic, "w") as f:
        f.write(text)
    k = symdyn.load(kinematic)
    z = np.zeros(6)
    for name, call in [("forward_dynamics", lambda: k.forward_dynamics(z, z, z)), ("inverse_inertia", lambda: k.inverse_inertia(z)),
                       ("frame_operational_inertia", lambda: k.frame_operational_inertia(0, z))]:
        raises(f"{name} of a kinematics-only model", call, ["M⁻¹", "kinematics-only"])
    helpers.close("a kinematics-only model's gravity", 0, k.gravity(z), z, 0.0)
    helpers.close("a kinematics-only model's pose", 0, k.frame_pose(0, z), symdyn.load(os.path.join(ROOT, "robots", "puma560.urdf"), allow_nonphysical=True).frame_pose(0, z), 1e-15)
    raises("frames of the wrong type", lambda: symdyn.load(puma, frames=3), ["frames"])
    report()


if __name__ == "__main__":
    main()
