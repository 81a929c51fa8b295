# piano_test3_043: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000047: agent_radius=0.120 kind=bend bar=0.747x0.081 aspect=9.222 corridor=0.402 bend
# feasible by reference: reference: a way with grasp side- middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1720 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.524 m past it), where a bar at its start yaw (along x, 0.747 m long) overlaps the walls of the 0.402 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1720 nodes expanded)
name: piano_test3_043
bounds: [-0.351, -0.351, 2.177, 1.991]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [1.827, 0.000]
object: {name: bar, shape: {box: [0.747, 0.081, 0.100]}, start: [1.164, 0.141], mass: 0.3}
goal: {center: [-0.000, 0.875], size: [0.382, 0.300]}
obstacles:
  - {shape: {box: [1.926, 0.100, 0.300]}, pose: [1.164, -0.251]}
  - {shape: {box: [1.926, 0.100, 0.300]}, pose: [1.164, 0.251]}
  - {shape: {box: [0.100, 0.402, 0.300]}, pose: [2.077, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.251, -0.251]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.251, 0.251]}
  - {shape: {box: [0.602, 0.100, 0.300]}, pose: [-0.000, -0.251]}
  - {shape: {box: [0.100, 0.602, 0.300]}, pose: [-0.251, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.251, 0.251]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.251, 0.251]}
  - {shape: {box: [0.100, 1.640, 0.300]}, pose: [0.251, 1.021]}
  - {shape: {box: [0.100, 1.640, 0.300]}, pose: [-0.251, 1.021]}
  - {shape: {box: [0.602, 0.100, 0.300]}, pose: [-0.000, 1.891]}
