# piano_test_007: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000008: agent_radius=0.140 kind=room bar=0.698x0.160 aspect=4.362 corridor=0.557 room=1.160
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.499 m past it), where a bar at its start yaw (along x, 0.698 m long) overlaps the walls of the 0.557 m leg: no placement unturned is in the goal
name: piano_test_007_2dof
bounds: [-2.460, -0.730, 0.730, 2.057]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.090, 0.000]
object: {name: bar, shape: {box: [0.698, 0.160, 0.100]}, start: [-1.431, 0.179], mass: 0.3}
goal: {center: [0.000, 1.229], size: [0.537, 0.300]}
obstacles:
  - {shape: {box: [1.830, 0.100, 0.300]}, pose: [-1.495, -0.329]}
  - {shape: {box: [1.830, 0.100, 0.300]}, pose: [-1.495, 0.329]}
  - {shape: {box: [0.100, 0.557, 0.300]}, pose: [-2.360, 0.000]}
  - {shape: {box: [0.100, 0.401, 0.300]}, pose: [-0.630, -0.479]}
  - {shape: {box: [0.100, 0.401, 0.300]}, pose: [-0.630, 0.479]}
  - {shape: {box: [1.360, 0.100, 0.300]}, pose: [0.000, -0.630]}
  - {shape: {box: [0.100, 1.360, 0.300]}, pose: [0.630, 0.000]}
  - {shape: {box: [0.401, 0.100, 0.300]}, pose: [-0.479, 0.630]}
  - {shape: {box: [0.401, 0.100, 0.300]}, pose: [0.479, 0.630]}
  - {shape: {box: [0.100, 1.327, 0.300]}, pose: [-0.329, 1.244]}
  - {shape: {box: [0.100, 1.327, 0.300]}, pose: [0.329, 1.244]}
  - {shape: {box: [0.757, 0.100, 0.300]}, pose: [0.000, 1.957]}
