# piano_test3_057: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000062: agent_radius=0.150 kind=bend bar=0.909x0.108 aspect=8.417 corridor=0.544 bend
# feasible by reference: reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 5977 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.605 m past it), where a bar at its start yaw (along x, 0.909 m long) overlaps the walls of the 0.544 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 5977 nodes expanded)
name: piano_test3_057
bounds: [-0.422, -2.284, 2.157, 0.422]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [1.777, -0.000]
object: {name: bar, shape: {box: [0.909, 0.108, 0.100]}, start: [1.003, -0.198], mass: 0.3}
goal: {center: [-0.000, -1.027], size: [0.524, 0.300]}
obstacles:
  - {shape: {box: [1.835, 0.100, 0.300]}, pose: [1.190, 0.322]}
  - {shape: {box: [1.835, 0.100, 0.300]}, pose: [1.190, -0.322]}
  - {shape: {box: [0.100, 0.544, 0.300]}, pose: [2.057, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.322, 0.322]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.322, -0.322]}
  - {shape: {box: [0.744, 0.100, 0.300]}, pose: [-0.000, 0.322]}
  - {shape: {box: [0.100, 0.744, 0.300]}, pose: [-0.322, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.322, -0.322]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.322, -0.322]}
  - {shape: {box: [0.100, 1.862, 0.300]}, pose: [0.322, -1.203]}
  - {shape: {box: [0.100, 1.862, 0.300]}, pose: [-0.322, -1.203]}
  - {shape: {box: [0.744, 0.100, 0.300]}, pose: [-0.000, -2.184]}
