# piano_test_056: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000063: agent_radius=0.100 kind=bend bar=0.602x0.125 aspect=4.816 corridor=0.460 bend
# feasible by reference: reference: a way with grasp side- middle, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 8246 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.451 m past it), where a bar at its start yaw (along x, 0.602 m long) overlaps the walls of the 0.460 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 8246 nodes expanded)
name: piano_test_056
bounds: [-1.965, -0.380, 0.380, 1.769]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-1.635, 0.000]
object: {name: bar, shape: {box: [0.602, 0.125, 0.100]}, start: [-1.064, 0.148], mass: 0.3}
goal: {center: [0.000, 0.831], size: [0.440, 0.300]}
obstacles:
  - {shape: {box: [1.685, 0.100, 0.300]}, pose: [-1.073, -0.280]}
  - {shape: {box: [1.685, 0.100, 0.300]}, pose: [-1.073, 0.280]}
  - {shape: {box: [0.100, 0.460, 0.300]}, pose: [-1.865, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.280, -0.280]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.280, 0.280]}
  - {shape: {box: [0.660, 0.100, 0.300]}, pose: [0.000, -0.280]}
  - {shape: {box: [0.100, 0.660, 0.300]}, pose: [0.280, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.280, 0.280]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.280, 0.280]}
  - {shape: {box: [0.100, 1.389, 0.300]}, pose: [-0.280, 0.925]}
  - {shape: {box: [0.100, 1.389, 0.300]}, pose: [0.280, 0.925]}
  - {shape: {box: [0.660, 0.100, 0.300]}, pose: [0.000, 1.669]}
