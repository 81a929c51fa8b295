# piano_test2_043: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000048: agent_radius=0.140 kind=room bar=0.905x0.122 aspect=7.418 corridor=0.498 room=1.230
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.603 m past it), where a bar at its start yaw (along x, 0.905 m long) overlaps the walls of the 0.498 m leg: no placement unturned is in the goal
name: piano_test2_043_2dof
bounds: [-2.565, -2.307, 0.765, 0.765]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.195, -0.000]
object: {name: bar, shape: {box: [0.905, 0.122, 0.100]}, start: [-1.432, 0.168], mass: 0.3}
goal: {center: [0.000, -1.368], size: [0.478, 0.300]}
obstacles:
  - {shape: {box: [1.900, 0.100, 0.300]}, pose: [-1.565, 0.299]}
  - {shape: {box: [1.900, 0.100, 0.300]}, pose: [-1.565, -0.299]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [-2.465, -0.000]}
  - {shape: {box: [0.100, 0.466, 0.300]}, pose: [-0.665, 0.482]}
  - {shape: {box: [0.100, 0.466, 0.300]}, pose: [-0.665, -0.482]}
  - {shape: {box: [1.430, 0.100, 0.300]}, pose: [0.000, 0.665]}
  - {shape: {box: [0.100, 1.430, 0.300]}, pose: [0.665, -0.000]}
  - {shape: {box: [0.466, 0.100, 0.300]}, pose: [-0.482, -0.665]}
  - {shape: {box: [0.466, 0.100, 0.300]}, pose: [0.482, -0.665]}
  - {shape: {box: [0.100, 1.542, 0.300]}, pose: [-0.299, -1.386]}
  - {shape: {box: [0.100, 1.542, 0.300]}, pose: [0.299, -1.386]}
  - {shape: {box: [0.698, 0.100, 0.300]}, pose: [0.000, -2.207]}
