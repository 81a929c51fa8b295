# piano_test2_064: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000072: agent_radius=0.160 kind=bend bar=0.993x0.240 aspect=4.138 corridor=0.719 bend
# feasible by reference: reference: a way with grasp side- +0.25L, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 19094 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.647 m past it), where a bar at its start yaw (along x, 0.993 m long) overlaps the walls of the 0.719 m leg: no placement unturned is in the goal
# reference: a way with grasp side- +0.25L, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 19094 nodes expanded)
name: piano_test2_064
bounds: [-2.730, -2.172, 0.510, 0.510]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-2.340, -0.000]
object: {name: bar, shape: {box: [0.993, 0.240, 0.100]}, start: [-1.513, 0.220], mass: 0.3}
goal: {center: [0.000, -1.156], size: [0.699, 0.300]}
obstacles:
  - {shape: {box: [2.320, 0.100, 0.300]}, pose: [-1.520, 0.410]}
  - {shape: {box: [2.320, 0.100, 0.300]}, pose: [-1.520, -0.410]}
  - {shape: {box: [0.100, 0.719, 0.300]}, pose: [-2.630, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.410, 0.410]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.410, -0.410]}
  - {shape: {box: [0.919, 0.100, 0.300]}, pose: [0.000, 0.410]}
  - {shape: {box: [0.100, 0.919, 0.300]}, pose: [0.410, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.410, -0.410]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.410, -0.410]}
  - {shape: {box: [0.100, 1.662, 0.300]}, pose: [-0.410, -1.191]}
  - {shape: {box: [0.100, 1.662, 0.300]}, pose: [0.410, -1.191]}
  - {shape: {box: [0.919, 0.100, 0.300]}, pose: [0.000, -2.072]}
