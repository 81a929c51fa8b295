# piano_test2_008: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000010: agent_radius=0.120 kind=room bar=0.935x0.097 aspect=9.639 corridor=0.472 room=1.230
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.618 m past it), where a bar at its start yaw (along x, 0.935 m long) overlaps the walls of the 0.472 m leg: no placement unturned is in the goal
name: piano_test2_008_2dof
bounds: [-0.765, -2.365, 2.575, 0.765]
robot: robots/disc_agent_r120.urdf
agent_start: [2.225, -0.000]
object: {name: bar, shape: {box: [0.935, 0.097, 0.100]}, start: [1.467, 0.168], mass: 0.3}
goal: {center: [-0.000, -1.383], size: [0.452, 0.300]}
obstacles:
  - {shape: {box: [1.910, 0.100, 0.300]}, pose: [1.570, 0.286]}
  - {shape: {box: [1.910, 0.100, 0.300]}, pose: [1.570, -0.286]}
  - {shape: {box: [0.100, 0.472, 0.300]}, pose: [2.475, -0.000]}
  - {shape: {box: [0.100, 0.479, 0.300]}, pose: [0.665, 0.476]}
  - {shape: {box: [0.100, 0.479, 0.300]}, pose: [0.665, -0.476]}
  - {shape: {box: [1.430, 0.100, 0.300]}, pose: [-0.000, 0.665]}
  - {shape: {box: [0.100, 1.430, 0.300]}, pose: [-0.665, -0.000]}
  - {shape: {box: [0.479, 0.100, 0.300]}, pose: [0.476, -0.665]}
  - {shape: {box: [0.479, 0.100, 0.300]}, pose: [-0.476, -0.665]}
  - {shape: {box: [0.100, 1.600, 0.300]}, pose: [0.286, -1.415]}
  - {shape: {box: [0.100, 1.600, 0.300]}, pose: [-0.286, -1.415]}
  - {shape: {box: [0.672, 0.100, 0.300]}, pose: [-0.000, -2.265]}
