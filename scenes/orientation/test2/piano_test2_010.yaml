# piano_test2_010: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000013: agent_radius=0.250 kind=bend bar=1.034x0.176 aspect=5.875 corridor=0.787 bend
# feasible by reference: reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 9018 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.668 m past it), where a bar at its start yaw (along x, 1.034 m long) overlaps the walls of the 0.787 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 9018 nodes expanded)
name: piano_test2_010
bounds: [-2.909, -2.215, 0.544, 0.544]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-2.429, -0.000]
object: {name: bar, shape: {box: [1.034, 0.176, 0.100]}, start: [-1.492, -0.286], mass: 0.3}
goal: {center: [0.000, -1.211], size: [0.767, 0.300]}
obstacles:
  - {shape: {box: [2.465, 0.100, 0.300]}, pose: [-1.626, 0.444]}
  - {shape: {box: [2.465, 0.100, 0.300]}, pose: [-1.626, -0.444]}
  - {shape: {box: [0.100, 0.787, 0.300]}, pose: [-2.809, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.444, 0.444]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.444, -0.444]}
  - {shape: {box: [0.987, 0.100, 0.300]}, pose: [0.000, 0.444]}
  - {shape: {box: [0.100, 0.987, 0.300]}, pose: [0.444, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.444, -0.444]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.444, -0.444]}
  - {shape: {box: [0.100, 1.671, 0.300]}, pose: [-0.444, -1.229]}
  - {shape: {box: [0.100, 1.671, 0.300]}, pose: [0.444, -1.229]}
  - {shape: {box: [0.987, 0.100, 0.300]}, pose: [0.000, -2.115]}
