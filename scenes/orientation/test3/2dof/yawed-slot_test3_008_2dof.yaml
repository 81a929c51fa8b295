# yawed-slot_test3_008: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.370 rad is 1.208 rad from the start yaw -1.578 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000013: agent_radius=0.120 shape=stick aspect=3 object=0.406x0.135 walls=4 clearance=0.022 gap=0.284 slot=0.195 wall_thickness=0.106 yaw=-1.578 goal_yaw=-0.370 yaw_tolerance=0.200
name: yawed-slot_test3_008_2dof
bounds: [-3.922, -1.175, 3.922, 1.175]
robot: robots/disc_agent_r120.urdf
agent_start: [-3.447, -0.857]
object:
  shape: {box: [0.406, 0.135, 0.200]}
  start: [-3.057, 0.078, -1.578]
goal: {center: [3.019, -0.265], size: [0.300, 0.300], yaw: -0.370, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.106, 1.118, 0.4]}, pose: [-2.309, -0.616]}
  - {shape: {box: [0.106, 0.368, 0.4]}, pose: [-2.309, 0.321]}
  - {shape: {box: [0.106, 0.689, 0.4]}, pose: [-0.773, -0.831]}
  - {shape: {box: [0.106, 0.797, 0.4]}, pose: [-0.773, 0.107]}
  - {shape: {box: [0.106, 0.977, 0.4]}, pose: [0.973, -0.687]}
  - {shape: {box: [0.106, 0.509, 0.4]}, pose: [0.973, 0.251]}
  - {shape: {box: [0.106, 0.915, 0.4]}, pose: [2.649, -0.717]}
  - {shape: {box: [0.106, 0.570, 0.4]}, pose: [2.649, 0.220]}
  - {shape: {box: [0.566, 0.100, 0.4]}, pose: [-3.639, 0.455]}
  - {shape: {box: [0.710, 0.100, 0.4]}, pose: [-2.717, 0.455]}
  - {shape: {box: [0.357, 0.100, 0.4]}, pose: [-2.077, 0.455]}
  - {shape: {box: [0.789, 0.100, 0.4]}, pose: [-1.220, 0.455]}
  - {shape: {box: [0.235, 0.100, 0.4]}, pose: [-0.603, 0.455]}
  - {shape: {box: [1.121, 0.100, 0.4]}, pose: [0.359, 0.455]}
  - {shape: {box: [1.124, 0.100, 0.4]}, pose: [1.588, 0.455]}
  - {shape: {box: [0.162, 0.100, 0.4]}, pose: [2.515, 0.455]}
  - {shape: {box: [0.473, 0.100, 0.4]}, pose: [2.939, 0.455]}
  - {shape: {box: [0.463, 0.100, 0.4]}, pose: [3.691, 0.455]}
