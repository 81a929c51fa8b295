<?xml version="1.0"?>
<!-- A two-finger hand that turns: x then y prismatic, then the yaw joint (revolute about z), its child
     link three boxes: a palm 0.06 x 0.30 m behind the axis and two fingers 0.16 x 0.04 m pointing along
     +x, 0.18 m apart (inner faces 0.14 m apart: a bar up to 0.14 m thick fits between them). The
     agent's collision geometry is that compound (AgentModel::body). -->
<robot name="hand_yaw">
  <link name="world"/>
  <link name="slider_x">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="slider_y">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="hand">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision name="palm"><origin xyz="-0.03 0 0"/><geometry><box size="0.06 0.30 0.2"/></geometry></collision>
    <collision name="finger_left"><origin xyz="0.08 0.09 0"/><geometry><box size="0.16 0.04 0.2"/></geometry></collision>
    <collision name="finger_right"><origin xyz="0.08 -0.09 0"/><geometry><box size="0.16 0.04 0.2"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="slider_x"/><origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/><limit lower="-3.0" upper="3.0" effort="100" velocity="2.0"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="slider_x"/><child link="slider_y"/>
    <axis xyz="0 1 0"/><limit lower="-3.0" upper="3.0" effort="100" velocity="2.0"/>
  </joint>
  <joint name="yaw" type="revolute">
    <parent link="slider_y"/><child link="hand"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159" upper="3.14159" effort="50" velocity="2.0"/>
  </joint>
</robot>
