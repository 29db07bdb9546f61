<?xml version="1.0"?>
<!-- Schunk SDH-2, written from published dimensions (docs/robots.md): palm, three fingers of a proximal
     (86.5 mm) and a distal (68.5 mm) link, two tactile pads on the inner faces of each finger (the finger's -y
     side, towards which positive flexion closes it). Finger 3 (the thumb, at +y) faces the palm centre. Joint
     sdh_knuckle (q0) turns fingers 1 and 2 about their own axes in opposite directions (sdh_knuckle_f2 mimics
     it): at q0 = 0 both face the thumb, at 60° all three face the centre, at 90° fingers 1 and 2 face each other. -->
<robot name="schunk_sdh2">
  <link name="sdh_palm">
    <inertial><origin xyz="0 0 0.045"/><mass value="1.20"/><inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0020"/></inertial>
    <collision><origin xyz="0 0 0.045"/><geometry><cylinder radius="0.048" length="0.090"/></geometry></collision>
  </link>
  <joint name="sdh_knuckle" type="revolute">
    <parent link="sdh_palm"/><child link="sdh_f1_base"/>
    <origin xyz="-0.03300 -0.01905 0.090" rpy="0 0 3.14159265"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.570796" velocity="1.0" effort="2.0"/>
  </joint>
  <link name="sdh_f1_base"><inertial><mass value="0.05"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/></inertial></link>
  <joint name="sdh_f1_proximal" type="revolute">
    <parent link="sdh_f1_base"/><child link="sdh_f1_proximal"/>
    <origin xyz="0 0 0.0000"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="1.5" effort="2.1"/>
  </joint>
  <link name="sdh_f1_proximal">
    <inertial><origin xyz="0 0 0.0432"/><mass value="0.12"/><inertia ixx="0.0000778" ixy="0" ixz="0" iyy="0.0000778" iyz="0" izz="0.0000060"/></inertial>
    <collision><origin xyz="0 0 0.0432"/><geometry><box size="0.02 0.02 0.0865"/></geometry></collision>
  </link>
  <joint name="sdh_f1_proximal_pad_mount" type="fixed"><parent link="sdh_f1_proximal"/><child link="sdh_f1_proximal_pad"/><origin xyz="0 -0.0110 0.0432"/></joint>
  <link name="sdh_f1_proximal_pad"><collision><geometry><box size="0.018 0.003 0.0865"/></geometry></collision></link>
  <joint name="sdh_f1_distal" type="revolute">
    <parent link="sdh_f1_proximal"/><child link="sdh_f1_distal"/>
    <origin xyz="0 0 0.0865"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="1.5" effort="2.1"/>
  </joint>
  <link name="sdh_f1_distal">
    <inertial><origin xyz="0 0 0.0343"/><mass value="0.08"/><inertia ixx="0.0000333" ixy="0" ixz="0" iyy="0.0000333" iyz="0" izz="0.0000040"/></inertial>
    <collision><origin xyz="0 0 0.0343"/><geometry><box size="0.02 0.02 0.0685"/></geometry></collision>
  </link>
  <joint name="sdh_f1_distal_pad_mount" type="fixed"><parent link="sdh_f1_distal"/><child link="sdh_f1_distal_pad"/><origin xyz="0 -0.0110 0.0343"/></joint>
  <link name="sdh_f1_distal_pad"><collision><geometry><box size="0.018 0.003 0.0685"/></geometry></collision></link>
  <joint name="sdh_knuckle_f2" type="revolute">
    <parent link="sdh_palm"/><child link="sdh_f2_base"/>
    <origin xyz="0.03300 -0.01905 0.090" rpy="0 0 3.14159265"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.570796" upper="0" velocity="1.0" effort="2.0"/>
    <mimic joint="sdh_knuckle" multiplier="-1"/>
  </joint>
  <link name="sdh_f2_base"><inertial><mass value="0.05"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/></inertial></link>
  <joint name="sdh_f2_proximal" type="revolute">
    <parent link="sdh_f2_base"/><child link="sdh_f2_proximal"/>
    <origin xyz="0 0 0.0000"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="1.5" effort="2.1"/>
  </joint>
  <link name="sdh_f2_proximal">
    <inertial><origin xyz="0 0 0.0432"/><mass value="0.12"/><inertia ixx="0.0000778" ixy="0" ixz="0" iyy="0.0000778" iyz="0" izz="0.0000060"/></inertial>
    <collision><origin xyz="0 0 0.0432"/><geometry><box size="0.02 0.02 0.0865"/></geometry></collision>
  </link>
  <joint name="sdh_f2_proximal_pad_mount" type="fixed"><parent link="sdh_f2_proximal"/><child link="sdh_f2_proximal_pad"/><origin xyz="0 -0.0110 0.0432"/></joint>
  <link name="sdh_f2_proximal_pad"><collision><geometry><box size="0.018 0.003 0.0865"/></geometry></collision></link>
  <joint name="sdh_f2_distal" type="revolute">
    <parent link="sdh_f2_proximal"/><child link="sdh_f2_distal"/>
    <origin xyz="0 0 0.0865"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="1.5" effort="2.1"/>
  </joint>
  <link name="sdh_f2_distal">
    <inertial><origin xyz="0 0 0.0343"/><mass value="0.08"/><inertia ixx="0.0000333" ixy="0" ixz="0" iyy="0.0000333" iyz="0" izz="0.0000040"/></inertial>
    <collision><origin xyz="0 0 0.0343"/><geometry><box size="0.02 0.02 0.0685"/></geometry></collision>
  </link>
  <joint name="sdh_f2_distal_pad_mount" type="fixed"><parent link="sdh_f2_distal"/><child link="sdh_f2_distal_pad"/><origin xyz="0 -0.0110 0.0343"/></joint>
  <link name="sdh_f2_distal_pad"><collision><geometry><box size="0.018 0.003 0.0685"/></geometry></collision></link>
  <joint name="sdh_f3_mount" type="fixed"><parent link="sdh_palm"/><child link="sdh_f3_base"/><origin xyz="0.00000 0.03811 0.090" rpy="0 0 0"/></joint>
  <link name="sdh_f3_base"><inertial><mass value="0.05"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/></inertial></link>
  <joint name="sdh_f3_proximal" type="revolute">
    <parent link="sdh_f3_base"/><child link="sdh_f3_proximal"/>
    <origin xyz="0 0 0.0000"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="1.5" effort="2.1"/>
  </joint>
  <link name="sdh_f3_proximal">
    <inertial><origin xyz="0 0 0.0432"/><mass value="0.12"/><inertia ixx="0.0000778" ixy="0" ixz="0" iyy="0.0000778" iyz="0" izz="0.0000060"/></inertial>
    <collision><origin xyz="0 0 0.0432"/><geometry><box size="0.02 0.02 0.0865"/></geometry></collision>
  </link>
  <joint name="sdh_f3_proximal_pad_mount" type="fixed"><parent link="sdh_f3_proximal"/><child link="sdh_f3_proximal_pad"/><origin xyz="0 -0.0110 0.0432"/></joint>
  <link name="sdh_f3_proximal_pad"><collision><geometry><box size="0.018 0.003 0.0865"/></geometry></collision></link>
  <joint name="sdh_f3_distal" type="revolute">
    <parent link="sdh_f3_proximal"/><child link="sdh_f3_distal"/>
    <origin xyz="0 0 0.0865"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="1.5" effort="2.1"/>
  </joint>
  <link name="sdh_f3_distal">
    <inertial><origin xyz="0 0 0.0343"/><mass value="0.08"/><inertia ixx="0.0000333" ixy="0" ixz="0" iyy="0.0000333" iyz="0" izz="0.0000040"/></inertial>
    <collision><origin xyz="0 0 0.0343"/><geometry><box size="0.02 0.02 0.0685"/></geometry></collision>
  </link>
  <joint name="sdh_f3_distal_pad_mount" type="fixed"><parent link="sdh_f3_distal"/><child link="sdh_f3_distal_pad"/><origin xyz="0 -0.0110 0.0343"/></joint>
  <link name="sdh_f3_distal_pad"><collision><geometry><box size="0.018 0.003 0.0685"/></geometry></collision></link>
</robot>
