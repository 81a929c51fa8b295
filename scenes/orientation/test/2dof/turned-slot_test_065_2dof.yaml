# turned-slot_test_065: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000071: agent_radius=0.200 bar=0.955x0.148 aspect=6.453 slot=0.178x0.732 yaw=0.132 room=3.328
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.104 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.030 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 7.563 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_065_2dof
bounds: [-1.814, -2.546, 1.814, 1.814]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.130, 1.302]
object: {name: bar, shape: {box: [0.955, 0.148, 0.100]}, start: [0.750, 0.584, 0.132], mass: 0.3}
goal: {center: [-0.756, -1.818], size: [0.178, 0.100]}
obstacles:
  - {shape: {box: [3.528, 0.100, 0.300]}, pose: [-0.000, 1.714]}
  - {shape: {box: [0.100, 3.328, 0.300]}, pose: [1.714, -0.000]}
  - {shape: {box: [0.100, 3.328, 0.300]}, pose: [-1.714, -0.000]}
  - {shape: {box: [2.431, 0.832, 0.300]}, pose: [0.549, -2.080]}
  - {shape: {box: [0.919, 0.832, 0.300]}, pose: [-1.305, -2.080]}
  - {shape: {box: [0.178, 0.100, 0.300]}, pose: [-0.756, -2.446]}
