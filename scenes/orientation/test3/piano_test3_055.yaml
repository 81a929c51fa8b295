# piano_test3_055: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000060: agent_radius=0.250 kind=bend bar=0.943x0.100 aspect=9.430 corridor=0.757 bend
# feasible by reference: reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 14775 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.621 m past it), where a bar at its start yaw (along x, 0.943 m long) overlaps the walls of the 0.757 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 14775 nodes expanded)
name: piano_test3_055
bounds: [-0.529, -2.253, 2.854, 0.529]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [2.374, -0.000]
object: {name: bar, shape: {box: [0.943, 0.100, 0.100]}, start: [1.482, -0.309], mass: 0.3}
goal: {center: [-0.000, -1.150], size: [0.737, 0.300]}
obstacles:
  - {shape: {box: [2.425, 0.100, 0.300]}, pose: [1.591, 0.429]}
  - {shape: {box: [2.425, 0.100, 0.300]}, pose: [1.591, -0.429]}
  - {shape: {box: [0.100, 0.757, 0.300]}, pose: [2.754, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.429, 0.429]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.429, -0.429]}
  - {shape: {box: [0.957, 0.100, 0.300]}, pose: [-0.000, 0.429]}
  - {shape: {box: [0.100, 0.957, 0.300]}, pose: [-0.429, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.429, -0.429]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.429, -0.429]}
  - {shape: {box: [0.100, 1.724, 0.300]}, pose: [0.429, -1.241]}
  - {shape: {box: [0.100, 1.724, 0.300]}, pose: [-0.429, -1.241]}
  - {shape: {box: [0.957, 0.100, 0.300]}, pose: [-0.000, -2.153]}
