# turned-slot_test2_069: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000078: agent_radius=0.120 bar=0.764x0.086 aspect=8.884 slot=0.118x0.605 yaw=0.721 room=2.498
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.073 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 41.310 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_069_2dof
bounds: [-1.399, -2.004, 1.399, 1.399]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.786, -0.137]
object: {name: bar, shape: {box: [0.764, 0.086, 0.100]}, start: [0.180, 0.583, -0.721], mass: 0.3}
goal: {center: [0.102, -1.372], size: [0.118, 0.100]}
obstacles:
  - {shape: {box: [2.698, 0.100, 0.300]}, pose: [0.000, 1.299]}
  - {shape: {box: [0.100, 2.498, 0.300]}, pose: [-1.299, -0.000]}
  - {shape: {box: [0.100, 2.498, 0.300]}, pose: [1.299, -0.000]}
  - {shape: {box: [1.392, 0.705, 0.300]}, pose: [-0.653, -1.602]}
  - {shape: {box: [1.188, 0.705, 0.300]}, pose: [0.755, -1.602]}
  - {shape: {box: [0.118, 0.100, 0.300]}, pose: [0.102, -1.904]}
