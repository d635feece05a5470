<?xml version="1.0"?>
<!-- A seven-joint redundant arm written to exercise the URDF front end: a fixed pedestal
     before the first joint, joint axes along z, y, -y and one oblique axis, a continuous
     joint, inertials with their own rotated origins and products of inertia, a fixed
     flange splitting link 4, a camera hanging off link 5 by a fixed joint, a finger on a
     prismatic joint off the chain (locked at zero), and a fixed tool with mass at the tip. -->
<robot name="arm7">
  <link name="world"/>
  <link name="pedestal">
    <inertial><origin xyz="0 0 0.1"/><mass value="20"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.03 0.12" rpy="0.1 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.05" ixy="0.001" ixz="0" iyy="0.045" iyz="0.002" izz="0.012"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.0003 0.059 0.042" rpy="0 0.2 -0.1"/>
      <mass value="4.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0.001" iyy="0.028" iyz="0" izz="0.011"/>
    </inertial>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0 0.03 0.13"/>
      <mass value="3.0"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0.0012" izz="0.0076"/>
    </inertial>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0.3 0 0.05"/>
      <mass value="2.7"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.0164" iyz="0.0006" izz="0.006"/>
    </inertial>
  </link>
  <link name="flange4">
    <inertial>
      <origin xyz="0.01 0 0.02" rpy="0 0 0.4"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0.0001 0.021 0.076" rpy="-0.2 0.1 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0.0003" izz="0.0045"/>
    </inertial>
  </link>
  <link name="camera">
    <inertial>
      <origin xyz="0.02 0 0.01"/>
      <mass value="0.425"/>
      <inertia ixx="0.0062" ixy="0" ixz="0" iyy="0.0062" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="finger">
    <inertial><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0.0006 0.0004" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0047" iyz="0" izz="0.0036"/>
    </inertial>
  </link>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0.3"/>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="tool0">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="0.5"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0003"/>
    </inertial>
  </link>

  <joint name="pedestal_joint" type="fixed">
    <parent link="world"/><child link="pedestal"/>
    <origin xyz="0.2 0.1 0.0" rpy="0 0 0.5"/>
  </joint>
  <joint name="a1" type="revolute">
    <parent link="pedestal"/><child link="link1"/>
    <origin xyz="0 0 0.36" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="320" velocity="1.48"/>
  </joint>
  <joint name="a2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09" upper="2.09" effort="320" velocity="1.48"/>
  </joint>
  <joint name="a3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0.21 0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.75"/>
  </joint>
  <joint name="a4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0 0 0.21" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.09" upper="2.09" effort="176" velocity="1.31"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="link4"/><child link="flange4"/>
    <origin xyz="0 0.1 0.1" rpy="-0.3 0 0"/>
  </joint>
  <joint name="a5" type="continuous">
    <parent link="flange4"/><child link="link5"/>
    <origin xyz="0 0.084 0.0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0.6 0.8"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="link5"/><child link="camera"/>
    <origin xyz="0.05 0 0.1" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="link5"/><child link="finger"/>
    <origin xyz="0 0.02 0.2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <joint name="a6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0.21" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09" upper="2.09" effort="110" velocity="2.27"/>
  </joint>
  <joint name="a7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0 0.081 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" effort="40" velocity="2.36"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link7"/><child link="tool0"/>
    <origin xyz="0 0 0.045" rpy="0 0 0.7"/>
  </joint>
</robot>
