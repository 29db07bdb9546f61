<?xml version="1.0"?>
<!-- Franka Hand: a parallel gripper whose two fingers slide along the hand's y axis, 0–4 cm each
     from the middle (8 cm between them at most), driven by one motor (the right finger mimics the
     left), 70 N continuous grasp force, 5 cm/s. Mass 0.73 kg, the fingers 15 g each; rubber pads
     on the inner faces of the fingertips grip, but the hand has no tactile sensing (docs/robots.md).
     The frame is the arm's hand flange: z out of the hand, the fingers 5.84 cm out. -->
<robot name="franka_hand">
  <link name="panda_hand">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.73"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0025"/></inertial>
    <collision><origin xyz="0 0 0.032"/><geometry><box size="0.06 0.20 0.052"/></geometry></collision>
  </link>

  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/><child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.05" effort="70"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial><origin xyz="0 0.011 0.027"/><mass value="0.015"/>
      <inertia ixx="4e-6" ixy="0" ixz="0" iyy="4e-6" iyz="0" izz="1.5e-6"/></inertial>
    <collision><origin xyz="0 0.012 0.020"/><geometry><box size="0.02 0.016 0.040"/></geometry></collision>
  </link>
  <joint name="panda_leftfinger_pad_mount" type="fixed">
    <parent link="panda_leftfinger"/><child link="panda_leftfinger_pad"/><origin xyz="0 0.003 0.044"/>
  </joint>
  <link name="panda_leftfinger_pad"><collision><geometry><box size="0.02 0.006 0.022"/></geometry></collision></link>

  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/><child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.05" effort="70"/>
    <mimic joint="panda_finger_joint1" multiplier="1"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial><origin xyz="0 -0.011 0.027"/><mass value="0.015"/>
      <inertia ixx="4e-6" ixy="0" ixz="0" iyy="4e-6" iyz="0" izz="1.5e-6"/></inertial>
    <collision><origin xyz="0 -0.012 0.020"/><geometry><box size="0.02 0.016 0.040"/></geometry></collision>
  </link>
  <joint name="panda_rightfinger_pad_mount" type="fixed">
    <parent link="panda_rightfinger"/><child link="panda_rightfinger_pad"/><origin xyz="0 -0.003 0.044"/>
  </joint>
  <link name="panda_rightfinger_pad"><collision><geometry><box size="0.02 0.006 0.022"/></geometry></collision></link>
</robot>
