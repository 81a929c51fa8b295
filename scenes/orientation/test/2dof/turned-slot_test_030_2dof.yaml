# turned-slot_test_030: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000033: agent_radius=0.170 bar=1.110x0.194 aspect=5.722 slot=0.232x0.832 yaw=-0.368 room=3.642
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.127 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 21.085 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_030_2dof
bounds: [-1.971, -1.971, 1.971, 2.803]
robot: robots/disc_agent_r170.urdf
agent_start: [1.080, -1.528]
object: {name: bar, shape: {box: [1.110, 0.194, 0.100]}, start: [-0.481, 1.081, -0.368], mass: 0.3}
goal: {center: [-0.601, 1.998], size: [0.232, 0.100]}
obstacles:
  - {shape: {box: [3.842, 0.100, 0.300]}, pose: [0.000, -1.871]}
  - {shape: {box: [0.100, 3.642, 0.300]}, pose: [-1.871, 0.000]}
  - {shape: {box: [0.100, 3.642, 0.300]}, pose: [1.871, 0.000]}
  - {shape: {box: [1.204, 0.932, 0.300]}, pose: [-1.319, 2.287]}
  - {shape: {box: [2.406, 0.932, 0.300]}, pose: [0.718, 2.287]}
  - {shape: {box: [0.232, 0.100, 0.300]}, pose: [-0.601, 2.703]}
