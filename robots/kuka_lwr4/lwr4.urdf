<?xml version="1.0"?>
<!-- KUKA LWR IV, written from published kinematics, limits and masses (robots/README in docs/robots.md).
     Link frames sit at the joints; collision shapes are primitive cylinders (urdfdom 3.0.1 drops capsules). -->
<robot name="kuka_lwr4">
  <link name="lwr_base">
    <inertial><origin xyz="0 0 0.055"/><mass value="2.0"/><inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0081"/></inertial>
    <collision><origin xyz="0 0 0.055"/><geometry><cylinder radius="0.09" length="0.11"/></geometry></collision>
  </link>
  <joint name="lwr_a1" type="revolute">
    <parent link="lwr_base"/><child link="lwr_link_1"/>
    <origin xyz="0 0 0.1105" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" velocity="1.919862" effort="176"/>
  </joint>
  <link name="lwr_link_1">
    <inertial><origin xyz="0 0 0.1000"/><mass value="2.70"/><inertia ixx="0.011430" ixy="0" ixz="0" iyy="0.011430" iyz="0" izz="0.004860"/></inertial>
    <collision><origin xyz="0 0 0.1000"/><geometry><cylinder radius="0.060" length="0.2000"/></geometry></collision>
  </link>
  <joint name="lwr_a2" type="revolute">
    <parent link="lwr_link_1"/><child link="lwr_link_2"/>
    <origin xyz="0 0 0.2000" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="1.919862" effort="176"/>
  </joint>
  <link name="lwr_link_2">
    <inertial><origin xyz="0 0 0.1000"/><mass value="2.70"/><inertia ixx="0.011430" ixy="0" ixz="0" iyy="0.011430" iyz="0" izz="0.004860"/></inertial>
    <collision><origin xyz="0 0 0.1000"/><geometry><cylinder radius="0.060" length="0.2000"/></geometry></collision>
  </link>
  <joint name="lwr_a3" type="revolute">
    <parent link="lwr_link_2"/><child link="lwr_link_3"/>
    <origin xyz="0 0 0.2000" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" velocity="2.234021" effort="100"/>
  </joint>
  <link name="lwr_link_3">
    <inertial><origin xyz="0 0 0.1000"/><mass value="2.70"/><inertia ixx="0.011430" ixy="0" ixz="0" iyy="0.011430" iyz="0" izz="0.004860"/></inertial>
    <collision><origin xyz="0 0 0.1000"/><geometry><cylinder radius="0.060" length="0.2000"/></geometry></collision>
  </link>
  <joint name="lwr_a4" type="revolute">
    <parent link="lwr_link_3"/><child link="lwr_link_4"/>
    <origin xyz="0 0 0.2000" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="2.234021" effort="100"/>
  </joint>
  <link name="lwr_link_4">
    <inertial><origin xyz="0 0 0.1000"/><mass value="2.70"/><inertia ixx="0.011430" ixy="0" ixz="0" iyy="0.011430" iyz="0" izz="0.004860"/></inertial>
    <collision><origin xyz="0 0 0.1000"/><geometry><cylinder radius="0.060" length="0.2000"/></geometry></collision>
  </link>
  <joint name="lwr_a5" type="revolute">
    <parent link="lwr_link_4"/><child link="lwr_link_5"/>
    <origin xyz="0 0 0.2000" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" velocity="3.560472" effort="100"/>
  </joint>
  <link name="lwr_link_5">
    <inertial><origin xyz="0 0 0.0950"/><mass value="1.70"/><inertia ixx="0.006400" ixy="0" ixz="0" iyy="0.006400" iyz="0" izz="0.002571"/></inertial>
    <collision><origin xyz="0 0 0.0950"/><geometry><cylinder radius="0.055" length="0.1900"/></geometry></collision>
  </link>
  <joint name="lwr_a6" type="revolute">
    <parent link="lwr_link_5"/><child link="lwr_link_6"/>
    <origin xyz="0 0 0.1900" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="3.211406" effort="38"/>
  </joint>
  <link name="lwr_link_6">
    <inertial><origin xyz="0 0 0.0390"/><mass value="1.60"/><inertia ixx="0.001811" ixy="0" ixz="0" iyy="0.001811" iyz="0" izz="0.002000"/></inertial>
    <collision><origin xyz="0 0 0.0390"/><geometry><cylinder radius="0.050" length="0.0780"/></geometry></collision>
  </link>
  <joint name="lwr_a7" type="revolute">
    <parent link="lwr_link_6"/><child link="lwr_link_7"/>
    <origin xyz="0 0 0.0780" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" velocity="3.211406" effort="38"/>
  </joint>
  <link name="lwr_link_7">
    <inertial><origin xyz="0 0 0.0100"/><mass value="0.30"/><inertia ixx="0.000130" ixy="0" ixz="0" iyy="0.000130" iyz="0" izz="0.000240"/></inertial>
    <collision><origin xyz="0 0 0.0100"/><geometry><cylinder radius="0.040" length="0.0200"/></geometry></collision>
  </link>
  <joint name="lwr_flange" type="fixed"><parent link="lwr_link_7"/><child link="lwr_flange_link"/><origin xyz="0 0 0.02"/></joint>
  <link name="lwr_flange_link"/>
</robot>
