<?xml version="1.0"?>
<!-- A three-fingered hand on a revolute wrist, written to exercise the URDF tree: the palm
     (with a camera fixed to it) carries an index finger (f1), a middle finger on a fixed
     knuckle (f2) and a thumb (f3), each of two revolute joints ending in a fixed tip link.
     The thumb's base joint follows the index finger's, on another branch, at 0.8 times its
     angle the other way (multiplier -0.8, an angle of its own): the hand closes as one.
     Boxes of uniform density give every inertia.
     Loaded whole, joints wrist, f1_j1, f1_j2, f2_j1, f2_j2, f3_j1 (= -0.8 f1_j1), f3_j2, with
     parents -, wrist, f1_j1, wrist, f2_j1, wrist, f3_j1: 6 independent joints. -->
<robot name="hand3">
  <link name="base">
    <inertial><origin xyz="0 0 0.06" rpy="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.004067" ixy="0" ixz="0" iyy="0.004067" iyz="0" izz="0.003333"/></inertial>
  </link>
  <link name="palm">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0.1"/><mass value="0.4"/>
      <inertia ixx="0.0003633" ixy="0" ixz="0" iyy="0.0006033" iyz="0" izz="0.0003"/></inertial>
  </link>
  <link name="camera">
    <inertial><origin xyz="0 0 0.01" rpy="0 0 0"/><mass value="0.02"/>
      <inertia ixx="2.167e-06" ixy="0" ixz="0" iyy="2.167e-06" iyz="0" izz="1.333e-06"/></inertial>
  </link>
  <link name="f1_proximal">
    <inertial><origin xyz="0 0.001 0.0225" rpy="0 0 0"/><mass value="0.03"/>
      <inertia ixx="5.873e-06" ixy="0" ixz="0" iyy="5.873e-06" iyz="0" izz="1.62e-06"/></inertial>
  </link>
  <link name="f1_distal">
    <inertial><origin xyz="0 0 0.0175" rpy="0.05 0 0"/><mass value="0.02"/>
      <inertia ixx="2.468e-06" ixy="0" ixz="0" iyy="2.468e-06" iyz="0" izz="8.533e-07"/></inertial>
  </link>
  <link name="f1_tip">
    <inertial><origin xyz="0 0 0.002" rpy="0 0 0"/><mass value="0.005"/>
      <inertia ixx="4.167e-08" ixy="0" ixz="0" iyy="4.167e-08" iyz="0" izz="5.333e-08"/></inertial>
  </link>
  <link name="f2_knuckle">
    <inertial><origin xyz="0 0 0.002" rpy="0 0 0"/><mass value="0.01"/>
      <inertia ixx="2.033e-07" ixy="0" ixz="0" iyy="2.033e-07" iyz="0" izz="2.4e-07"/></inertial>
  </link>
  <link name="f2_proximal">
    <inertial><origin xyz="0 0.001 0.0225" rpy="0 0 0"/><mass value="0.03"/>
      <inertia ixx="5.873e-06" ixy="0" ixz="0" iyy="5.873e-06" iyz="0" izz="1.62e-06"/></inertial>
  </link>
  <link name="f2_distal">
    <inertial><origin xyz="0 0 0.0175" rpy="0.05 0 0"/><mass value="0.02"/>
      <inertia ixx="2.468e-06" ixy="0" ixz="0" iyy="2.468e-06" iyz="0" izz="8.533e-07"/></inertial>
  </link>
  <link name="f2_tip">
    <inertial><origin xyz="0 0 0.002" rpy="0 0 0"/><mass value="0.005"/>
      <inertia ixx="4.167e-08" ixy="0" ixz="0" iyy="4.167e-08" iyz="0" izz="5.333e-08"/></inertial>
  </link>
  <link name="f3_proximal">
    <inertial><origin xyz="0 0.001 0.0225" rpy="0 0 0"/><mass value="0.035"/>
      <inertia ixx="6.851e-06" ixy="0" ixz="0" iyy="6.851e-06" iyz="0" izz="1.89e-06"/></inertial>
  </link>
  <link name="f3_distal">
    <inertial><origin xyz="0 0 0.0175" rpy="0.05 0 0"/><mass value="0.025"/>
      <inertia ixx="3.085e-06" ixy="0" ixz="0" iyy="3.085e-06" iyz="0" izz="1.067e-06"/></inertial>
  </link>
  <link name="f3_tip">
    <inertial><origin xyz="0 0 0.002" rpy="0 0 0"/><mass value="0.005"/>
      <inertia ixx="4.167e-08" ixy="0" ixz="0" iyy="4.167e-08" iyz="0" izz="5.333e-08"/></inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="base"/><child link="palm"/><origin xyz="0 0 0.12" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="8" velocity="3"/>
  </joint>
  <joint name="palm_camera" type="fixed">
    <parent link="palm"/><child link="camera"/><origin xyz="0 0.025 0.06" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_proximal"/><origin xyz="0.03 0 0.1" rpy="0.1 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="1.6" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_proximal"/><child link="f1_distal"/><origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="1.7" effort="1" velocity="4"/>
  </joint>
  <joint name="f1_nail" type="fixed">
    <parent link="f1_distal"/><child link="f1_tip"/><origin xyz="0 0 0.035" rpy="0 0.2 0"/>
  </joint>
  <joint name="f2_mount" type="fixed">
    <parent link="palm"/><child link="f2_knuckle"/><origin xyz="0 0 0.1" rpy="0 0 0.05"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_knuckle"/><child link="f2_proximal"/><origin xyz="0 0 0.005" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="1.6" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_proximal"/><child link="f2_distal"/><origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="1.7" effort="1" velocity="4"/>
  </joint>
  <joint name="f2_nail" type="fixed">
    <parent link="f2_distal"/><child link="f2_tip"/><origin xyz="0 0 0.035" rpy="0 0.2 0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_proximal"/><origin xyz="-0.035 0.01 0.03" rpy="0 -0.6 0"/>
    <axis xyz="1 0 0"/><limit lower="-1.6" upper="0" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.8" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_proximal"/><child link="f3_distal"/><origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5" effort="1" velocity="4"/>
  </joint>
  <joint name="f3_nail" type="fixed">
    <parent link="f3_distal"/><child link="f3_tip"/><origin xyz="0 0 0.035" rpy="0 0 0.4"/>
  </joint>
</robot>
