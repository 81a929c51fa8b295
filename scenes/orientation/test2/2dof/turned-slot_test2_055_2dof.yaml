# turned-slot_test2_055: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000062: agent_radius=0.210 bar=0.965x0.193 aspect=5.000 slot=0.225x0.760 yaw=0.519 room=3.234
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.127 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 29.737 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_055_2dof
bounds: [-1.767, -1.767, 1.767, 2.527]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.349, -1.270]
object: {name: bar, shape: {box: [0.965, 0.193, 0.100]}, start: [-1.029, -0.043, 0.519], mass: 0.3}
goal: {center: [0.017, 1.794], size: [0.225, 0.100]}
obstacles:
  - {shape: {box: [3.434, 0.100, 0.300]}, pose: [0.000, -1.667]}
  - {shape: {box: [0.100, 3.234, 0.300]}, pose: [-1.667, 0.000]}
  - {shape: {box: [0.100, 3.234, 0.300]}, pose: [1.667, 0.000]}
  - {shape: {box: [1.622, 0.860, 0.300]}, pose: [-0.906, 2.047]}
  - {shape: {box: [1.588, 0.860, 0.300]}, pose: [0.923, 2.047]}
  - {shape: {box: [0.225, 0.100, 0.300]}, pose: [0.017, 2.427]}
