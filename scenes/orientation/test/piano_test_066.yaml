# piano_test_066: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000074: agent_radius=0.170 kind=bend bar=0.935x0.109 aspect=8.578 corridor=0.594 bend
# feasible by reference: reference: a way with grasp side- +0.25L, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 12638 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.618 m past it), where a bar at its start yaw (along x, 0.935 m long) overlaps the walls of the 0.594 m leg: no placement unturned is in the goal
# reference: a way with grasp side- +0.25L, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 12638 nodes expanded)
name: piano_test_066
bounds: [-0.447, -2.319, 2.572, 0.447]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [2.172, -0.000]
object: {name: bar, shape: {box: [0.935, 0.109, 0.100]}, start: [1.365, 0.223], mass: 0.3}
goal: {center: [-0.000, -1.065], size: [0.574, 0.300]}
obstacles:
  - {shape: {box: [2.225, 0.100, 0.300]}, pose: [1.410, 0.347]}
  - {shape: {box: [2.225, 0.100, 0.300]}, pose: [1.410, -0.347]}
  - {shape: {box: [0.100, 0.594, 0.300]}, pose: [2.472, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.347, 0.347]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.347, -0.347]}
  - {shape: {box: [0.794, 0.100, 0.300]}, pose: [-0.000, 0.347]}
  - {shape: {box: [0.100, 0.794, 0.300]}, pose: [-0.347, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.347, -0.347]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.347, -0.347]}
  - {shape: {box: [0.100, 1.872, 0.300]}, pose: [0.347, -1.233]}
  - {shape: {box: [0.100, 1.872, 0.300]}, pose: [-0.347, -1.233]}
  - {shape: {box: [0.794, 0.100, 0.300]}, pose: [-0.000, -2.219]}
