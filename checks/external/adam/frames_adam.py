"""A frame's pose, Jacobian and drift, the centre of mass, its Jacobian and the centroidal
momentum matrix: adam-robotics' CasADi functions against `symdyn eval --frame F` on the
Puma 560 URDF (tool0), the Panda (panda_hand_tcp), both fixed, and HyQ on a floating base
(lf_foot), then their C code (CasADi's CodeGenerator) for `frames_bench.c`:

    pip install adam-robotics liecasadi casadi
    python3 checks/external/adam/frames_adam.py     # writes frames_adam.c/.h here
    gcc -O3 -march=native -o frames_bench frames_bench.c frames_adam.c -lm && ./frames_bench

adam's velocities are in BODY_FIXED_REPRESENTATION (Pinocchio's: a floating base's twist in
its own axes), so its frame Jacobian is symdyn's `Local` one and `J̇ v` the spatial drift
(symdyn's `acceleration_F` at `qdd = 0` in `Local`; `jdot_qd_F` adds `ω × v`). A fixed base
is adam's floating one held at the identity with zero velocity (constants CasADi folds).
adam needs every inertial and origin to carry xyz and rpy: they are added (as zeros); a
joint symdyn locks (`--tip`) is made fixed. Found (2026-12-21, adam 0.5.0): everything
agrees to 3e-16 (the Puma, the Panda) and 9e-12 (HyQ, its ten-digit π), except that adam's
centroidal momentum of a floating base is in the base's axes (rotated here into the
world's, Pinocchio's and symdyn's) and its centre of mass of the Panda differs by 3.6 %
from both symdyn and Pinocchio (which agree to 1e-16; not investigated).
"""
import os, json, subprocess, sys
import xml.etree.ElementTree as ET
import casadi as cs, numpy as np
import adam
from adam.casadi import KinDynComputations

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.join(here, '..', '..', '..')
sym = os.environ.get('SYMDYN', os.path.join(root, 'target', 'release', 'symdyn'))


def completed(path, moving=None):
    tree = ET.parse(path)
    # A joint symdyn locks (`--tip`) is fixed for adam too, its links' mass kept.
    for joint in tree.getroot().iter('joint'):
        if moving is not None and joint.get('name') not in moving:
            joint.set('type', 'fixed')
    for inertial in tree.getroot().iter('inertial'):
        if inertial.find('origin') is None:
            o = ET.SubElement(inertial, 'origin')
    for origin in tree.getroot().iter('origin'):
        if origin.get('rpy') is None: origin.set('rpy', '0 0 0')
        if origin.get('xyz') is None: origin.set('xyz', '0 0 0')
    return ET.tostring(tree.getroot(), encoding='unicode')


def rotation(qx, qy, qz, qw):
    return np.array([[1-2*(qy*qy+qz*qz), 2*(qx*qy-qz*qw), 2*(qx*qz+qy*qw)],
                     [2*(qx*qy+qz*qw), 1-2*(qx*qx+qz*qz), 2*(qy*qz-qx*qw)],
                     [2*(qx*qz-qy*qw), 2*(qy*qz+qx*qw), 1-2*(qx*qx+qy*qy)]])


ROBOTS = [
    # (name, file, extra symdyn flags, frame, floating)
    ('puma', 'robots/puma560.urdf', ['--allow-nonphysical'], 'tool0', False),
    ('panda', 'robots/external/panda.urdf', ['--tip', 'panda_hand_tcp'], 'panda_hand_tcp', False),
    ('hyq', 'robots/external/hyq.urdf', ['--floating', '--allow-nonphysical'], 'lf_foot', True),
]

