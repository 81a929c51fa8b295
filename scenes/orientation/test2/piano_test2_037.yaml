# piano_test2_037: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000041: agent_radius=0.200 kind=bend bar=1.181x0.138 aspect=8.558 corridor=0.692 bend
# feasible by reference: reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 8583 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.741 m past it), where a bar at its start yaw (along x, 1.181 m long) overlaps the walls of the 0.692 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 8583 nodes expanded)
name: piano_test2_037
bounds: [-2.740, -0.496, 0.496, 2.553]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.310, 0.000]
object: {name: bar, shape: {box: [1.181, 0.138, 0.100]}, start: [-1.350, 0.257], mass: 0.3}
goal: {center: [0.000, 1.237], size: [0.672, 0.300]}
obstacles:
  - {shape: {box: [2.344, 0.100, 0.300]}, pose: [-1.518, -0.396]}
  - {shape: {box: [2.344, 0.100, 0.300]}, pose: [-1.518, 0.396]}
  - {shape: {box: [0.100, 0.692, 0.300]}, pose: [-2.640, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.396, -0.396]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.396, 0.396]}
  - {shape: {box: [0.892, 0.100, 0.300]}, pose: [0.000, -0.396]}
  - {shape: {box: [0.100, 0.892, 0.300]}, pose: [0.396, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.396, 0.396]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.396, 0.396]}
  - {shape: {box: [0.100, 2.057, 0.300]}, pose: [-0.396, 1.375]}
  - {shape: {box: [0.100, 2.057, 0.300]}, pose: [0.396, 1.375]}
  - {shape: {box: [0.892, 0.100, 0.300]}, pose: [0.000, 2.453]}
