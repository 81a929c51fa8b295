# piano_test3_027: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000030: agent_radius=0.150 kind=room bar=1.117x0.221 aspect=5.054 corridor=0.604 room=1.530
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.709 m past it), where a bar at its start yaw (along x, 1.117 m long) overlaps the walls of the 0.604 m leg: no placement unturned is in the goal
name: piano_test3_027_2dof
bounds: [-0.915, -3.023, 3.245, 0.915]
robot: robots/disc_agent_r150.urdf
agent_start: [2.865, -0.000]
object: {name: bar, shape: {box: [1.117, 0.221, 0.100]}, start: [1.987, 0.172], mass: 0.3}
goal: {center: [-0.000, -1.624], size: [0.584, 0.300]}
obstacles:
  - {shape: {box: [2.430, 0.100, 0.300]}, pose: [1.980, 0.352]}
  - {shape: {box: [2.430, 0.100, 0.300]}, pose: [1.980, -0.352]}
  - {shape: {box: [0.100, 0.604, 0.300]}, pose: [3.145, -0.000]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [0.815, 0.584]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [0.815, -0.584]}
  - {shape: {box: [1.730, 0.100, 0.300]}, pose: [-0.000, 0.815]}
  - {shape: {box: [0.100, 1.730, 0.300]}, pose: [-0.815, -0.000]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [0.584, -0.815]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [-0.584, -0.815]}
  - {shape: {box: [0.100, 2.108, 0.300]}, pose: [0.352, -1.819]}
  - {shape: {box: [0.100, 2.108, 0.300]}, pose: [-0.352, -1.819]}
  - {shape: {box: [0.804, 0.100, 0.300]}, pose: [-0.000, -2.923]}
