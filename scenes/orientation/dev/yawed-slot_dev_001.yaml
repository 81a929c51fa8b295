# yawed-slot_dev_001: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 93 yaw step(s) of 2.5 deg (grid 0.020 m, 3244691 nodes expanded)
# needs a turn: the goal yaw -0.630 rad is 2.860 rad from the start yaw 2.793 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1: agent_radius=0.230 shape=stick aspect=2 object=0.589x0.295 walls=3 clearance=0.020 gap=0.500 slot=0.355 wall_thickness=0.289 yaw=2.793 goal_yaw=-0.630 yaw_tolerance=0.200
name: yawed-slot_dev_001
bounds: [-4.659, -1.515, 4.659, 1.515]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-3.485, -0.286]
object:
  shape: {box: [0.589, 0.295, 0.200]}
  start: [-3.579, -0.709, 2.793]
goal: {center: [3.931, -0.095], size: [0.300, 0.300], yaw: -0.630, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.289, 1.331, 0.4]}, pose: [-2.414, -0.849]}
  - {shape: {box: [0.289, 0.534, 0.4]}, pose: [-2.414, 0.438]}
  - {shape: {box: [0.289, 0.835, 0.4]}, pose: [-0.205, -1.097]}
  - {shape: {box: [0.289, 1.030, 0.4]}, pose: [-0.205, 0.190]}
  - {shape: {box: [0.289, 1.454, 0.4]}, pose: [2.334, -0.788]}
  - {shape: {box: [0.289, 0.412, 0.4]}, pose: [2.334, 0.499]}
  - {shape: {box: [1.406, 0.100, 0.4]}, pose: [-3.956, 0.655]}
  - {shape: {box: [0.194, 0.100, 0.4]}, pose: [-2.655, 0.655]}
  - {shape: {box: [0.468, 0.100, 0.4]}, pose: [-2.035, 0.655]}
  - {shape: {box: [0.952, 0.100, 0.4]}, pose: [-0.825, 0.655]}
  - {shape: {box: [0.588, 0.100, 0.4]}, pose: [0.233, 0.655]}
  - {shape: {box: [1.162, 0.100, 0.4]}, pose: [1.608, 0.655]}
  - {shape: {box: [1.279, 0.100, 0.4]}, pose: [3.118, 0.655]}
  - {shape: {box: [0.401, 0.100, 0.4]}, pose: [4.458, 0.655]}
