<?xml version="1.0"?>
<!-- A free-floating mount for a hand: the virtual-reality operator's hand of thesis 3.1.2, moved
     as a motion controller moves it, with no arm to carry it (docs/learning.md). Three sliders
     (x, y, z) and a yaw-pitch-roll wrist, each a small massless-looking carriage without any
     collision shape: nothing of the mount touches the world, only the hand mounted on its flange.
     At zero the flange points down, the hand's start; the wrist is singular only with the hand
     horizontal and pitched 90 degrees, which no top or side grasp of the library needs. -->
<robot name="floating_mount">
  <link name="mount_base">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="mount_x" type="prismatic">
    <parent link="mount_base"/><child link="mount_link_x"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.5" velocity="1.5" effort="400"/>
  </joint>
  <link name="mount_link_x">
    <inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="mount_y" type="prismatic">
    <parent link="mount_link_x"/><child link="mount_link_y"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" velocity="1.5" effort="400"/>
  </joint>
  <link name="mount_link_y">
    <inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="mount_z" type="prismatic">
    <parent link="mount_link_y"/><child link="mount_link_z"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3" upper="1.5" velocity="1.5" effort="400"/>
  </joint>
  <link name="mount_link_z">
    <inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="mount_yaw" type="revolute">
    <parent link="mount_link_z"/><child link="mount_link_yaw"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" velocity="4.0" effort="60"/>
  </joint>
  <link name="mount_link_yaw">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="mount_pitch" type="revolute">
    <parent link="mount_link_yaw"/><child link="mount_link_pitch"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="4.0" effort="60"/>
  </joint>
  <link name="mount_link_pitch">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="mount_roll" type="revolute">
    <parent link="mount_link_pitch"/><child link="mount_link_roll"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" velocity="4.0" effort="60"/>
  </joint>
  <link name="mount_link_roll">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="mount_flip" type="fixed">
    <parent link="mount_link_roll"/><child link="mount_flange"/>
    <origin xyz="0 0 0" rpy="0 3.141592653589793 0"/>
  </joint>
  <link name="mount_flange">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
