<?xml version="1.0"?>
<!-- The regrasp disc agenle by regrasp. -->
<robot name="disc_agent_r20">
  <link name="world"/>
  <link name="slider_x">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="agent">
 <?>   <inertial><mass value="1.0"/><inertia ixx="0.
 01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0. <liÿ011ÿ3ß