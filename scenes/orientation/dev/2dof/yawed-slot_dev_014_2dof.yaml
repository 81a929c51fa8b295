# yawed-slot_dev_014: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.701 rad is 0.734 rad from the start yaw 0.033 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 27: agent_radius=0.180 shape=stick aspect=3 object=0.691x0.230 walls=4 clearance=0.050 gap=0.460 slot=0.290 wall_thickness=0.391 yaw=0.033 goal_yaw=-0.701 yaw_tolerance=0.200
name: yawed-slot_dev_014_2dof
bounds: [-5.747, -1.135, 5.747, 1.135]
robot: robots/disc_agent_r180.urdf
agent_start: [-4.376, -0.636]
object:
  shape: {box: [0.691, 0.230, 0.200]}
  start: [-4.380, -0.056, 0.033]
goal: {center: [5.281, -0.535], size: [0.300, 0.300], yaw: -0.701, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.391, 0.847, 0.4]}, pose: [-3.491, -0.712]}
  - {shape: {box: [0.391, 0.453, 0.4]}, pose: [-3.491, 0.229]}
  - {shape: {box: [0.391, 0.145, 0.4]}, pose: [-0.920, -1.062]}
  - {shape: {box: [0.391, 1.155, 0.4]}, pose: [-0.920, -0.123]}
  - {shape: {box: [0.391, 1.008, 0.4]}, pose: [1.391, -0.631]}
  - {shape: {box: [0.391, 0.292, 0.4]}, pose: [1.391, 0.309]}
  - {shape: {box: [0.391, 0.548, 0.4]}, pose: [3.831, -0.861]}
  - {shape: {box: [0.391, 0.752, 0.4]}, pose: [3.831, 0.079]}
  - {shape: {box: [1.523, 0.100, 0.4]}, pose: [-4.986, 0.405]}
  - {shape: {box: [0.077, 0.100, 0.4]}, pose: [-3.725, 0.405]}
  - {shape: {box: [0.560, 0.100, 0.4]}, pose: [-3.016, 0.405]}
  - {shape: {box: [1.160, 0.100, 0.4]}, pose: [-1.696, 0.405]}
  - {shape: {box: [0.731, 0.100, 0.4]}, pose: [-0.359, 0.405]}
  - {shape: {box: [0.729, 0.100, 0.4]}, pose: [0.831, 0.405]}
  - {shape: {box: [1.069, 0.100, 0.4]}, pose: [2.120, 0.405]}
  - {shape: {box: [0.521, 0.100, 0.4]}, pose: [3.375, 0.405]}
  - {shape: {box: [0.476, 0.100, 0.4]}, pose: [4.265, 0.405]}
  - {shape: {box: [0.784, 0.100, 0.4]}, pose: [5.355, 0.405]}
