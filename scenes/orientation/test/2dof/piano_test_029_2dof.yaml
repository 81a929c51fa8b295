# piano_test_029: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000034: agent_radius=0.180 kind=bend bar=1.010x0.121 aspect=8.347 corridor=0.628 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.655 m past it), where a bar at its start yaw (along x, 1.010 m long) overlaps the walls of the 0.628 m leg: no placement unturned is in the goal
name: piano_test_029_2dof
bounds: [-2.619, -0.464, 0.464, 2.352]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.209, 0.000]
object: {name: bar, shape: {box: [1.010, 0.121, 0.100]}, start: [-1.354, -0.234], mass: 0.3}
goal: {center: [0.000, 1.119], size: [0.608, 0.300]}
obstacles:
  - {shape: {box: [2.255, 0.100, 0.300]}, pose: [-1.442, -0.364]}
  - {shape: {box: [2.255, 0.100, 0.300]}, pose: [-1.442, 0.364]}
  - {shape: {box: [0.100, 0.628, 0.300]}, pose: [-2.519, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.364, -0.364]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.364, 0.364]}
  - {shape: {box: [0.828, 0.100, 0.300]}, pose: [0.000, -0.364]}
  - {shape: {box: [0.100, 0.828, 0.300]}, pose: [0.364, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.364, 0.364]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.364, 0.364]}
  - {shape: {box: [0.100, 1.888, 0.300]}, pose: [-0.364, 1.258]}
  - {shape: {box: [0.100, 1.888, 0.300]}, pose: [0.364, 1.258]}
  - {shape: {box: [0.828, 0.100, 0.300]}, pose: [0.000, 2.252]}
