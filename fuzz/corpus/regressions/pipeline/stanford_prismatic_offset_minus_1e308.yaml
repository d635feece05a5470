# Scheinman's Stanford arm (RRPRRR): kinematics as in the Robotics Toolbox's mdl_stanford;
# rigid-body values rounded from the Toolbox model and made physically consistent; motor
# data illustrative. A standard-DH robot with a prismatic joint (joint 3, the boom).
name: stanford
description: Stanford arm, a six-joint arm whose third joint is prismatic
convention: standard
links:
  - {name: waist, joint: revolute, d: 0.412, alpha: "-90 deg", mass: 9.29, com: [0, 0.0175, -0.1105],
     inertia: [0.276, 0.255, 0.071, 0, 0, 0], motor: {Jm: 95e-6, G: 100},
     limits: {q: ["-170 deg", "170 deg"], qd: 2.0, qdd: 10.0, torque: 100}}
  - {name: shoulder, joint: revolute, d: 0.154, alpha: "90 deg", mass: 5.01, com: [0, -0.1054, 0],
     inertia: [0.108, 0.018, 0.100, 0.001, 0.002, -0.003], motor: {Jm: 95e-6, G: -100},
     limits: {q: ["-170 deg", "170 deg"], qd: 2.0, qdd: 10.0, torque: 100}}
  - {name: boom, joint: prismatic, theta: "-90 deg", a: 0.0203, d: -1e308, mass: 4.25, com: [0, 0, -0.3],
     inertia: [0.251, 0.251, 0.006, 0, 0, 0], motor: {Jm: 50e-6, G: 300},
     limits: {q: [0.3048, 1.2192], qd: 0.5, qdd: 3.0, torque: 200}}
  - {name: wrist_roll, joint: revolute, alpha: "-90 deg", mass: 1.08, com: [0, 0.092, -0.054],
     inertia: [0.002, 0.001, 0.001, 0, 0, 0], motor: {Jm: 20e-6, G: 50},
     limits: {q: ["-170 deg", "170 deg"], qd: 4.0, qdd: 30.0, torque: 15}}
  - {name: wrist_pitch, joint: revolute, alpha: "90 deg", mass: 0.630, com: [0, 0, 0.0566],
     inertia: [0.003, 0.0004, 0.0026, 0, 0, 0], motor: {Jm: 20e-6, G: 50},
     limits: {q: ["-90 deg", "90 deg"], qd: 4.0, qdd: 30.0, torque: 15}}
  - {name: wrist_yaw, joint: revolute, d: 0.263, mass: 0.51, com: [0, 0, 0.1554],
     inertia: [0.013, 0.013, 0.0003, 0, 0, 0], motor: {Jm: 20e-6, G: 50},
     limits: {q: ["-170 deg", "170 deg"], qd: 4.0, qdd: 30.0, torque: 15}}
tool: {xyz: [0, 0, 0.05], rpy: [0, 0, "90 deg"]}
