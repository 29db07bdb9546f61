<?xml version="1.0"?>
<!-- A toy one-drive parallel gripper: two fingers sliding 0–4 cm each along y, rubber pads, no
     tactile sensing. For the drop-in test only. -->
<robot name="toy_gripper">
  <link name="toy_palm"><inertial><origin xyz="0 0 0.02"/><mass value="0.4"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.05 0.14 0.04"/></geometry></collision></link>
  <joint name="toy_finger" type="prismatic"><parent link="toy_palm"/><child link="toy_left"/><origin xyz="0 0 0.04"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" velocity="0.05" effort="40"/></joint>
  <link name="toy_left"><inertial><origin xyz="0 0.01 0.03"/><mass value="0.02"/><inertia ixx="5e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="2e-6"/></inertial>
    <collision><origin xyz="0 0.012 0.025"/><geometry><box size="0.02 0.016 0.05"/></geometry></collision></link>
  <joint name="toy_left_pad_mount" type="fixed"><parent link="toy_left"/><child link="toy_left_pad"/><origin xyz="0 0.003 0.05"/></joint>
  <link name="toy_left_pad"><collision><geometry><box size="0.02 0.006 0.02"/></geometry></collision></link>
  <joint name="toy_finger_mirror" type="prismatic"><parent link="toy_palm"/><child link="toy_right"/><origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.045" velocity="0.05" effort="40"/><mimic joint="toy_finger" multiplier="1"/></joint>
  <link name="toy_right"><inertial><origin xyz="0 -0.01 0.03"/><mass value="0.02"/><inertia ixx="5e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="2e-6"/></inertial>
    <collision><origin xyz="0 -0.012 0.025"/><geometry><box size="0.02 0.016 0.05"/></geometry></collision></link>
  <joint name="toy_right_pad_mount" type="fixed"><parent link="toy_right"/><child link="toy_right_pad"/><origin xyz="0 -0.003 0.05"/></joint>
  <link name="toy_right_pad"><collision><geometry><box size="0.02 0.006 0.02"/></geometry></collision></link>
</robot>
