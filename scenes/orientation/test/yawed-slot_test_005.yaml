# yawed-slot_test_005: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 51 yaw step(s) of 2.5 deg (grid 0.020 m, 1846370 nodes expanded)
# needs a turn: the goal yaw 1.895 rad is 2.212 rad from the start yaw -2.176 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000018: agent_radius=0.120 shape=stick aspect=5 object=0.413x0.083 walls=4 clearance=0.029 gap=0.298 slot=0.143 wall_thickness=0.113 yaw=-2.176 goal_yaw=1.895 yaw_tolerance=0.200
name: yawed-slot_test_005
bounds: [-4.066, -0.950, 4.066, 0.950]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-3.787, -0.122]
object:
  shape: {box: [0.413, 0.083, 0.200]}
  start: [-2.977, 0.236, -2.176]
goal: {center: [3.186, -0.225], size: [0.300, 0.300], yaw: 1.895, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.113, 0.483, 0.4]}, pose: [-2.449, -0.709]}
  - {shape: {box: [0.113, 0.795, 0.4]}, pose: [-2.449, 0.073]}
  - {shape: {box: [0.113, 0.828, 0.4]}, pose: [-0.756, -0.536]}
  - {shape: {box: [0.113, 0.450, 0.4]}, pose: [-0.756, 0.245]}
  - {shape: {box: [0.113, 0.219, 0.4]}, pose: [0.987, -0.840]}
  - {shape: {box: [0.113, 1.058, 0.4]}, pose: [0.987, -0.059]}
  - {shape: {box: [0.113, 0.876, 0.4]}, pose: [2.619, -0.512]}
  - {shape: {box: [0.113, 0.401, 0.4]}, pose: [2.619, 0.270]}
  - {shape: {box: [0.973, 0.100, 0.4]}, pose: [-3.579, 0.420]}
  - {shape: {box: [0.289, 0.100, 0.4]}, pose: [-2.651, 0.420]}
  - {shape: {box: [0.737, 0.100, 0.4]}, pose: [-2.024, 0.420]}
  - {shape: {box: [0.545, 0.100, 0.4]}, pose: [-1.085, 0.420]}
  - {shape: {box: [1.249, 0.100, 0.4]}, pose: [-0.075, 0.420]}
  - {shape: {box: [0.083, 0.100, 0.4]}, pose: [0.889, 0.420]}
  - {shape: {box: [0.333, 0.100, 0.4]}, pose: [1.210, 0.420]}
  - {shape: {box: [0.889, 0.100, 0.4]}, pose: [2.119, 0.420]}
  - {shape: {box: [0.757, 0.100, 0.4]}, pose: [3.054, 0.420]}
  - {shape: {box: [0.335, 0.100, 0.4]}, pose: [3.898, 0.420]}
