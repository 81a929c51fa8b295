# turned-slot_test3_065: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000069: agent_radius=0.150 bar=1.042x0.106 aspect=9.830 slot=0.158x0.754 yaw=1.009 room=3.502
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.083 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 57.811 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_065_2dof
bounds: [-1.901, -1.901, 1.901, 2.655]
robot: robots/disc_agent_r150.urdf
agent_start: [1.549, 0.205]
object: {name: bar, shape: {box: [1.042, 0.106, 0.100]}, start: [0.390, 0.644, -1.009], mass: 0.3}
goal: {center: [0.611, 1.884], size: [0.158, 0.100]}
obstacles:
  - {shape: {box: [3.702, 0.100, 0.300]}, pose: [-0.000, -1.801]}
  - {shape: {box: [0.100, 3.502, 0.300]}, pose: [1.801, 0.000]}
  - {shape: {box: [0.100, 3.502, 0.300]}, pose: [-1.801, 0.000]}
  - {shape: {box: [1.161, 0.854, 0.300]}, pose: [1.271, 2.178]}
  - {shape: {box: [2.383, 0.854, 0.300]}, pose: [-0.660, 2.178]}
  - {shape: {box: [0.158, 0.100, 0.300]}, pose: [0.611, 2.555]}
