<?xml version="1.0"?>
<!--
  Franka Emika Panda arm with the Franka Hand, written for tts-harness from public figures
  (../../docs/robot_model.md lists them): the modified-DH chain in URDF form, joint limits,
  identified link masses and principal inertias. Geometry is simple shapes of about the real
  size; collision and visual geometry are the same shapes. Frames: every link frame is the
  joint frame of the DH chain; centres of mass are placed at the centre of each link's shapes
  (the public figures give masses and inertias, not COM offsets).
-->
<robot name="franka_panda">
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="pad"><color rgba="0.1 0.1 0.1 1"/></material>

  <link name="panda_link0">
    <inertial><origin xyz="0 0 0.07"/><mass value="0.6298"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
    <visual><origin xyz="0 0 0.07"/><geometry><cylinder radius="0.07" length="0.14"/></geometry><material name="white"/></visual>
    <visual><origin xyz="-0.06 0 0.03"/><geometry><box size="0.16 0.14 0.06"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.07"/><geometry><cylinder radius="0.07" length="0.14"/></geometry></collision>
    <collision><origin xyz="-0.06 0 0.03"/><geometry><box size="0.16 0.14 0.06"/></geometry></collision>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link1">
    <inertial><origin xyz="0 0 -0.1"/><mass value="4.9707"/>
      <inertia ixx="0.703" ixy="0" ixz="0" iyy="0.707" iyz="0" izz="0.0091"/></inertial>
    <visual><origin xyz="0 0 -0.0965"/><geometry><cylinder radius="0.06" length="0.19"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.0965"/><geometry><cylinder radius="0.06" length="0.19"/></geometry></collision>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial><origin xyz="0 -0.05 0"/><mass value="0.6469"/>
      <inertia ixx="0.0080" ixy="0" ixz="0" iyy="0.0281" iyz="0" izz="0.0260"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.16"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.16"/></geometry></collision>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial><origin xyz="0.02 0 -0.05"/><mass value="3.2286"/>
      <inertia ixx="0.0372" ixy="0" ixz="0" iyy="0.0362" iyz="0" izz="0.0108"/></inertial>
    <visual><origin xyz="0 0 -0.08"/><geometry><cylinder radius="0.06" length="0.16"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0.04 0 -0.01"/><geometry><box size="0.1 0.11 0.1"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.08"/><geometry><cylinder radius="0.06" length="0.16"/></geometry></collision>
    <collision><origin xyz="0.04 0 -0.01"/><geometry><box size="0.1 0.11 0.1"/></geometry></collision>
  </link>

  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial><origin xyz="0 0.03 0"/><mass value="3.5879"/>
      <inertia ixx="0.0259" ixy="0" ixz="0" iyy="0.0196" iyz="0" izz="0.0283"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><cylinder radius="0.055" length="0.13"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 0.05 0" rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.055" length="0.1"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><cylinder radius="0.055" length="0.13"/></geometry></collision>
    <collision><origin xyz="0 0.05 0" rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.055" length="0.1"/></geometry></collision>
  </link>

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link5">
    <inertial><origin xyz="0.01 0 -0.15"/><mass value="1.2259"/>
      <inertia ixx="0.0355" ixy="0" ixz="0" iyy="0.0295" iyz="0" izz="0.0086"/></inertial>
    <visual><origin xyz="0.045 0 -0.265"/><geometry><box size="0.12 0.1 0.09"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0 0 -0.13"/><geometry><cylinder radius="0.05" length="0.22"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.045 0 -0.265"/><geometry><box size="0.12 0.1 0.09"/></geometry></collision>
    <collision><origin xyz="0 0 -0.13"/><geometry><cylinder radius="0.05" length="0.22"/></geometry></collision>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial><origin xyz="0.04 0 0"/><mass value="1.6666"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0044" iyz="0" izz="0.0054"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><cylinder radius="0.05" length="0.11"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><cylinder radius="0.05" length="0.11"/></geometry></collision>
    <collision><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry></collision>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.7355"/>
      <inertia ixx="0.0125" ixy="0" ixz="0" iyy="0.0100" iyz="0" izz="0.0048"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.045" length="0.1"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.045" length="0.1"/></geometry></collision>
  </link>

  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>

  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/><child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.73"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/></inertial>
    <visual><origin xyz="0 0 0.032"/><geometry><box size="0.06 0.2 0.05"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.032"/><geometry><box size="0.06 0.2 0.05"/></geometry></collision>
  </link>

  <!-- Tool centre point: between the finger pads, 0.1034 m from the flange along z. -->
  <joint name="panda_tcp_joint" type="fixed">
    <parent link="panda_hand"/><child link="panda_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_tcp"/>

  <!-- Fingers: each opens 0-0.04 m along its own axis; the joint value is the distance from
       the hand's centre plane to the finger's pad face, so the opening is the sum of both. -->
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/><child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="100"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial><origin xyz="0 0.008 0.03"/><mass value="0.015"/>
      <inertia ixx="2.3e-6" ixy="0" ixz="0" iyy="2.3e-6" iyz="0" izz="7.5e-7"/></inertial>
    <visual><origin xyz="0 0.011 0.017"/><geometry><box size="0.02 0.014 0.034"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0 0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0.011 0.017"/><geometry><box size="0.02 0.014 0.034"/></geometry></collision>
    <collision><origin xyz="0 0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry></collision>
  </link>

  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/><child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="100"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial><origin xyz="0 -0.008 0.03"/><mass value="0.015"/>
      <inertia ixx="2.3e-6" ixy="0" ixz="0" iyy="2.3e-6" iyz="0" izz="7.5e-7"/></inertial>
    <visual><origin xyz="0 -0.011 0.017"/><geometry><box size="0.02 0.014 0.034"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0 -0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 -0.011 0.017"/><geometry><box size="0.02 0.014 0.034"/></geometry></collision>
    <collision><origin xyz="0 -0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry></collision>
  </link>
</robot>
