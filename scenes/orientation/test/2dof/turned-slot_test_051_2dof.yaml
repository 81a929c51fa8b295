# turned-slot_test_051: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000057: agent_radius=0.210 bar=0.837x0.099 aspect=8.455 slot=0.153x0.649 yaw=0.367 room=3.002
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.080 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 21.028 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_051_2dof
bounds: [-1.651, -2.300, 1.651, 1.651]
robot: robots/disc_agent_r210.urdf
agent_start: [-0.580, 0.381]
object: {name: bar, shape: {box: [0.837, 0.099, 0.100]}, start: [0.176, -0.848, -0.367], mass: 0.3}
goal: {center: [0.273, -1.631], size: [0.153, 0.100]}
obstacles:
  - {shape: {box: [3.202, 0.100, 0.300]}, pose: [0.000, 1.551]}
  - {shape: {box: [0.100, 3.002, 0.300]}, pose: [-1.551, -0.000]}
  - {shape: {box: [0.100, 3.002, 0.300]}, pose: [1.551, -0.000]}
  - {shape: {box: [1.797, 0.749, 0.300]}, pose: [-0.702, -1.876]}
  - {shape: {box: [1.252, 0.749, 0.300]}, pose: [0.975, -1.876]}
  - {shape: {box: [0.153, 0.100, 0.300]}, pose: [0.273, -2.200]}
