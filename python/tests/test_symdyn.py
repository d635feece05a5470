"""The `symdyn` Python package: `symdyn.build` writes a URDF's crate (and its Python package);
`symdyn.load` evaluates the same model through the interpreted engine, one state and batched,
against the reference data the build wrote (symdyn's numeric engine, an independent
recursion); bad input raises ValueError. Run: python python/tests/test_symdyn.py"""
import os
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
    report()


if __name__ == "__main__":
    main()
