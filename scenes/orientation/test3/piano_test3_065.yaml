# piano_test3_065: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000072: agent_radius=0.190 kind=bend bar=0.676x0.082 aspect=8.244 corridor=0.542 bend
# feasible by reference: reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 4082 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.488 m past it), where a bar at its start yaw (along x, 0.676 m long) overlaps the walls of the 0.542 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 4082 nodes expanded)
name: piano_test3_065
bounds: [-2.111, -1.723, 0.421, 0.421]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.691, -0.000]
object: {name: bar, shape: {box: [0.676, 0.082, 0.100]}, start: [-0.993, -0.210], mass: 0.3}
goal: {center: [0.000, -0.909], size: [0.522, 0.300]}
obstacles:
  - {shape: {box: [1.790, 0.100, 0.300]}, pose: [-1.166, 0.321]}
  - {shape: {box: [1.790, 0.100, 0.300]}, pose: [-1.166, -0.321]}
  - {shape: {box: [0.100, 0.542, 0.300]}, pose: [-2.011, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.321, 0.321]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.321, -0.321]}
  - {shape: {box: [0.742, 0.100, 0.300]}, pose: [0.000, 0.321]}
  - {shape: {box: [0.100, 0.742, 0.300]}, pose: [0.321, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.321, -0.321]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.321, -0.321]}
  - {shape: {box: [0.100, 1.302, 0.300]}, pose: [-0.321, -0.922]}
  - {shape: {box: [0.100, 1.302, 0.300]}, pose: [0.321, -0.922]}
  - {shape: {box: [0.742, 0.100, 0.300]}, pose: [0.000, -1.623]}
