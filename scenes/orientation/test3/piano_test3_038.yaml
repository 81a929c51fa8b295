# piano_test3_038: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000041: agent_radius=0.130 kind=bend bar=0.625x0.064 aspect=9.766 corridor=0.424 bend
# feasible by reference: reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 4159 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.463 m past it), where a bar at its start yaw (along x, 0.625 m long) overlaps the walls of the 0.424 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 4159 nodes expanded)
name: piano_test3_038
bounds: [-0.362, -1.603, 1.988, 0.362]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [1.628, -0.000]
object: {name: bar, shape: {box: [0.625, 0.064, 0.100]}, start: [1.015, -0.160], mass: 0.3}
goal: {center: [-0.000, -0.825], size: [0.404, 0.300]}
obstacles:
  - {shape: {box: [1.726, 0.100, 0.300]}, pose: [1.075, 0.262]}
  - {shape: {box: [1.726, 0.100, 0.300]}, pose: [1.075, -0.262]}
  - {shape: {box: [0.100, 0.424, 0.300]}, pose: [1.888, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.262, 0.262]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.262, -0.262]}
  - {shape: {box: [0.624, 0.100, 0.300]}, pose: [-0.000, 0.262]}
  - {shape: {box: [0.100, 0.624, 0.300]}, pose: [-0.262, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.262, -0.262]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.262, -0.262]}
  - {shape: {box: [0.100, 1.241, 0.300]}, pose: [0.262, -0.833]}
  - {shape: {box: [0.100, 1.241, 0.300]}, pose: [-0.262, -0.833]}
  - {shape: {box: [0.624, 0.100, 0.300]}, pose: [-0.000, -1.503]}
