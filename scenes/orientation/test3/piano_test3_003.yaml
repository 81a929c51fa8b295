# piano_test3_003: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000004: agent_radius=0.120 kind=bend bar=0.856x0.110 aspect=7.782 corridor=0.504 bend
# feasible by reference: reference: a way with grasp side- +0.25L, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 12268 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.578 m past it), where a bar at its start yaw (along x, 0.856 m long) overlaps the walls of the 0.504 m leg: no placement unturned is in the goal
# reference: a way with grasp side- +0.25L, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 12268 nodes expanded)
name: piano_test3_003
bounds: [-2.267, -2.011, 0.402, 0.402]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.917, -0.000]
object: {name: bar, shape: {box: [0.856, 0.110, 0.100]}, start: [-1.199, 0.177], mass: 0.3}
goal: {center: [0.000, -0.980], size: [0.484, 0.300]}
obstacles:
  - {shape: {box: [1.965, 0.100, 0.300]}, pose: [-1.235, 0.302]}
  - {shape: {box: [1.965, 0.100, 0.300]}, pose: [-1.235, -0.302]}
  - {shape: {box: [0.100, 0.504, 0.300]}, pose: [-2.167, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.302, 0.302]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.302, -0.302]}
  - {shape: {box: [0.704, 0.100, 0.300]}, pose: [0.000, 0.302]}
  - {shape: {box: [0.100, 0.704, 0.300]}, pose: [0.302, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.302, -0.302]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.302, -0.302]}
  - {shape: {box: [0.100, 1.609, 0.300]}, pose: [-0.302, -1.057]}
  - {shape: {box: [0.100, 1.609, 0.300]}, pose: [0.302, -1.057]}
  - {shape: {box: [0.704, 0.100, 0.300]}, pose: [0.000, -1.911]}
