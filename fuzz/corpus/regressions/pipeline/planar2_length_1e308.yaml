# The two-link planar arm of Fu, Gonzalez & Lee, "Robotics: Control, Sensing, Vision and
# Intelligence" (1987), §3.2: equal links of length l = 1 m, uniform thin rods (COM at mid
# length, inertia m l^2 / 12 about it), moving in the x-y plane with gravity along -y.
name: planar2
description: Two-link planar arm, uniform rods (Fu, Gonzalez and Lee, 1987)
convention: standard
gravity: [0, -9.81, 0]
links:
  - name: shoulder
    joint: revolute
    a: 1e308
    alpha: 0
    mass: 2.0
    com: [-0.5, 0, 0]
    inertia: [0, 0.16666666666666666, 0.16666666666666666, 0, 0, 0]
    limits: {q: ["-180 deg", "180 deg"], qd: 3.0, qdd: 20.0, torque: 60}
  - name: elbow
    joint: revolute
    a: 1.0
    alpha: 0
    mass: 1.0
    com: [-0.5, 0, 0]
    inertia: [0, 0.08333333333333333, 0.08333333333333333, 0, 0, 0]
    limits: {q: ["-180 deg", "180 deg"], qd: 3.0, qdd: 20.0, torque: 20}
