# turned-slot_test_039: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000042: agent_radius=0.250 bar=0.653x0.094 aspect=6.947 slot=0.128x0.554 yaw=-0.465 room=3.030
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.077 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 26.643 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_039_2dof
bounds: [-1.665, -2.219, 1.665, 1.665]
robot: robots/disc_agent_r250.urdf
agent_start: [0.437, 1.208]
object: {name: bar, shape: {box: [0.653, 0.094, 0.100]}, start: [-0.267, 0.311, 0.465], mass: 0.3}
goal: {center: [-0.384, -1.642], size: [0.128, 0.100]}
obstacles:
  - {shape: {box: [3.230, 0.100, 0.300]}, pose: [0.000, 1.565]}
  - {shape: {box: [0.100, 3.030, 0.300]}, pose: [-1.565, -0.000]}
  - {shape: {box: [0.100, 3.030, 0.300]}, pose: [1.565, -0.000]}
  - {shape: {box: [1.167, 0.654, 0.300]}, pose: [-1.032, -1.842]}
  - {shape: {box: [1.935, 0.654, 0.300]}, pose: [0.648, -1.842]}
  - {shape: {box: [0.128, 0.100, 0.300]}, pose: [-0.384, -2.119]}
