# turned-slot_test_033: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000036: agent_radius=0.250 bar=0.655x0.078 aspect=8.397 slot=0.122x0.547 yaw=0.414 room=2.864
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.069 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 23.720 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_033_2dof
bounds: [-1.582, -1.582, 1.582, 2.129]
robot: robots/disc_agent_r250.urdf
agent_start: [-0.261, 0.933]
object: {name: bar, shape: {box: [0.655, 0.078, 0.100]}, start: [0.655, -0.971, -0.414], mass: 0.3}
goal: {center: [0.415, 1.551], size: [0.122, 0.100]}
obstacles:
  - {shape: {box: [3.064, 0.100, 0.300]}, pose: [-0.000, -1.482]}
  - {shape: {box: [0.100, 2.864, 0.300]}, pose: [1.482, 0.000]}
  - {shape: {box: [0.100, 2.864, 0.300]}, pose: [-1.482, 0.000]}
  - {shape: {box: [1.056, 0.647, 0.300]}, pose: [1.004, 1.756]}
  - {shape: {box: [1.886, 0.647, 0.300]}, pose: [-0.589, 1.756]}
  - {shape: {box: [0.122, 0.100, 0.300]}, pose: [0.415, 2.029]}
