# piano_test3_035: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000038: agent_radius=0.230 kind=room bar=1.097x0.167 aspect=6.569 corridor=0.737 room=1.524
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.699 m past it), where a bar at its start yaw (along x, 1.097 m long) overlaps the walls of the 0.737 m leg: no placement unturned is in the goal
name: piano_test3_035_2dof
bounds: [-0.912, -0.912, 3.262, 2.846]
robot: robots/disc_agent_r230.urdf
agent_start: [2.802, 0.000]
object: {name: bar, shape: {box: [1.097, 0.167, 0.100]}, start: [1.854, -0.265], mass: 0.3}
goal: {center: [-0.000, 1.611], size: [0.717, 0.300]}
obstacles:
  - {shape: {box: [2.450, 0.100, 0.300]}, pose: [1.987, -0.419]}
  - {shape: {box: [2.450, 0.100, 0.300]}, pose: [1.987, 0.419]}
  - {shape: {box: [0.100, 0.737, 0.300]}, pose: [3.162, 0.000]}
  - {shape: {box: [0.100, 0.494, 0.300]}, pose: [0.812, -0.615]}
  - {shape: {box: [0.100, 0.494, 0.300]}, pose: [0.812, 0.615]}
  - {shape: {box: [1.724, 0.100, 0.300]}, pose: [-0.000, -0.812]}
  - {shape: {box: [0.100, 1.724, 0.300]}, pose: [-0.812, 0.000]}
  - {shape: {box: [0.494, 0.100, 0.300]}, pose: [0.615, 0.812]}
  - {shape: {box: [0.494, 0.100, 0.300]}, pose: [-0.615, 0.812]}
  - {shape: {box: [0.100, 1.934, 0.300]}, pose: [0.419, 1.729]}
  - {shape: {box: [0.100, 1.934, 0.300]}, pose: [-0.419, 1.729]}
  - {shape: {box: [0.937, 0.100, 0.300]}, pose: [-0.000, 2.746]}
