<?xml version="1.0"?>
<!-- The regrasp disc agent of radius 0.180 m (written by `regrasp scenes`): a cylinder translating
     in the plane through two prismatic joints (x, then y), joint limits +-500.0 m. -->
<robot name="disc_agent_r180">
  <link name="world"/>
  <link name="slider_x">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="agent">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.0113"/></inertial>
    <visual><geometry><cylinder radius="0.180" length="0.2"/></geometry></visual>
    <collision><geometry><cylinder radius="0.180" length="0.2"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="slider_x"/><origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/><limit lower="-500.0" upper="500.0" effort="100" velocity="2.0"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="slider_x"/><child link="agent"/>
    <axis xyz="0 1 0"/><limit lower="-500.0" upper="500.0" effort="100" velocity="2.0"/>
  </joint>
</robot>
