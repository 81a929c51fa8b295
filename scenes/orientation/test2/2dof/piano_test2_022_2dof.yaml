# piano_test2_022: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000026: agent_radius=0.110 kind=room bar=0.823x0.105 aspect=7.838 corridor=0.446 room=1.182
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.562 m past it), where a bar at its start yaw (along x, 0.823 m long) overlaps the walls of the 0.446 m leg: no placement unturned is in the goal
name: piano_test2_022_2dof
bounds: [-0.741, -0.741, 2.548, 2.304]
robot: robots/disc_agent_r110.urdf
agent_start: [2.208, 0.000]
object: {name: bar, shape: {box: [0.823, 0.105, 0.100]}, start: [1.516, 0.151], mass: 0.3}
goal: {center: [-0.000, 1.303], size: [0.426, 0.300]}
obstacles:
  - {shape: {box: [1.907, 0.100, 0.300]}, pose: [1.544, -0.273]}
  - {shape: {box: [1.907, 0.100, 0.300]}, pose: [1.544, 0.273]}
  - {shape: {box: [0.100, 0.446, 0.300]}, pose: [2.448, 0.000]}
  - {shape: {box: [0.100, 0.468, 0.300]}, pose: [0.641, -0.457]}
  - {shape: {box: [0.100, 0.468, 0.300]}, pose: [0.641, 0.457]}
  - {shape: {box: [1.382, 0.100, 0.300]}, pose: [-0.000, -0.641]}
  - {shape: {box: [0.100, 1.382, 0.300]}, pose: [-0.641, 0.000]}
  - {shape: {box: [0.468, 0.100, 0.300]}, pose: [0.457, 0.641]}
  - {shape: {box: [0.468, 0.100, 0.300]}, pose: [-0.457, 0.641]}
  - {shape: {box: [0.100, 1.563, 0.300]}, pose: [0.273, 1.373]}
  - {shape: {box: [0.100, 1.563, 0.300]}, pose: [-0.273, 1.373]}
  - {shape: {box: [0.646, 0.100, 0.300]}, pose: [-0.000, 2.204]}
