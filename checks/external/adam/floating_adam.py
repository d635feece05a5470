"""HyQ on a floating base: adam-robotics' CasADi functions (mass matrix, bias force, gravity,
ABA) against `symdyn eval --floating` at one state, then their C code (CasADi's
CodeGenerator) for `bench.c`:

    pip install adam-robotics liecasadi casadi
    python3 checks/external/adam/floating_adam.py   # writes hyq_adam.c/.h here
    gcc -O3 -march=native -o bench bench.c hyq_adam.c -lm && ./bench

adam needs every inertial and origin to carry xyz and rpy: they are added (as zeros).
"""
import os
import casadi as cs, numpy as np, json, subprocess, sys
import adam
from adam.casadi import KinDynComputations
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..')
sym = os.environ.get('SYMDYN', os.path.join(root, 'target', 'release', 'symdyn'))
os.chdir(os.path.dirname(os.path.abspath(__file__)))
import xml.etree.ElementTree as ET
tree = ET.parse(os.path.join(root, 'robots', 'external', 'hyq.urdf'))
for inertial in tree.getroot().iter('inertial'):
    if inertial.find('origin') is None:
        o = ET.SubElement(inertial, 'origin'); o.set('xyz', '0 0 0'); o.set('rpy', '0 0 0')
    o = inertial.find('origin')
    if o.get('rpy') is None: o.set('rpy', '0 0 0')
    if o.get('xyz') is None: o.set('xyz', '0 0 0')
for origin in tree.getroot().iter('origin'):
    if origin.get('rpy') is None: origin.set('rpy', '0 0 0')
    if origin.get('xyz') is None: origin.set('xyz', '0 0 0')
urdf = ET.tostring(tree.getroot(), encoding='unicode')
# symdyn's joint order (depth-first, siblings in file order), from eval --json's "joints"
q0 = [0.1, -0.2, 0.3] + [float(t) for t in np.array([0.1, 0.2, 0.3, 0.9]) / np.linalg.norm([0.1, 0.2, 0.3, 0.9])] + [0.1*i - 0.5 for i in range(12)]
v0 = [0.3*float(np.sin(i)) for i in range(18)]
out = json.loads(subprocess.run([sym, 'eval', os.path.join(root, 'robots', 'external', 'hyq.urdf'), '--floating', '--allow-nonphysical', '--json', '--engine', 'symbolic',
    '--q', ','.join(map(repr, q0)), '--qd', ','.join(map(repr, v0)), '--qdd', ','.join(['0']*18)], capture_output=True, text=True, check=True).stdout)
out = out[0] if isinstance(out, list) else out
joints = out['joints'][1:]
kd = KinDynComputations(urdf, joints, 'base_link', gravity=np.array([0, 0, -9.81, 0, 0, 0]))
kd.set_frame_velocity_representation(adam.Representations.BODY_FIXED_REPRESENTATION)
x, y, z, qx, qy, qz, qw = q0[:7]
R = np.array([[1-2*(qy*qy+qz*qz), 2*(qx*qy-qz*qw), 2*(qx*qz+qy*qw)],
              [2*(qx*qy+qz*qw), 1-2*(qx*qx+qz*qz), 2*(qy*qz-qx*qw)],
              [2*(qx*qz-qy*qw), 2*(qy*qz+qx*qw), 1-2*(qx*qx+qy*qy)]])
H = np.eye(4); H[:3,:3] = R; H[:3,3] = [x, y, z]
s = np.array(q0[7:]); vb = np.array(v0[:6]); sd = np.array(v0[6:])
M = np.array(kd.mass_matrix_fun()(H, s))
h = np.array(kd.bias_force_fun()(H, s, vb, sd)).ravel()
g = np.array(kd.gravity_term_fun()(H, s)).ravel()
Mo = np.array(out['inertia']); ho = np.array(out['torque']); go = np.array(out['gravity'])
print('mass matrix rel err', np.abs(M - Mo).max() / np.abs(Mo).max())
print('bias rel err', np.abs(h - ho).max() / np.abs(ho).max())
print('gravity rel err', np.abs(g - go).max() / np.abs(go).max())
fs = {'mass_matrix': kd.mass_matrix_fun(), 'bias_force': kd.bias_force_fun(), 'gravity_term': kd.gravity_term_fun()}
try:
    fs['aba'] = kd.aba_fun()
except Exception as e:
    print('aba_fun:', e)
for name, f in fs.items():
    print(name, f, f.n_instructions() if hasattr(f, 'n_instructions') else '')
    f = f.expand() if f.is_a('MXFunction') else f
    fs[name] = f
    print(' expanded instructions', f.n_instructions())
cg = cs.CodeGenerator('hyq_adam.c', {'with_header': True})
for name, f in fs.items():
    cg.add(f)
cg.generate()
print([f.name() for f in fs.values()], [ (f.n_in(), [f.size_in(i) for i in range(f.n_in())]) for f in fs.values()])
