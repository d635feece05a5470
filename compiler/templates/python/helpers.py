import math
import os
import re
import sys

import numpy as np

REFERENCES = ("local", "world", "local_world_aligned")
FAILURES = []
CHECKS = [0]


def reference_data(path=None):
    """The constants of tests/reference/data.rs (beside this script's folder, or `path`) as
    float64 arrays, by name."""
    here = os.path.dirname(os.path.abspath(__file__))
    path = path or os.path.join(here, "..", "reference", "data.rs")
    with open(path, encoding="utf-8") as f:
        text = re.sub(r"//[^\n]*", "", f.read())
    out = {}
    for name, body in re.findall(r"pub const (\w+):[^=]*=(.*?);", text, re.S):
        body = body.replace("f64::NAN", "nan").replace("f64::INFINITY", "inf")
        value = eval(body, {"__builtins__": {}, "nan": math.nan, "inf": math.inf})
        out[name] = np.asarray(value, dtype=np.float64)
    return out


def fail(message):
    FAILURES.append(message)
    if len(FAILURES) <= 20:
        print(message, file=sys.stderr)


def parts(x):
    return list(x) if isinstance(x, tuple) else [x]


def close(name, k, got, want, tol):
    CHECKS[0] += 1
    got, want = parts(got), parts(want)
    if len(got) != len(want):
        fail(f"{name}, state {k}: {len(got)} results, expected {len(want)}")
        return
    for g, w in zip(got, want):
        g, w = np.asarray(g, dtype=np.float64), np.asarray(w, dtype=np.float64)
        if g.shape != w.shape:
            fail(f"{name}, state {k}: shape {g.shape}, expected {w.shape}")
        elif not np.all(np.abs(g - w) <= tol * np.maximum(np.abs(w), 1.0)):
            fail(f"{name}, state {k}: {g.ravel()} vs {w.ravel()}")


def check_reference(name, call, want, n, tol):
    """One state at a time against the reference's values."""
    for k in range(n):
        close(name, k, call(k), want(k), tol)


def same_bits(a, b):
    return np.asarray(a, dtype=np.float64).tobytes() == np.asarray(b, dtype=np.float64).tobytes()


def filler(n, shape):
    size = int(np.prod(shape, dtype=np.int64))
    return np.linspace(-0.9, 1.1, n * size).reshape((n,) + tuple(shape))


def check_batch(name, f, args):
    """A batch is its states one by one, bit for bit (also from Fortran-ordered arrays)."""
    CHECKS[0] += 1
    batch = f(*args)
    n = next(a.shape[0] for a in args if isinstance(a, np.ndarray))
    for k in range(n):
        one = f(*[a[k] if isinstance(a, np.ndarray) else a for a in args])
        for b, o in zip(parts(batch), parts(one)):
            if not same_bits(b[k], o):
                fail(f"{name}: batch state {k} differs from the state alone")
                return
    strided = f(*[np.asfortranarray(a) if isinstance(a, np.ndarray) else a for a in args])
    if not all(same_bits(a, b) for a, b in zip(parts(strided), parts(batch))):
        fail(f"{name}: a Fortran-ordered batch differs")


def raises(what, call, words):
    CHECKS[0] += 1
    try:
        call()
    except ValueError as e:
        if not all(w in str(e) for w in words):
            fail(f"{what}: the message {str(e)!r} does not say {words}")
        return
    except Exception as e:  # noqa: BLE001 - any other exception is the failure
        fail(f"{what}: raised {type(e).__name__}: {e}, expected ValueError")
        return
    fail(f"{what}: no ValueError")


def check_errors(m):
    nq, dof = m.NQ, m.DOF
    raises("a wrong length", lambda: m.gravity(np.zeros(nq + 1)), ["q", f"({nq},)"])
    raises("a wrong dtype", lambda: m.gravity(np.zeros(nq, dtype=np.float32)), ["q", "float64"])
    raises("a list", lambda: m.gravity([0.0] * nq), ["q", "list"])
    raises("a batch beside one state", lambda: m.coriolis(np.zeros((3, nq)), np.zeros(dof)), ["qd", "batch"])
    raises("two batch sizes", lambda: m.coriolis(np.zeros((3, nq)), np.zeros((4, dof))), ["qd", "4", "3"])
    raises("a matrix for a vector", lambda: m.gravity(np.zeros((2, 3, nq))), ["q", "shape"])
    frames = [f for f in dir(m) if f.startswith("jacobian_")]
    if frames:
        jacobian, q0 = getattr(m, frames[0]), m.neutral()
        raises("an unknown reference", lambda: jacobian(q0, "body"), ["reference", "local"])
        close("the default reference", 0, jacobian(q0), jacobian(q0, "local_world_aligned"), 0)
    empty = m.gravity(np.zeros((0, nq)))
    if empty.shape != (0, dof):
        fail(f"an empty batch gives shape {empty.shape}")
    if not (isinstance(m.DOF, int) and m.NV == m.DOF and "Arguments" in (m.torque.__doc__ or "")):
        fail("the constants or the docstrings are missing")


def report():
    if FAILURES:
        print(f"{len(FAILURES)} of {CHECKS[0]} checks failed", file=sys.stderr)
        sys.exit(1)
    print(f"{CHECKS[0]} checks passed")
