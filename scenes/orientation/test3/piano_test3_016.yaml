# piano_test3_016: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000017: agent_radius=0.160 kind=bend bar=1.001x0.106 aspect=9.443 corridor=0.568 bend
# feasible by reference: reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 6103 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.651 m past it), where a bar at its start yaw (along x, 1.001 m long) overlaps the walls of the 0.568 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 6103 nodes expanded)
name: piano_test3_016
bounds: [-2.379, -0.434, 0.434, 2.250]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-1.989, 0.000]
object: {name: bar, shape: {box: [1.001, 0.106, 0.100]}, start: [-1.159, 0.211], mass: 0.3}
goal: {center: [0.000, 1.085], size: [0.548, 0.300]}
obstacles:
  - {shape: {box: [2.045, 0.100, 0.300]}, pose: [-1.307, -0.334]}
  - {shape: {box: [2.045, 0.100, 0.300]}, pose: [-1.307, 0.334]}
  - {shape: {box: [0.100, 0.568, 0.300]}, pose: [-2.279, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.334, -0.334]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.334, 0.334]}
  - {shape: {box: [0.768, 0.100, 0.300]}, pose: [0.000, -0.334]}
  - {shape: {box: [0.100, 0.768, 0.300]}, pose: [0.334, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.334, 0.334]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.334, 0.334]}
  - {shape: {box: [0.100, 1.816, 0.300]}, pose: [-0.334, 1.192]}
  - {shape: {box: [0.100, 1.816, 0.300]}, pose: [0.334, 1.192]}
  - {shape: {box: [0.768, 0.100, 0.300]}, pose: [0.000, 2.150]}
