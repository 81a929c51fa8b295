# turned-slot_test3_002: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000002: agent_radius=0.140 bar=0.647x0.134 aspect=4.828 slot=0.178x0.571 yaw=0.352 room=2.578
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.097 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 20.168 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_002_2dof
bounds: [-1.439, -2.010, 1.439, 1.439]
robot: robots/disc_agent_r140.urdf
agent_start: [0.459, -1.092]
object: {name: bar, shape: {box: [0.647, 0.134, 0.100]}, start: [-0.192, 0.680, -0.352], mass: 0.3}
goal: {center: [0.096, -1.436], size: [0.178, 0.100]}
obstacles:
  - {shape: {box: [2.778, 0.100, 0.300]}, pose: [0.000, 1.339]}
  - {shape: {box: [0.100, 2.578, 0.300]}, pose: [-1.339, -0.000]}
  - {shape: {box: [0.100, 2.578, 0.300]}, pose: [1.339, -0.000]}
  - {shape: {box: [1.396, 0.671, 0.300]}, pose: [-0.691, -1.624]}
  - {shape: {box: [1.204, 0.671, 0.300]}, pose: [0.787, -1.624]}
  - {shape: {box: [0.178, 0.100, 0.300]}, pose: [0.096, -1.910]}
