# turned-slot_test_013: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000014: agent_radius=0.210 bar=0.693x0.107 aspect=6.477 slot=0.149x0.580 yaw=-0.234 room=2.564
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.083 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 13.407 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_013_2dof
bounds: [-1.432, -2.012, 1.432, 1.432]
robot: robots/disc_agent_r210.urdf
agent_start: [0.071, -0.814]
object: {name: bar, shape: {box: [0.693, 0.107, 0.100]}, start: [0.590, -0.357, 0.234], mass: 0.3}
goal: {center: [0.590, -1.415], size: [0.149, 0.100]}
obstacles:
  - {shape: {box: [2.764, 0.100, 0.300]}, pose: [0.000, 1.332]}
  - {shape: {box: [0.100, 2.564, 0.300]}, pose: [-1.332, -0.000]}
  - {shape: {box: [0.100, 2.564, 0.300]}, pose: [1.332, -0.000]}
  - {shape: {box: [1.898, 0.680, 0.300]}, pose: [-0.433, -1.622]}
  - {shape: {box: [0.718, 0.680, 0.300]}, pose: [1.023, -1.622]}
  - {shape: {box: [0.149, 0.100, 0.300]}, pose: [0.590, -1.912]}
