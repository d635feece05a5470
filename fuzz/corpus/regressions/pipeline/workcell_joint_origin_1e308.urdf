<?xml version="1.0"?>
<!-- A three-joint arm (revolute, prismatic, revolute) mounted on a tilted, offset wall plate
     in a workcell, written to exercise the URDF front end on what files from elsewhere hold:
     a `world` root with the arm below fixed joints (with base link arm_base, poses and gravity
     stay in the world frame), a 1 mg antenna on the plate with a non-PSD inertia (it never
     reaches the torques, so it is not a reason to refuse the file), a link with no inertial,
     and elements the dynamics never read: visuals with textures without a filename,
     collision meshes, materials, gazebo and transmission blocks, an unknown tag. -->
<robot name="workcell">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
  <link name="world"/>
  <link name="wall_plate">
    <inertial><origin xyz="0 0 0.02"/><mass value="12"/><inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/></inertial>
    <visual><geometry><box size="0.4 0.4 0.04"/></geometry><material name="grey"><texture/></material></visual>
  </link>
  <link name="antenna">
    <inertial><mass value="1e-6"/><inertia ixx="1e-9" ixy="5e-9" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/></inertial>
  </link>
  <link name="arm_base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.12 0.01 0.05" rpy="0.3 -0.2 0.1"/>
      <mass value="3.2"/>
      <inertia ixx="0.031" ixy="0.002" ixz="-0.001" iyy="0.027" iyz="0.0015" izz="0.012"/>
    </inertial>
    <visual><geometry><mesh filename="package://workcell/upper.dae"/></geometry></visual>
    <collision><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
  </link>
  <link name="slider">
    <inertial>
      <origin xyz="0 0 0.08"/>
      <mass value="1.4"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.002"/>
    </inertial>
    <sensor name="ignored"><camera/></sensor>
  </link>
  <link name="wrist">
    <inertial>
      <origin xyz="0.02 0.03 0.04" rpy="1.0 0.4 -0.3"/>
      <mass value="0.9"/>
      <inertia ixx="0.0021" ixy="0.0001" ixz="0" iyy="0.0018" iyz="-0.0002" izz="0.0011"/>
    </inertial>
  </link>
  <link name="tool0"/>
  <joint name="wall" type="fixed">
    <parent link="world"/><child link="wall_plate"/>
    <origin xyz="0.8 -0.3 1.4" rpy="1.2 0.35 -0.6"/>
  </joint>
  <joint name="antenna_mount" type="fixed">
    <parent link="wall_plate"/><child link="antenna"/><origin xyz="0.15 0.15 0.05"/>
  </joint>
  <joint name="plate_to_arm" type="fixed">
    <parent link="wall_plate"/><child link="arm_base"/><origin xyz="0 0 0.04" rpy="0 0 0.5"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="arm_base"/><child link="upper"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="40" velocity="2"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <joint name="reach" type="prismatic">
    <parent link="upper"/><child link="slider"/>
    <origin xyz="1e308 0 0.02" rpy="0 1.5707963267948966 0"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.3" effort="200" velocity="0.5"/>
  </joint>
  <joint name="twist" type="continuous">
    <parent link="slider"/><child link="wrist"/>
    <origin xyz="0 0.01 0.16" rpy="0.2 0 0"/><axis xyz="0.6 0 0.8"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="wrist"/><child link="tool0"/><origin xyz="0 0 0.07"/>
  </joint>
  <transmission name="t1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m1"><mechanicalReduction>50</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="upper"><material>Gazebo/Grey</material></gazebo>
  <unknown_vendor_tag foo="bar"/>
</robot>
