# turned-slot_test_057: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000063: agent_radius=0.250 bar=0.697x0.071 aspect=9.817 slot=0.119x0.565 yaw=0.318 room=2.984
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.066 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 18.220 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_057_2dof
bounds: [-1.642, -1.642, 1.642, 2.207]
robot: robots/disc_agent_r250.urdf
agent_start: [0.463, 0.467]
object: {name: bar, shape: {box: [0.697, 0.071, 0.100]}, start: [-0.123, -1.134, -0.318], mass: 0.3}
goal: {center: [-0.006, 1.608], size: [0.119, 0.100]}
obstacles:
  - {shape: {box: [3.184, 0.100, 0.300]}, pose: [-0.000, -1.542]}
  - {shape: {box: [0.100, 2.984, 0.300]}, pose: [1.542, 0.000]}
  - {shape: {box: [0.100, 2.984, 0.300]}, pose: [-1.542, 0.000]}
  - {shape: {box: [1.539, 0.665, 0.300]}, pose: [0.823, 1.825]}
  - {shape: {box: [1.527, 0.665, 0.300]}, pose: [-0.829, 1.825]}
  - {shape: {box: [0.119, 0.100, 0.300]}, pose: [-0.006, 2.107]}
