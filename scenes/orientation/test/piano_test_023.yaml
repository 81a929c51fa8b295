# piano_test_023: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000027: agent_radius=0.250 kind=bend bar=1.195x0.228 aspect=5.241 corridor=0.872 bend
# feasible by reference: reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 11607 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.748 m past it), where a bar at its start yaw (along x, 1.195 m long) overlaps the walls of the 0.872 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 11607 nodes expanded)
name: piano_test_023
bounds: [-3.121, -0.586, 0.586, 2.604]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-2.641, 0.000]
object: {name: bar, shape: {box: [1.195, 0.228, 0.100]}, start: [-1.624, 0.302], mass: 0.3}
goal: {center: [0.000, 1.334], size: [0.852, 0.300]}
obstacles:
  - {shape: {box: [2.635, 0.100, 0.300]}, pose: [-1.754, -0.486]}
  - {shape: {box: [2.635, 0.100, 0.300]}, pose: [-1.754, 0.486]}
  - {shape: {box: [0.100, 0.872, 0.300]}, pose: [-3.021, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.486, -0.486]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.486, 0.486]}
  - {shape: {box: [1.072, 0.100, 0.300]}, pose: [0.000, -0.486]}
  - {shape: {box: [0.100, 1.072, 0.300]}, pose: [0.486, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.486, 0.486]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.486, 0.486]}
  - {shape: {box: [0.100, 2.018, 0.300]}, pose: [-0.486, 1.445]}
  - {shape: {box: [0.100, 2.018, 0.300]}, pose: [0.486, 1.445]}
  - {shape: {box: [1.072, 0.100, 0.300]}, pose: [0.000, 2.504]}
