# piano_dev_006: orientation dev problem of `regrasp scenes --family piano --set dev`. The 2-DoF twin.
# piano seed 7: agent_radius=0.150 kind=room bar=0.936x0.095 aspect=9.853 corridor=0.511 room=1.184
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.618 m past it), where a bar at its start yaw (along x, 0.936 m long) overlaps the walls of the 0.511 m leg: no placement unturned is in the goal
name: piano_dev_006_2dof
bounds: [-0.742, -0.742, 2.599, 2.655]
robot: robots/disc_agent_r150.urdf
agent_start: [2.219, 0.000]
object: {name: bar, shape: {box: [0.936, 0.095, 0.100]}, start: [1.431, 0.188], mass: 0.3}
goal: {center: [-0.000, 1.360], size: [0.491, 0.300]}
obstacles:
  - {shape: {box: [1.957, 0.100, 0.300]}, pose: [1.571, -0.306]}
  - {shape: {box: [1.957, 0.100, 0.300]}, pose: [1.571, 0.306]}
  - {shape: {box: [0.100, 0.511, 0.300]}, pose: [2.499, 0.000]}
  - {shape: {box: [0.100, 0.436, 0.300]}, pose: [0.642, -0.474]}
  - {shape: {box: [0.100, 0.436, 0.300]}, pose: [0.642, 0.474]}
  - {shape: {box: [1.384, 0.100, 0.300]}, pose: [-0.000, -0.642]}
  - {shape: {box: [0.100, 1.384, 0.300]}, pose: [-0.642, 0.000]}
  - {shape: {box: [0.436, 0.100, 0.300]}, pose: [0.474, 0.642]}
  - {shape: {box: [0.436, 0.100, 0.300]}, pose: [-0.474, 0.642]}
  - {shape: {box: [0.100, 1.913, 0.300]}, pose: [0.306, 1.549]}
  - {shape: {box: [0.100, 1.913, 0.300]}, pose: [-0.306, 1.549]}
  - {shape: {box: [0.711, 0.100, 0.300]}, pose: [-0.000, 2.555]}
