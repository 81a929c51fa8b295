<?xml version="1.0"?>
<!-- A rectangular pusher that turns: x then y prismatic, then the yaw joint (revolute about z), its
     child link a box 0.5 m wide (along its y) and 0.15 m deep (along its x, its front face at x = +0.075).
     The agent's collision geometry is that box (AgentModel::body); `regrasp info`, `render`, `view` and
     `replay` take it; the planners do not plan for it yet (exit 2 names what is missing). -->
<robot name="pusher_yaw">
  <link name="world"/>
  <link name="slider_x">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="slider_y">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="pusher">
    <inertial><mass value="1.0"/><inertia ixx="0.024" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.023"/></inertial>
    <visual><geometry><box size="0.15 0.5 0.2"/></geometry></visual>
    <collision><geometry><box size="0.15 0.5 0.2"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="slider_x"/><origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/><limit lower="-3.0" upper="3.0" effort="100" velocity="2.0"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="slider_x"/><child link="slider_y"/>
    <axis xyz="0 1 0"/><limit lower="-3.0" upper="3.0" effort="100" velocity="2.0"/>
  </joint>
  <joint name="yaw" type="continuous">
    <parent link="slider_y"/><child link="pusher"/>
    <axis xyz="0 0 1"/><limit effort="50" velocity="2.0"/>
  </joint>
</robot>
