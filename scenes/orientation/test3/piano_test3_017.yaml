# piano_test3_017: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000018: agent_radius=0.250 kind=bend bar=0.967x0.233 aspect=4.150 corridor=0.854 bend
# feasible by reference: reference: a way with grasp side+ +0.25L, 20 yaw step(s) of 2.5 deg (grid 0.020 m, 22540 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.634 m past it), where a bar at its start yaw (along x, 0.967 m long) overlaps the walls of the 0.854 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ +0.25L, 20 yaw step(s) of 2.5 deg (grid 0.020 m, 22540 nodes expanded)
name: piano_test3_017
bounds: [-3.041, -0.577, 0.577, 2.486]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-2.561, 0.000]
object: {name: bar, shape: {box: [0.967, 0.233, 0.100]}, start: [-1.658, -0.291], mass: 0.3}
goal: {center: [0.000, 1.211], size: [0.834, 0.300]}
obstacles:
  - {shape: {box: [2.564, 0.100, 0.300]}, pose: [-1.709, -0.477]}
  - {shape: {box: [2.564, 0.100, 0.300]}, pose: [-1.709, 0.477]}
  - {shape: {box: [0.100, 0.854, 0.300]}, pose: [-2.941, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.477, -0.477]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.477, 0.477]}
  - {shape: {box: [1.054, 0.100, 0.300]}, pose: [0.000, -0.477]}
  - {shape: {box: [0.100, 1.054, 0.300]}, pose: [0.477, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.477, 0.477]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.477, 0.477]}
  - {shape: {box: [0.100, 1.909, 0.300]}, pose: [-0.477, 1.382]}
  - {shape: {box: [0.100, 1.909, 0.300]}, pose: [0.477, 1.382]}
  - {shape: {box: [1.054, 0.100, 0.300]}, pose: [0.000, 2.386]}
