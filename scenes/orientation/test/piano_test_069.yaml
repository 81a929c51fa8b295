# piano_test_069: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000077: agent_radius=0.200 kind=bend bar=0.786x0.125 aspect=6.288 corridor=0.646 bend
# feasible by reference: reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 7930 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.543 m past it), where a bar at its start yaw (along x, 0.786 m long) overlaps the walls of the 0.646 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 7930 nodes expanded)
name: piano_test_069
bounds: [-0.473, -1.908, 2.215, 0.473]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [1.785, -0.000]
object: {name: bar, shape: {box: [0.786, 0.125, 0.100]}, start: [1.022, -0.241], mass: 0.3}
goal: {center: [-0.000, -1.016], size: [0.626, 0.300]}
obstacles:
  - {shape: {box: [1.842, 0.100, 0.300]}, pose: [1.244, 0.373]}
  - {shape: {box: [1.842, 0.100, 0.300]}, pose: [1.244, -0.373]}
  - {shape: {box: [0.100, 0.646, 0.300]}, pose: [2.115, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.373, 0.373]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.373, -0.373]}
  - {shape: {box: [0.846, 0.100, 0.300]}, pose: [-0.000, 0.373]}
  - {shape: {box: [0.100, 0.846, 0.300]}, pose: [-0.373, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.373, -0.373]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.373, -0.373]}
  - {shape: {box: [0.100, 1.435, 0.300]}, pose: [0.373, -1.041]}
  - {shape: {box: [0.100, 1.435, 0.300]}, pose: [-0.373, -1.041]}
  - {shape: {box: [0.846, 0.100, 0.300]}, pose: [-0.000, -1.808]}
