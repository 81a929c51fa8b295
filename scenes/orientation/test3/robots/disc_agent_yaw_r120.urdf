<?xml version="1.0"?>
<!-- The regrasp yaw disc agent of radius 0.120 m (written by `regrasp scenes`): a cylinder on x and y
     prismatic joints (+-500.0 m) and a yaw joint (revolute about z, +-pi), like
     robots/disc_agent_yaw.urdf; what it carries turns with it. -->
<robot name="disc_agent_yaw_r120">
  <link name="world"/>
  <link name="slider_x">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="slider_y">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="agent">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.0113"/></inertial>
    <visual><geometry><cylinder radius="0.120" length="0.2"/></geometry></visual>
    <collision><geometry><cylinder radius="0.120" length="0.2"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="slider_x"/><origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/><limit lower="-500.0" upper="500.0" effort="100" velocity="2.0"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="slider_x"/><child link="slider_y"/>
    <axis xyz="0 1 0"/><limit lower="-500.0" upper="500.0" effort="100" velocity="2.0"/>
  </joint>
  <joint name="yaw" type="revolute">
    <parent link="slider_y"/><child link="agent"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159" upper="3.14159" effort="50" velocity="2.0"/>
  </joint>
</robot>
