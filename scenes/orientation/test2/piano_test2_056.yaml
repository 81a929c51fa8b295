# piano_test2_056: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000062: agent_radius=0.170 kind=bend bar=0.934x0.122 aspect=7.656 corridor=0.586 bend
# feasible by reference: reference: a way with grasp side- -0.25L, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 14416 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.617 m past it), where a bar at its start yaw (along x, 0.934 m long) overlaps the walls of the 0.586 m leg: no placement unturned is in the goal
# reference: a way with grasp side- -0.25L, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 14416 nodes expanded)
name: piano_test2_056
bounds: [-2.414, -2.073, 0.443, 0.443]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-2.014, -0.000]
object: {name: bar, shape: {box: [0.934, 0.122, 0.100]}, start: [-1.207, 0.212], mass: 0.3}
goal: {center: [0.000, -1.060], size: [0.566, 0.300]}
obstacles:
  - {shape: {box: [2.071, 0.100, 0.300]}, pose: [-1.329, 0.343]}
  - {shape: {box: [2.071, 0.100, 0.300]}, pose: [-1.329, -0.343]}
  - {shape: {box: [0.100, 0.586, 0.300]}, pose: [-2.314, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.343, 0.343]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.343, -0.343]}
  - {shape: {box: [0.786, 0.100, 0.300]}, pose: [0.000, 0.343]}
  - {shape: {box: [0.100, 0.786, 0.300]}, pose: [0.343, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.343, -0.343]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.343, -0.343]}
  - {shape: {box: [0.100, 1.630, 0.300]}, pose: [-0.343, -1.108]}
  - {shape: {box: [0.100, 1.630, 0.300]}, pose: [0.343, -1.108]}
  - {shape: {box: [0.786, 0.100, 0.300]}, pose: [0.000, -1.973]}
