# piano_test_006: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000007: agent_radius=0.170 kind=room bar=1.095x0.135 aspect=8.111 corridor=0.612 room=1.428
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.698 m past it), where a bar at its start yaw (along x, 1.095 m long) overlaps the walls of the 0.612 m leg: no placement unturned is in the goal
name: piano_test_006_2dof
bounds: [-2.865, -0.864, 0.864, 2.710]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.465, 0.000]
object: {name: bar, shape: {box: [1.095, 0.135, 0.100]}, start: [-1.578, 0.219], mass: 0.3}
goal: {center: [0.000, 1.562], size: [0.592, 0.300]}
obstacles:
  - {shape: {box: [2.101, 0.100, 0.300]}, pose: [-1.765, -0.356]}
  - {shape: {box: [2.101, 0.100, 0.300]}, pose: [-1.765, 0.356]}
  - {shape: {box: [0.100, 0.612, 0.300]}, pose: [-2.765, 0.000]}
  - {shape: {box: [0.100, 0.508, 0.300]}, pose: [-0.764, -0.560]}
  - {shape: {box: [0.100, 0.508, 0.300]}, pose: [-0.764, 0.560]}
  - {shape: {box: [1.628, 0.100, 0.300]}, pose: [0.000, -0.764]}
  - {shape: {box: [0.100, 1.628, 0.300]}, pose: [0.764, 0.000]}
  - {shape: {box: [0.508, 0.100, 0.300]}, pose: [-0.560, 0.764]}
  - {shape: {box: [0.508, 0.100, 0.300]}, pose: [0.560, 0.764]}
  - {shape: {box: [0.100, 1.846, 0.300]}, pose: [-0.356, 1.637]}
  - {shape: {box: [0.100, 1.846, 0.300]}, pose: [0.356, 1.637]}
  - {shape: {box: [0.812, 0.100, 0.300]}, pose: [0.000, 2.610]}
