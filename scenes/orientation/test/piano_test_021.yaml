# piano_test_021: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000024: agent_radius=0.110 kind=bend bar=0.782x0.103 aspect=7.592 corridor=0.471 bend
# feasible by reference: reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 6413 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.542 m past it), where a bar at its start yaw (along x, 0.782 m long) overlaps the walls of the 0.471 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 6413 nodes expanded)
name: piano_test_021
bounds: [-0.386, -1.922, 2.149, 0.386]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [1.810, -0.000]
object: {name: bar, shape: {box: [0.782, 0.103, 0.100]}, start: [1.139, -0.164], mass: 0.3}
goal: {center: [-0.000, -0.927], size: [0.451, 0.300]}
obstacles:
  - {shape: {box: [1.864, 0.100, 0.300]}, pose: [1.168, 0.286]}
  - {shape: {box: [1.864, 0.100, 0.300]}, pose: [1.168, -0.286]}
  - {shape: {box: [0.100, 0.471, 0.300]}, pose: [2.050, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.286, 0.286]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.286, -0.286]}
  - {shape: {box: [0.671, 0.100, 0.300]}, pose: [-0.000, 0.286]}
  - {shape: {box: [0.100, 0.671, 0.300]}, pose: [-0.286, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.286, -0.286]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.286, -0.286]}
  - {shape: {box: [0.100, 1.536, 0.300]}, pose: [0.286, -1.004]}
  - {shape: {box: [0.100, 1.536, 0.300]}, pose: [-0.286, -1.004]}
  - {shape: {box: [0.671, 0.100, 0.300]}, pose: [-0.000, -1.822]}
