<?xml version="1.0"?>
<!-- A toy six-joint arm for the drop-in test (tests/tools/lamrun_test.sh): shoulder turn and lift,
     elbow, and a wrist that turns, bends and turns; cylinders of aluminium tube; 1.6 kg of links.
     Not a real robot: it proves a robot is a folder and a declaration. -->
<robot name="toy_arm">
  <link name="toy_base"><collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></collision></link>
  <joint name="toy_j1" type="revolute"><parent link="toy_base"/><child link="toy_l1"/><origin xyz="0 0 0.25"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="2.0" effort="60"/></joint>
  <link name="toy_l1"><inertial><origin xyz="0 0 -0.07"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial></link>
  <joint name="toy_j2" type="revolute"><parent link="toy_l1"/><child link="toy_l2"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="2.0" effort="60"/></joint>
  <link name="toy_l2"><inertial><origin xyz="0 0 0.2"/><mass value="0.4"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0005"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.035" length="0.32"/></geometry></collision></link>
  <joint name="toy_j3" type="revolute"><parent link="toy_l2"/><child link="toy_l3"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" velocity="2.0" effort="40"/></joint>
  <link name="toy_l3"><inertial><origin xyz="0 0 0.2"/><mass value="0.3"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0004"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.03" length="0.3"/></geometry></collision></link>
  <joint name="toy_j4" type="revolute"><parent link="toy_l3"/><child link="toy_l4"/><origin xyz="0 0 0.4"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="15"/></joint>
  <link name="toy_l4"><inertial><origin xyz="0 0 0.02"/><mass value="0.2"/><inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/></inertial></link>
  <joint name="toy_j5" type="revolute"><parent link="toy_l4"/><child link="toy_l5"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" velocity="3.0" effort="15"/></joint>
  <link name="toy_l5"><inertial><origin xyz="0 0 0.02"/><mass value="0.15"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="toy_j6" type="revolute"><parent link="toy_l5"/><child link="toy_l6"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="15"/></joint>
  <link name="toy_l6"><inertial><origin xyz="0 0 0.01"/><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="toy_flange" type="fixed"><parent link="toy_l6"/><child link="toy_flange_link"/><origin xyz="0 0 0.02"/></joint>
  <link name="toy_flange_link"/>
</robot>
