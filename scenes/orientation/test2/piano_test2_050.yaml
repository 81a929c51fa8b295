# piano_test2_050: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000056: agent_radius=0.140 kind=bend bar=0.807x0.151 aspect=5.344 corridor=0.562 bend
# feasible by reference: reference: a way with grasp side- +0.25L, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 11856 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.554 m past it), where a bar at its start yaw (along x, 0.807 m long) overlaps the walls of the 0.562 m leg: no placement unturned is in the goal
# reference: a way with grasp side- +0.25L, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 11856 nodes expanded)
name: piano_test2_050
bounds: [-2.177, -1.845, 0.431, 0.431]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.807, -0.000]
object: {name: bar, shape: {box: [0.807, 0.151, 0.100]}, start: [-1.094, 0.186], mass: 0.3}
goal: {center: [0.000, -0.985], size: [0.542, 0.300]}
obstacles:
  - {shape: {box: [1.846, 0.100, 0.300]}, pose: [-1.204, 0.331]}
  - {shape: {box: [1.846, 0.100, 0.300]}, pose: [-1.204, -0.331]}
  - {shape: {box: [0.100, 0.562, 0.300]}, pose: [-2.077, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.331, 0.331]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.331, -0.331]}
  - {shape: {box: [0.762, 0.100, 0.300]}, pose: [0.000, 0.331]}
  - {shape: {box: [0.100, 0.762, 0.300]}, pose: [0.331, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.331, -0.331]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.331, -0.331]}
  - {shape: {box: [0.100, 1.414, 0.300]}, pose: [-0.331, -0.988]}
  - {shape: {box: [0.100, 1.414, 0.300]}, pose: [0.331, -0.988]}
  - {shape: {box: [0.762, 0.100, 0.300]}, pose: [0.000, -1.745]}
