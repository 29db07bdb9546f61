<?xml version="1.0"?>
<!-- A two-joint arm: too few joints for lam's Cartesian control (the drop-in test's refusal). -->
<robot name="toy_planar">
  <link name="p_base"/>
  <joint name="p_j1" type="revolute"><parent link="p_base"/><child link="p_l1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="50"/></joint>
  <link name="p_l1"><inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="p_j2" type="revolute"><parent link="p_l1"/><child link="p_l2"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="50"/></joint>
  <link name="p_l2"><inertial><origin xyz="0.15 0 0"/><mass value="0.4"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial></link>
</robot>
