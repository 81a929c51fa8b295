# piano_dev_010: orientation dev problem of `regrasp scenes --family piano --set dev`.
# piano seed 12: agent_radius=0.220 kind=bend bar=1.116x0.210 aspect=5.314 corridor=0.733 bend
# feasible by reference: reference: a way with grasp side+ middle, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 3655 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.709 m past it), where a bar at its start yaw (along x, 1.116 m long) overlaps the walls of the 0.733 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 3655 nodes expanded)
name: piano_dev_010
bounds: [-0.517, -2.307, 2.899, 0.517]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.449, -0.000]
object: {name: bar, shape: {box: [1.116, 0.210, 0.100]}, start: [1.501, -0.242], mass: 0.3}
goal: {center: [-0.000, -1.225], size: [0.713, 0.300]}
obstacles:
  - {shape: {box: [2.483, 0.100, 0.300]}, pose: [1.608, 0.417]}
  - {shape: {box: [2.483, 0.100, 0.300]}, pose: [1.608, -0.417]}
  - {shape: {box: [0.100, 0.733, 0.300]}, pose: [2.800, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.417, 0.417]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.417, -0.417]}
  - {shape: {box: [0.933, 0.100, 0.300]}, pose: [-0.000, 0.417]}
  - {shape: {box: [0.100, 0.933, 0.300]}, pose: [-0.417, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.417, -0.417]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.417, -0.417]}
  - {shape: {box: [0.100, 1.790, 0.300]}, pose: [0.417, -1.261]}
  - {shape: {box: [0.100, 1.790, 0.300]}, pose: [-0.417, -1.261]}
  - {shape: {box: [0.933, 0.100, 0.300]}, pose: [-0.000, -2.207]}
