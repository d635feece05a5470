<?xml version="1.0"?>
<!-- A two-joint arm with a parallel gripper, written to exercise mimic joints on the chain:
     the wrist's counter-rotating link follows the elbow (multiplier -1, an offset), and the
     finger slide follows the gripper's lead screw (a prismatic follower, multiplier 0.5).
     `symdyn` substitutes the followers: the model's joints are shoulder, elbow and screw. -->
<robot name="gripper_mimic">
  <link name="base"/>
  <link name="arm">
    <inertial><origin xyz="0.15 0 0.02" rpy="0 0.1 0"/><mass value="2.0"/>
      <inertia ixx="0.004" ixy="0.0002" ixz="0" iyy="0.018" iyz="0" izz="0.017"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.1 0.01 0" rpy="0.2 0 0.1"/><mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0.0001" iyy="0.006" iyz="0" izz="0.0055"/></inertial>
  </link>
  <link name="level">
    <inertial><origin xyz="0.03 0 0.01"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0006"/></inertial>
  </link>
  <link name="screw">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.00005"/></inertial>
  </link>
  <link name="finger">
    <inertial><origin xyz="0 0.01 0.03" rpy="0.3 0.2 0.1"/><mass value="0.15"/>
      <inertia ixx="0.00008" ixy="0" ixz="0" iyy="0.00006" iyz="0.00001" izz="0.00004"/></inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="30" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="arm"/><child link="forearm"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="20" velocity="2"/>
  </joint>
  <joint name="level_joint" type="revolute">
    <parent link="forearm"/><child link="level"/><origin xyz="-1e308 0 0" rpy="0 0 0.3"/>
    <axis xyz="0 0.6 0.8"/><limit lower="-3" upper="3" effort="5" velocity="3"/>
    <mimic joint="elbow" multiplier="-1" offset="0.4"/>
  </joint>
  <joint name="screw_joint" type="prismatic">
    <parent link="level"/><child link="screw"/><origin xyz="0.06 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.04" effort="50" velocity="0.1"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="screw"/><child link="finger"/><origin xyz="0 0.02 0.01"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.02" effort="50" velocity="0.05"/>
    <mimic joint="screw_joint" multiplier="0.5" offset="0.005"/>
  </joint>
</robot>
