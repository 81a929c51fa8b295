# piano_dev_001: orientation dev problem of `regrasp scenes --family piano --set dev`. The 2-DoF twin.
# piano seed 1: agent_radius=0.180 kind=room bar=0.807x0.125 aspect=6.456 corridor=0.630 room=1.304
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.554 m past it), where a bar at its start yaw (along x, 0.807 m long) overlaps the walls of the 0.630 m leg: no placement unturned is in the goal
name: piano_dev_001_2dof
bounds: [-2.570, -2.444, 0.802, 0.802]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.160, -0.000]
object: {name: bar, shape: {box: [0.807, 0.125, 0.100]}, start: [-1.407, -0.233], mass: 0.3}
goal: {center: [0.000, -1.356], size: [0.610, 0.300]}
obstacles:
  - {shape: {box: [1.868, 0.100, 0.300]}, pose: [-1.586, 0.365]}
  - {shape: {box: [1.868, 0.100, 0.300]}, pose: [-1.586, -0.365]}
  - {shape: {box: [0.100, 0.630, 0.300]}, pose: [-2.470, -0.000]}
  - {shape: {box: [0.100, 0.437, 0.300]}, pose: [-0.702, 0.534]}
  - {shape: {box: [0.100, 0.437, 0.300]}, pose: [-0.702, -0.534]}
  - {shape: {box: [1.504, 0.100, 0.300]}, pose: [0.000, 0.702]}
  - {shape: {box: [0.100, 1.504, 0.300]}, pose: [0.702, -0.000]}
  - {shape: {box: [0.437, 0.100, 0.300]}, pose: [-0.534, -0.702]}
  - {shape: {box: [0.437, 0.100, 0.300]}, pose: [0.534, -0.702]}
  - {shape: {box: [0.100, 1.642, 0.300]}, pose: [-0.365, -1.473]}
  - {shape: {box: [0.100, 1.642, 0.300]}, pose: [0.365, -1.473]}
  - {shape: {box: [0.830, 0.100, 0.300]}, pose: [0.000, -2.344]}
