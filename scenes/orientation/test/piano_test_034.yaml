# piano_test_034: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000039: agent_radius=0.120 kind=bend bar=0.856x0.114 aspect=7.509 corridor=0.512 bend
# feasible by reference: reference: a way with grasp side- middle, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 7340 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.578 m past it), where a bar at its start yaw (along x, 0.856 m long) overlaps the walls of the 0.512 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 7340 nodes expanded)
name: piano_test_034
bounds: [-2.067, -0.406, 0.406, 2.070]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.717, 0.000]
object: {name: bar, shape: {box: [0.856, 0.114, 0.100]}, start: [-0.999, 0.179], mass: 0.3}
goal: {center: [0.000, 0.984], size: [0.492, 0.300]}
obstacles:
  - {shape: {box: [1.761, 0.100, 0.300]}, pose: [-1.136, -0.306]}
  - {shape: {box: [1.761, 0.100, 0.300]}, pose: [-1.136, 0.306]}
  - {shape: {box: [0.100, 0.512, 0.300]}, pose: [-1.967, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.306, -0.306]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.306, 0.306]}
  - {shape: {box: [0.712, 0.100, 0.300]}, pose: [0.000, -0.306]}
  - {shape: {box: [0.100, 0.712, 0.300]}, pose: [0.306, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.306, 0.306]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.306, 0.306]}
  - {shape: {box: [0.100, 1.664, 0.300]}, pose: [-0.306, 1.088]}
  - {shape: {box: [0.100, 1.664, 0.300]}, pose: [0.306, 1.088]}
  - {shape: {box: [0.712, 0.100, 0.300]}, pose: [0.000, 1.970]}
