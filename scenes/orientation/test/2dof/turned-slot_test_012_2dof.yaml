# turned-slot_test_012: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000013: agent_radius=0.150 bar=1.086x0.142 aspect=7.648 slot=0.180x0.794 yaw=-0.020 room=3.584
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.101 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 1.146 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_012_2dof
bounds: [-1.942, -2.736, 1.942, 1.942]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.085, -0.307]
object: {name: bar, shape: {box: [1.086, 0.142, 0.100]}, start: [0.307, 1.124, 0.020], mass: 0.3}
goal: {center: [-0.771, -1.943], size: [0.180, 0.100]}
obstacles:
  - {shape: {box: [3.784, 0.100, 0.300]}, pose: [0.000, 1.842]}
  - {shape: {box: [0.100, 3.584, 0.300]}, pose: [-1.842, -0.000]}
  - {shape: {box: [0.100, 3.584, 0.300]}, pose: [1.842, -0.000]}
  - {shape: {box: [1.031, 0.894, 0.300]}, pose: [-1.377, -2.239]}
  - {shape: {box: [2.573, 0.894, 0.300]}, pose: [0.606, -2.239]}
  - {shape: {box: [0.180, 0.100, 0.300]}, pose: [-0.771, -2.636]}
