# piano_test2_012: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000016: agent_radius=0.150 kind=bend bar=0.822x0.171 aspect=4.807 corridor=0.560 bend
# feasible by reference: reference: a way with grasp side+ middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 3347 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.561 m past it), where a bar at its start yaw (along x, 0.822 m long) overlaps the walls of the 0.560 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 3347 nodes expanded)
name: piano_test2_012
bounds: [-2.474, -2.240, 0.430, 0.430]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-2.094, -0.000]
object: {name: bar, shape: {box: [0.822, 0.171, 0.100]}, start: [-1.363, -0.175], mass: 0.3}
goal: {center: [0.000, -0.991], size: [0.540, 0.300]}
obstacles:
  - {shape: {box: [2.144, 0.100, 0.300]}, pose: [-1.352, 0.330]}
  - {shape: {box: [2.144, 0.100, 0.300]}, pose: [-1.352, -0.330]}
  - {shape: {box: [0.100, 0.560, 0.300]}, pose: [-2.374, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.330, 0.330]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.330, -0.330]}
  - {shape: {box: [0.760, 0.100, 0.300]}, pose: [0.000, 0.330]}
  - {shape: {box: [0.100, 0.760, 0.300]}, pose: [0.330, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.330, -0.330]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.330, -0.330]}
  - {shape: {box: [0.100, 1.810, 0.300]}, pose: [-0.330, -1.185]}
  - {shape: {box: [0.100, 1.810, 0.300]}, pose: [0.330, -1.185]}
  - {shape: {box: [0.760, 0.100, 0.300]}, pose: [0.000, -2.140]}
