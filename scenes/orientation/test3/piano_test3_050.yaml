# piano_test3_050: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000055: agent_radius=0.190 kind=bend bar=0.718x0.072 aspect=9.972 corridor=0.582 bend
# feasible by reference: reference: a way with grasp side+ +0.25L, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 16960 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.509 m past it), where a bar at its start yaw (along x, 0.718 m long) overlaps the walls of the 0.582 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ +0.25L, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 16960 nodes expanded)
name: piano_test3_050
bounds: [-2.139, -0.441, 0.441, 1.924]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.719, 0.000]
object: {name: bar, shape: {box: [0.718, 0.072, 0.100]}, start: [-1.000, -0.235], mass: 0.3}
goal: {center: [0.000, 0.950], size: [0.562, 0.300]}
obstacles:
  - {shape: {box: [1.798, 0.100, 0.300]}, pose: [-1.190, -0.341]}
  - {shape: {box: [1.798, 0.100, 0.300]}, pose: [-1.190, 0.341]}
  - {shape: {box: [0.100, 0.582, 0.300]}, pose: [-2.039, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.341, -0.341]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.341, 0.341]}
  - {shape: {box: [0.782, 0.100, 0.300]}, pose: [0.000, -0.341]}
  - {shape: {box: [0.100, 0.782, 0.300]}, pose: [0.341, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.341, 0.341]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.341, 0.341]}
  - {shape: {box: [0.100, 1.483, 0.300]}, pose: [-0.341, 1.033]}
  - {shape: {box: [0.100, 1.483, 0.300]}, pose: [0.341, 1.033]}
  - {shape: {box: [0.782, 0.100, 0.300]}, pose: [0.000, 1.824]}
