# piano_test_035: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000040: agent_radius=0.220 kind=bend bar=0.916x0.168 aspect=5.452 corridor=0.716 bend
# feasible by reference: reference: a way with grasp side- +0.25L, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 11557 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.608 m past it), where a bar at its start yaw (along x, 0.916 m long) overlaps the walls of the 0.716 m leg: no placement unturned is in the goal
# reference: a way with grasp side- +0.25L, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 11557 nodes expanded)
name: piano_test_035
bounds: [-0.508, -2.378, 2.464, 0.508]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.014, -0.000]
object: {name: bar, shape: {box: [0.916, 0.168, 0.100]}, start: [1.166, 0.254], mass: 0.3}
goal: {center: [-0.000, -1.116], size: [0.696, 0.300]}
obstacles:
  - {shape: {box: [2.056, 0.100, 0.300]}, pose: [1.386, 0.408]}
  - {shape: {box: [2.056, 0.100, 0.300]}, pose: [1.386, -0.408]}
  - {shape: {box: [0.100, 0.716, 0.300]}, pose: [2.364, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.408, 0.408]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.408, -0.408]}
  - {shape: {box: [0.916, 0.100, 0.300]}, pose: [-0.000, 0.408]}
  - {shape: {box: [0.100, 0.916, 0.300]}, pose: [-0.408, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.408, -0.408]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.408, -0.408]}
  - {shape: {box: [0.100, 1.870, 0.300]}, pose: [0.408, -1.293]}
  - {shape: {box: [0.100, 1.870, 0.300]}, pose: [-0.408, -1.293]}
  - {shape: {box: [0.916, 0.100, 0.300]}, pose: [-0.000, -2.278]}
