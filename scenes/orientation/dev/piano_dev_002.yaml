# piano_dev_002: orientation dev problem of `regrasp scenes --family piano --set dev`.
# piano seed 2: agent_radius=0.150 kind=bend bar=1.097x0.142 aspect=7.725 corridor=0.553 bend
# feasible by reference: reference: a way with grasp side+ middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 3547 nodes expanded)
# needs a turn: the goal's centre band lies above the corner (y >= 0.698 m past it), where a bar at its start yaw (along x, 1.097 m long) overlaps the walls of the 0.553 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 3547 nodes expanded)
name: piano_dev_002
bounds: [-0.427, -2.254, 2.770, 0.427]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [2.390, -0.000]
object: {name: bar, shape: {box: [1.097, 0.142, 0.100]}, start: [1.521, -0.186], mass: 0.3}
goal: {center: [-0.000, -1.125], size: [0.533, 0.300]}
obstacles:
  - {shape: {box: [2.443, 0.100, 0.300]}, pose: [1.498, 0.327]}
  - {shape: {box: [2.443, 0.100, 0.300]}, pose: [1.498, -0.327]}
  - {shape: {box: [0.100, 0.553, 0.300]}, pose: [2.670, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.327, 0.327]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.327, -0.327]}
  - {shape: {box: [0.753, 0.100, 0.300]}, pose: [-0.000, 0.327]}
  - {shape: {box: [0.100, 0.753, 0.300]}, pose: [-0.327, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.327, -0.327]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.327, -0.327]}
  - {shape: {box: [0.100, 1.827, 0.300]}, pose: [0.327, -1.190]}
  - {shape: {box: [0.100, 1.827, 0.300]}, pose: [-0.327, -1.190]}
  - {shape: {box: [0.753, 0.100, 0.300]}, pose: [-0.000, -2.154]}
