# A two-arm torso, a kinematic tree in modified DH with the Khalil–Kleinfinger fields
# (`parent`, `gamma`, `b`; as OpenSYMORO writes trees). Link numbers are 1-based, 0 is the
# base; each link's frame is reached from its parent's by
#   Rz(gamma) Tz(b) Rx(alpha) Tx(a) Rz(theta + q) Tz(d).
# Frame 0: z up. Link 1, the torso, yaws about it; its frame has x towards the right
# shoulder, y forward, z up. Both arms hang from the torso (parent 1), 0.45 m above its frame
# (b) and 0.2 m to the side (a): the right arm along the torso's x, the left along its -x
# (gamma 180 deg). Each arm is a shoulder abduction (axis forward on the right, backward
# on the left: the mirror image), a shoulder flexion and an elbow (axes vertical when the
# arm is straight out). The left arm's flexion and elbow are flipped, so that on both arms
# a positive angle swings the arm forward: the zero pose is a T-pose, the tool the left hand.
# Bodies are boxes and cylinders (inertias about the COM, in the link frame).
name: torso2
description: >-
  Two-arm torso: a torso yaw joint and two 3-joint arms (shoulder abduction, shoulder flexion,
  elbow) on it, modified DH with Khalil's tree notation; the left arm mirrors the right.
convention: modified
gravity: [0, 0, -9.81]
tool: {xyz: [0.25, 0, 0]}
links:
  - {name: torso_yaw, parent: 0, joint: revolute, d: 0.4,
     mass: 15.0, com: [0, 0, 0.25], inertia: [0.3625, 0.425, 0.1625, 0, 0, 0],
     limits: {q: ["-170 deg", "170 deg"], qd: 1.5, qdd: 6, torque: 150}}
  - {name: r_shoulder_abduct, parent: 1, joint: revolute, b: 0.45, alpha: "-90 deg", a: 0.2,
     mass: 0.8, com: [0, 0, 0], inertia: [1.0e-3, 1.0e-3, 1.2e-3, 0, 0, 0],
     limits: {q: ["-90 deg", "90 deg"], qd: 2.0, qdd: 10, torque: 60}}
  - {name: r_shoulder_flex, parent: 2, joint: revolute, alpha: "90 deg",
     mass: 2.0, com: [0.15, 0, 0], inertia: [1.6e-3, 15.8e-3, 15.8e-3, 0, 0, 0],
     limits: {q: ["-45 deg", "135 deg"], qd: 2.0, qdd: 10, torque: 60}}
  - {name: r_elbow, parent: 3, joint: revolute, a: 0.3,
     mass: 1.2, com: [0.12, 0, 0], inertia: [0.735e-3, 6.6175e-3, 6.6175e-3, 0, 0, 0],
     limits: {q: ["0 deg", "150 deg"], qd: 3.0, qdd: 15, torque: 30}}
  - {name: l_shoulder_abduct, parent: 1, joint: revolute, gamma: "180 deg", b: 0.45,
     alpha: "-90 deg", a: 0.2,
     mass: 0.8, com: [0, 0, 0], inertia: [1.0e-3, 1.0e-3, 1.2e-3, 0, 0, 0],
     limits: {q: ["-90 deg", "90 deg"], qd: 2.0, qdd: 10, torque: 60}}
  - {name: l_shoulder_flex, parent: 5, joint: revolute, alpha: "90 deg", flip: true,
     mass: 2.0, com: [0.15, 0, 0], inertia: [1.6e-3, 15.8e-3, 15.8e-3, 0, 0, 0],
     limits: {q: ["-45 deg", "135 deg"], qd: 2.0, qdd: 10, torque: 60}}
  - {name: l_elbow, parent: 6, joint: revolute, a: 0.3, flip: true,
     mass: 1.2, com: [0.12, 0, 0], inertia: [0.735e-3, 6.6175e-3, 6.6175e-3, 0, 0, 0],
     limits: {q: ["0 deg", "150 deg"], qd: 3.0, qdd: 15, torque: 30}}
