# piano_test3_029: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000032: agent_radius=0.210 kind=bend bar=1.180x0.258 aspect=4.574 corridor=0.822 bend
# feasible by reference: reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 9541 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.740 m past it), where a bar at its start yaw (along x, 1.180 m long) overlaps the walls of the 0.822 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 9541 nodes expanded)
name: piano_test3_029
bounds: [-0.561, -0.561, 2.995, 2.574]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [2.555, 0.000]
object: {name: bar, shape: {box: [1.180, 0.258, 0.100]}, start: [1.585, 0.262], mass: 0.3}
goal: {center: [-0.000, 1.301], size: [0.802, 0.300]}
obstacles:
  - {shape: {box: [2.534, 0.100, 0.300]}, pose: [1.678, -0.461]}
  - {shape: {box: [2.534, 0.100, 0.300]}, pose: [1.678, 0.461]}
  - {shape: {box: [0.100, 0.822, 0.300]}, pose: [2.895, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.461, -0.461]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.461, 0.461]}
  - {shape: {box: [1.022, 0.100, 0.300]}, pose: [-0.000, -0.461]}
  - {shape: {box: [0.100, 1.022, 0.300]}, pose: [-0.461, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.461, 0.461]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.461, 0.461]}
  - {shape: {box: [0.100, 2.013, 0.300]}, pose: [0.461, 1.418]}
  - {shape: {box: [0.100, 2.013, 0.300]}, pose: [-0.461, 1.418]}
  - {shape: {box: [1.022, 0.100, 0.300]}, pose: [-0.000, 2.474]}