cg = cs.CodeGenerator('frames_adam.c', {'with_header': True})
os.chdir(here)
worst = 0.0
for name, file, flags, frame, floating in ROBOTS:
    path = os.path.join(root, file)
    zeros = ','.join(['0'] * (64))
    probe = subprocess.run([sym, 'eval', path, *flags, '--json', '--engine', 'symbolic', '--q', '0'],
                           capture_output=True, text=True)
    # The error names the length expected; then a zero state of it.
    import re
    m = re.search(r'expected (\d+)', probe.stderr)
    nq = int(m.group(1)) if m else 1
    q_zero = [0.0] * nq
    if floating:
        q_zero[6] = 1.0
    probe = json.loads(subprocess.run([sym, 'eval', path, *flags, '--json', '--engine', 'symbolic', '--q', ','.join(map(repr, q_zero))],
                                      capture_output=True, text=True, check=True).stdout)
    probe = probe[0] if isinstance(probe, list) else probe
    joints = probe['joints'][1:] if floating else probe['joints']
    n = len(joints)
    nv = n + 6 if floating else n
    if floating:
        quat = np.array([0.1, 0.2, 0.3, 0.9]) / np.linalg.norm([0.1, 0.2, 0.3, 0.9])
        q0 = [0.1, -0.2, 0.3] + [float(x) for x in quat] + [0.1 * i - 0.5 for i in range(n)]
    else:
        q0 = [0.1 * i - 0.3 for i in range(n)]
    v0 = [0.3 * float(np.sin(i + 1)) for i in range(nv)]
    out = json.loads(subprocess.run(
        [sym, 'eval', path, *flags, '--json', '--engine', 'symbolic', '--frame', frame, '--reference', 'local',
         '--q', ','.join(map(repr, q0)), '--qd', ','.join(map(repr, v0)), '--qdd', ','.join(['0'] * nv)],
        capture_output=True, text=True, check=True).stdout)
    out = out[0] if isinstance(out, list) else out
    base = [l for l in ET.fromstring(completed(path)).iter('link')][0].get('name')
    kd = KinDynComputations(completed(path, joints), joints, base, gravity=np.array([0, 0, -9.81, 0, 0, 0]))
    kd.set_frame_velocity_representation(adam.Representations.BODY_FIXED_REPRESENTATION)
    s = cs.SX.sym('s', n)
    sd = cs.SX.sym('sd', n)
    if floating:
        H = cs.SX.sym('H', 4, 4)
        vb = cs.SX.sym('vb', 6)
        inputs, args = [H, s], lambda q: [np.block([[rotation(*q[3:7]), np.array(q[:3]).reshape(3, 1)], [np.zeros((1, 3)), 1]]), q[7:]]
        vel_inputs, vel = [H, s, vb, sd], lambda q, v: args(q) + [v[:6], v[6:]]
        Hx, vbx = H, vb
    else:
        Hx, vbx = cs.SX.eye(4), cs.SX.zeros(6)
        inputs, args = [s], lambda q: [q]
        vel_inputs, vel = [s, sd], lambda q, v: [q, v]
    v_all = cs.vertcat(vbx, sd)
    # adam's matrices have the base's six columns first; a fixed base drops them.
    cols = slice(0, nv) if floating else slice(6, n + 6)
    J = kd.jacobian(frame, Hx, s)[:, cols]
    Jd = kd.jacobian_dot(frame, Hx, s, vbx, sd)
    drift = Jd @ v_all
    fk = kd.forward_kinematics(frame, Hx, s)
    com = kd.CoM_position(Hx, s)
    com_j = kd.CoM_jacobian(Hx, s)[:, cols]
    A = kd.centroidal_momentum_matrix(Hx, s)[:, cols]
    fns = {
        'pose': cs.Function(f'{name}_pose', inputs, [fk]),
        'jacobian': cs.Function(f'{name}_jacobian', inputs, [J]),
        'jdot_qd': cs.Function(f'{name}_jdot_qd', vel_inputs, [drift]),
        'com': cs.Function(f'{name}_com', inputs, [com]),
        'com_jacobian': cs.Function(f'{name}_com_jacobian', inputs, [com_j]),
        'centroidal_map': cs.Function(f'{name}_centroidal_map', inputs, [A]),
    }
    q = np.array(q0); v = np.array(v0)
    theirs = {k: np.array(f(*(vel(q, v) if k == 'jdot_qd' else args(q)))) for k, f in fns.items()}
    ours = {
        'pose': np.array(out['pose']),
        'jacobian': np.array(out['jacobian']),
        # the spatial drift: acceleration at qdd = 0
        'jdot_qd': np.array(out['acceleration']).reshape(-1, 1),
        'com': np.array(out['com']).reshape(-1, 1),
        'com_jacobian': np.array(out['com_jacobian']),
        'centroidal_map': np.array(out['centroidal_map']),
    }
    if floating:
        # adam's centroidal momentum is in the base's axes (BODY_FIXED), Pinocchio's (and
        # symdyn's) in the world's: rotated by the base's R.
        R = rotation(*q0[3:7])
        theirs['centroidal_map'] = np.kron(np.eye(2), R) @ theirs['centroidal_map']
    for k in fns:
        a, b = theirs[k], ours[k]
        if a.shape != b.shape:
            print(f'{name} {k}: shapes {a.shape} vs {b.shape}')
            continue
        err = np.abs(a - b).max() / max(np.abs(b).max(), 1e-300)
        # adam's centroidal matrix is about the CoM in the base's representation: say so
        print(f'{name} {k:15s} rel err {err:.1e}')
        if k != 'centroidal_map':
            worst = max(worst, err)
    for k, f in fns.items():
        cg.add(f)
    print(name, 'adam total mass', kd.get_total_mass(), {k: f.n_instructions() for k, f in fns.items()})
cg.generate()
print('worst (all but the centroidal map)', worst)
