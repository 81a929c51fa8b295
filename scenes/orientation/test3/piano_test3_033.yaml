# piano_test3_033: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000036: agent_radius=0.220 kind=bend bar=0.871x0.185 aspect=4.708 corridor=0.759 bend
# feasible by reference: reference: a way with grasp side+ +0.25L, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 21948 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.585 m past it), where a bar at its start yaw (along x, 0.871 m long) overlaps the walls of the 0.759 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ +0.25L, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 21948 nodes expanded)
name: piano_test3_033
bounds: [-0.530, -0.530, 2.373, 2.273]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [1.922, 0.000]
object: {name: bar, shape: {box: [0.871, 0.185, 0.100]}, start: [1.097, -0.267], mass: 0.3}
goal: {center: [-0.000, 1.115], size: [0.739, 0.300]}
obstacles:
  - {shape: {box: [1.943, 0.100, 0.300]}, pose: [1.351, -0.430]}
  - {shape: {box: [1.943, 0.100, 0.300]}, pose: [1.351, 0.430]}
  - {shape: {box: [0.100, 0.759, 0.300]}, pose: [2.273, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.430, -0.430]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.430, 0.430]}
  - {shape: {box: [0.959, 0.100, 0.300]}, pose: [-0.000, -0.430]}
  - {shape: {box: [0.100, 0.959, 0.300]}, pose: [-0.430, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.430, 0.430]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.430, 0.430]}
  - {shape: {box: [0.100, 1.743, 0.300]}, pose: [0.430, 1.251]}
  - {shape: {box: [0.100, 1.743, 0.300]}, pose: [-0.430, 1.251]}
  - {shape: {box: [0.959, 0.100, 0.300]}, pose: [-0.000, 2.173]}
