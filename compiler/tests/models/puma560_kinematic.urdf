<?xml version="1.0"?>
<!-- The Puma 560 of puma560.yaml (standard DH, Table 2.1; consensus inertial set), written
     in URDF by hand from the DH table. Joint i's origin is Tx(a[i-1]) Rx(alpha[i-1]) Tz(d[i]);
     link i's frame is the DH frame before Tx(a[i]) Rx(alpha[i]), so each inertial sits at
     xyz = (a[i], 0, 0) + Rx(alpha[i]) com[i] with rpy = (alpha[i], 0, 0) and the DH inertia.
     URDF has no motor data: this model is puma560.yaml without motors, friction and coupling.
     Link 1's table entry is only its moment about the joint axis (0.35); a URDF describes
     whole bodies, so its two other moments are set to 0.175, the least a rigid body with that
     axial moment can have. Link 1 turns about that axis alone: no torque depends on them. -->
<robot name="puma560_kinematic">
  <link name="base_link"/>
  <link name="link1">
  </link>
  <link name="link2">
  </link>
  <link name="link3">
  </link>
  <link name="link4">
  </link>
  <link name="link5">
  </link>
  <link name="link6">
  </link>
  <link name="tool0"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="1.92" effort="56"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" velocity="1.51" effort="97"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4318 0 0.15005" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" velocity="2.4" effort="52"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0203 0.4318 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" velocity="5.34" effort="10"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" velocity="5.09" effort="10"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" velocity="5.74" effort="10"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
