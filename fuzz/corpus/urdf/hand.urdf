<?xml version="1.0"?>
<!--
  A free-floating human hand for demonstrations (tts-harness; docs/robot_model.md, "Human
  hand"). No arm: six virtual joints through frame-only links (no shapes; Bullet gives them
  1 g) put the hand anywhere: prismatic x, y, z of the TCP in the base frame, then yaw, pitch,
  roll about z, y, x at the TCP (Z-Y-X Euler angles, so the inverse is analytic). At all six
  zero the hand points straight down (TCP z = base -z), fingers closing along base y.

  The grasping parts follow panda.urdf's conventions so that everything that knows the Franka
  Hand works on this one unchanged:
  - `hand_palm` sits where panda_hand sits relative to the TCP (0.1034 m up the TCP's -z, same
    axes): y is the closing axis, z points from the palm to the fingertips.
  - two prismatic digits at z 0.0584 open 0-0.04 m each along +-y (the thumb mimics the
    finger block); a digit link's origin lies on its pad's inner face; pads are
    2 x 0.8 x 2.2 cm boxes centred at z 0.045 in the digit frame, as the Panda's; the rest of
    each digit stands 3 mm back from the pad face, as the Panda finger's body does.
  - `hand_tcp` midway between the pad centres; `hand_wrist_camera` at the palm frame (where
    the Panda's eye-in-hand camera is mounted on panda_hand).
  The index and middle fingers are one pad-carrying link (`hand_finger`, two bent fingers with
  their knuckles), the thumb the other (`hand_thumb`); ring and little fingers are curled in
  under the palm; the wrist and a short forearm stub in a sleeve rise from the palm on the
  thumb side (there is no arm). Skin-coloured; palm and digits sized like the Franka Hand so
  that motions the expert checks for a Panda stay free for the hand (the forearm stub rises
  above that envelope, where the Panda has its wrist). Collision shapes = visual shapes;
  rounded parts are cylinders capped by spheres (urdfdom, and so check_urdf, has no capsule).
-->
<robot name="human_hand">
  <material name="skin"><color rgba="0.87 0.67 0.53 1"/></material>
  <material name="skin_dark"><color rgba="0.78 0.56 0.44 1"/></material>
  <material name="fingertip"><color rgba="0.90 0.64 0.54 1"/></material>
  <material name="sleeve"><color rgba="0.28 0.36 0.52 1"/></material>

  <link name="hand_base"/>

  <!-- Virtual joints: the TCP's position in the base frame, then its orientation. -->
  <joint name="hand_x" type="prismatic">
    <parent link="hand_base"/><child link="hand_virtual_x"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="1000"/>
  </joint>
  <link name="hand_virtual_x"/>
  <joint name="hand_y" type="prismatic">
    <parent link="hand_virtual_x"/><child link="hand_virtual_y"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="1000"/>
  </joint>
  <link name="hand_virtual_y"/>
  <joint name="hand_z" type="prismatic">
    <parent link="hand_virtual_y"/><child link="hand_virtual_z"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="2" velocity="2" effort="1000"/>
  </joint>
  <link name="hand_virtual_z"/>
  <joint name="hand_yaw" type="continuous">
    <parent link="hand_virtual_z"/><child link="hand_virtual_yaw"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit velocity="6" effort="100"/>
  </joint>
  <link name="hand_virtual_yaw"/>
  <joint name="hand_pitch" type="continuous">
    <parent link="hand_virtual_yaw"/><child link="hand_virtual_pitch"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit velocity="6" effort="100"/>
  </joint>
  <link name="hand_virtual_pitch"/>
  <joint name="hand_roll" type="continuous">
    <parent link="hand_virtual_pitch"/><child link="hand_virtual_roll"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit velocity="6" effort="100"/>
  </joint>
  <link name="hand_virtual_roll"/>

  <!-- The palm: flipped so that its z points down at zero angles, 0.1034 m above the TCP. -->
  <joint name="hand_palm_joint" type="fixed">
    <parent link="hand_virtual_roll"/><child link="hand_palm"/>
    <origin xyz="0 0 0.1034" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="hand_palm">
    <inertial><origin xyz="0.005 -0.01 0.04"/><mass value="0.45"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0006"/></inertial>
    <visual><origin xyz="0.006 0.002 0.043"/><geometry><box size="0.062 0.08 0.026"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.006 0 0.024"/><geometry><box size="0.054 0.07 0.014"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0205 0.04 0.036"/><geometry><sphere radius="0.0088"/></geometry><material name="skin_dark"/></visual>
    <visual><origin xyz="0.0205 0.0355 0.049" rpy="0 0.33324 -1.5708"/><geometry><cylinder radius="0.0068" length="0.02751"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0205 0.031 0.062"/><geometry><sphere radius="0.0068"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0325 0.037 0.038"/><geometry><sphere radius="0.0078"/></geometry><material name="skin_dark"/></visual>
    <visual><origin xyz="0.0325 0.033 0.048" rpy="0 0.38051 -1.5708"/><geometry><cylinder radius="0.006" length="0.02154"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0325 0.029 0.058"/><geometry><sphere radius="0.006"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.006 -0.04 0.032"/><geometry><sphere radius="0.024"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.006 -0.067 -0.004" rpy="0 2.49809 -1.5708"/><geometry><cylinder radius="0.023" length="0.09"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.006 -0.106 -0.056" rpy="0 2.49809 -1.5708"/><geometry><cylinder radius="0.028" length="0.04"/></geometry><material name="sleeve"/></visual>
    <collision><origin xyz="0.006 0.002 0.043"/><geometry><box size="0.062 0.08 0.026"/></geometry></collision>
    <collision><origin xyz="0.006 0 0.024"/><geometry><box size="0.054 0.07 0.014"/></geometry></collision>
    <collision><origin xyz="0.0205 0.04 0.036"/><geometry><sphere radius="0.0088"/></geometry></collision>
    <collision><origin xyz="0.0205 0.0355 0.049" rpy="0 0.33324 -1.5708"/><geometry><cylinder radius="0.0068" length="0.02751"/></geometry></collision>
    <collision><origin xyz="0.0205 0.031 0.062"/><geometry><sphere radius="0.0068"/></geometry></collision>
    <collision><origin xyz="0.0325 0.037 0.038"/><geometry><sphere radius="0.0078"/></geometry></collision>
    <collision><origin xyz="0.0325 0.033 0.048" rpy="0 0.38051 -1.5708"/><geometry><cylinder radius="0.006" length="0.02154"/></geometry></collision>
    <collision><origin xyz="0.0325 0.029 0.058"/><geometry><sphere radius="0.006"/></geometry></collision>
    <collision><origin xyz="0.006 -0.04 0.032"/><geometry><sphere radius="0.024"/></geometry></collision>
    <collision><origin xyz="0.006 -0.067 -0.004" rpy="0 2.49809 -1.5708"/><geometry><cylinder radius="0.023" length="0.09"/></geometry></collision>
    <collision><origin xyz="0.006 -0.106 -0.056" rpy="0 2.49809 -1.5708"/><geometry><cylinder radius="0.028" length="0.04"/></geometry></collision>
  </link>

  <joint name="hand_tcp_joint" type="fixed">
    <parent link="hand_palm"/><child link="hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="hand_tcp"/>

  <joint name="hand_wrist_camera_joint" type="fixed">
    <parent link="hand_palm"/><child link="hand_wrist_camera"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="hand_wrist_camera"/>

  <!-- Index and middle finger: one link, the leader; its joint value is the distance from the
       palm's centre plane to its pad face. -->
  <joint name="hand_finger_joint" type="prismatic">
    <parent link="hand_palm"/><child link="hand_finger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="100"/>
  </joint>
  <link name="hand_finger">
    <inertial><origin xyz="0 0.01 0.02"/><mass value="0.015"/>
      <inertia ixx="2.3e-6" ixy="0" ixz="0" iyy="2.3e-6" iyz="0" izz="7.5e-7"/></inertial>
    <visual><origin xyz="-0.0068 0.021 -0.022"/><geometry><sphere radius="0.0092"/></geometry><material name="skin_dark"/></visual>
    <visual><origin xyz="-0.0068 0.0185 -0.005" rpy="0 0.14601 -1.5708"/><geometry><cylinder radius="0.0078" length="0.03437"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="-0.0068 0.016 0.012"/><geometry><sphere radius="0.0078"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="-0.0068 0.0129 0.029" rpy="0 0.18037 -1.5708"/><geometry><cylinder radius="0.0068" length="0.03456"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="-0.0068 0.0098 0.046"/><geometry><sphere radius="0.0068"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0068 0.021 -0.022"/><geometry><sphere radius="0.0092"/></geometry><material name="skin_dark"/></visual>
    <visual><origin xyz="0.0068 0.0185 -0.005" rpy="0 0.14601 -1.5708"/><geometry><cylinder radius="0.0078" length="0.03437"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0068 0.016 0.012"/><geometry><sphere radius="0.0078"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0068 0.0129 0.0305" rpy="0 0.16603 -1.5708"/><geometry><cylinder radius="0.0068" length="0.03752"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0.0068 0.0098 0.049"/><geometry><sphere radius="0.0068"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0 0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry><material name="fingertip"/></visual>
    <collision><origin xyz="-0.0068 0.021 -0.022"/><geometry><sphere radius="0.0092"/></geometry></collision>
    <collision><origin xyz="-0.0068 0.0185 -0.005" rpy="0 0.14601 -1.5708"/><geometry><cylinder radius="0.0078" length="0.03437"/></geometry></collision>
    <collision><origin xyz="-0.0068 0.016 0.012"/><geometry><sphere radius="0.0078"/></geometry></collision>
    <collision><origin xyz="-0.0068 0.0129 0.029" rpy="0 0.18037 -1.5708"/><geometry><cylinder radius="0.0068" length="0.03456"/></geometry></collision>
    <collision><origin xyz="-0.0068 0.0098 0.046"/><geometry><sphere radius="0.0068"/></geometry></collision>
    <collision><origin xyz="0.0068 0.021 -0.022"/><geometry><sphere radius="0.0092"/></geometry></collision>
    <collision><origin xyz="0.0068 0.0185 -0.005" rpy="0 0.14601 -1.5708"/><geometry><cylinder radius="0.0078" length="0.03437"/></geometry></collision>
    <collision><origin xyz="0.0068 0.016 0.012"/><geometry><sphere radius="0.0078"/></geometry></collision>
    <collision><origin xyz="0.0068 0.0129 0.0305" rpy="0 0.16603 -1.5708"/><geometry><cylinder radius="0.0068" length="0.03752"/></geometry></collision>
    <collision><origin xyz="0.0068 0.0098 0.049"/><geometry><sphere radius="0.0068"/></geometry></collision>
    <collision><origin xyz="0 0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry></collision>
  </link>

  <!-- Thumb: mirrors the finger block. -->
  <joint name="hand_thumb_joint" type="prismatic">
    <parent link="hand_palm"/><child link="hand_thumb"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="100"/>
    <mimic joint="hand_finger_joint"/>
  </joint>
  <link name="hand_thumb">
    <inertial><origin xyz="0 -0.01 0.02"/><mass value="0.015"/>
      <inertia ixx="2.3e-6" ixy="0" ixz="0" iyy="2.3e-6" iyz="0" izz="7.5e-7"/></inertial>
    <visual><origin xyz="0 -0.024 -0.012"/><geometry><sphere radius="0.011"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0 -0.0205 0.003" rpy="0 0.22923 1.5708"/><geometry><cylinder radius="0.0095" length="0.03081"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0 -0.017 0.018"/><geometry><sphere radius="0.0095"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0 -0.01425 0.031" rpy="0 0.20847 1.5708"/><geometry><cylinder radius="0.0085" length="0.02658"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0 -0.0115 0.044"/><geometry><sphere radius="0.0085"/></geometry><material name="skin"/></visual>
    <visual><origin xyz="0 -0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry><material name="fingertip"/></visual>
    <collision><origin xyz="0 -0.024 -0.012"/><geometry><sphere radius="0.011"/></geometry></collision>
    <collision><origin xyz="0 -0.0205 0.003" rpy="0 0.22923 1.5708"/><geometry><cylinder radius="0.0095" length="0.03081"/></geometry></collision>
    <collision><origin xyz="0 -0.017 0.018"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision><origin xyz="0 -0.01425 0.031" rpy="0 0.20847 1.5708"/><geometry><cylinder radius="0.0085" length="0.02658"/></geometry></collision>
    <collision><origin xyz="0 -0.0115 0.044"/><geometry><sphere radius="0.0085"/></geometry></collision>
    <collision><origin xyz="0 -0.004 0.045"/><geometry><box size="0.02 0.008 0.022"/></geometry></collision>
  </link>
</robot>
