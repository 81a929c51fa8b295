# turned-slot_test_023: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000026: agent_radius=0.120 bar=0.973x0.229 aspect=4.249 slot=0.265x0.782 yaw=-0.356 room=3.018
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.145 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 20.397 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_023_2dof
bounds: [-1.659, -1.659, 1.659, 2.441]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.879, -0.536]
object: {name: bar, shape: {box: [0.973, 0.229, 0.100]}, start: [0.238, 0.705, 0.356], mass: 0.3}
goal: {center: [-0.530, 1.704], size: [0.265, 0.100]}
obstacles:
  - {shape: {box: [3.218, 0.100, 0.300]}, pose: [-0.000, -1.559]}
  - {shape: {box: [0.100, 3.018, 0.300]}, pose: [1.559, 0.000]}
  - {shape: {box: [0.100, 3.018, 0.300]}, pose: [-1.559, 0.000]}
  - {shape: {box: [2.007, 0.882, 0.300]}, pose: [0.606, 1.950]}
  - {shape: {box: [0.946, 0.882, 0.300]}, pose: [-1.136, 1.950]}
  - {shape: {box: [0.265, 0.100, 0.300]}, pose: [-0.530, 2.341]}
