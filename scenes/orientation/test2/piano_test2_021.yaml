# piano_test2_021: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000025: agent_radius=0.130 kind=bend bar=0.737x0.141 aspect=5.227 corridor=0.545 bend
# feasible by reference: reference: a way with grasp side+ +0.25L, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 13623 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.518 m past it), where a bar at its start yaw (along x, 0.737 m long) overlaps the walls of the 0.545 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ +0.25L, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 13623 nodes expanded)
name: piano_test2_021
bounds: [-1.961, -0.423, 0.423, 1.803]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-1.600, 0.000]
object: {name: bar, shape: {box: [0.737, 0.141, 0.100]}, start: [-0.932, -0.182], mass: 0.3}
goal: {center: [0.000, 0.941], size: [0.525, 0.300]}
obstacles:
  - {shape: {box: [1.638, 0.100, 0.300]}, pose: [-1.092, -0.323]}
  - {shape: {box: [1.638, 0.100, 0.300]}, pose: [-1.092, 0.323]}
  - {shape: {box: [0.100, 0.545, 0.300]}, pose: [-1.861, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.323, -0.323]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.323, 0.323]}
  - {shape: {box: [0.745, 0.100, 0.300]}, pose: [0.000, -0.323]}
  - {shape: {box: [0.100, 0.745, 0.300]}, pose: [0.323, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.323, 0.323]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.323, 0.323]}
  - {shape: {box: [0.100, 1.380, 0.300]}, pose: [-0.323, 0.962]}
  - {shape: {box: [0.100, 1.380, 0.300]}, pose: [0.323, 0.962]}
  - {shape: {box: [0.745, 0.100, 0.300]}, pose: [0.000, 1.703]}
