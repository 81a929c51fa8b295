# piano_test_062: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000069: agent_radius=0.180 kind=bend bar=0.989x0.118 aspect=8.381 corridor=0.611 bend
# feasible by reference: reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 7611 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.645 m past it), where a bar at its start yaw (along x, 0.989 m long) overlaps the walls of the 0.611 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 7611 nodes expanded)
name: piano_test_062
bounds: [-2.580, -0.455, 0.455, 2.280]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-2.169, 0.000]
object: {name: bar, shape: {box: [0.989, 0.118, 0.100]}, start: [-1.325, 0.227], mass: 0.3}
goal: {center: [0.000, 1.100], size: [0.591, 0.300]}
obstacles:
  - {shape: {box: [2.224, 0.100, 0.300]}, pose: [-1.418, -0.356]}
  - {shape: {box: [2.224, 0.100, 0.300]}, pose: [-1.418, 0.356]}
  - {shape: {box: [0.100, 0.611, 0.300]}, pose: [-2.480, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.356, -0.356]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.356, 0.356]}
  - {shape: {box: [0.811, 0.100, 0.300]}, pose: [0.000, -0.356]}
  - {shape: {box: [0.100, 0.811, 0.300]}, pose: [0.356, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.356, 0.356]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.356, 0.356]}
  - {shape: {box: [0.100, 1.824, 0.300]}, pose: [-0.356, 1.218]}
  - {shape: {box: [0.100, 1.824, 0.300]}, pose: [0.356, 1.218]}
  - {shape: {box: [0.811, 0.100, 0.300]}, pose: [0.000, 2.180]}
