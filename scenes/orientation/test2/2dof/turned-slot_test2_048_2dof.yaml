# turned-slot_test2_048: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000055: agent_radius=0.110 bar=1.196x0.126 aspect=9.492 slot=0.170x0.841 yaw=0.168 room=3.824
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.093 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 9.626 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_048_2dof
bounds: [-2.062, -2.062, 2.062, 2.903]
robot: robots/disc_agent_r110.urdf
agent_start: [0.402, -0.164]
object: {name: bar, shape: {box: [1.196, 0.126, 0.100]}, start: [-0.402, -0.134, -0.168], mass: 0.3}
goal: {center: [0.608, 2.055], size: [0.170, 0.100]}
obstacles:
  - {shape: {box: [4.024, 0.100, 0.300]}, pose: [-0.000, -1.962]}
  - {shape: {box: [0.100, 3.824, 0.300]}, pose: [1.962, 0.000]}
  - {shape: {box: [0.100, 3.824, 0.300]}, pose: [-1.962, 0.000]}
  - {shape: {box: [1.319, 0.941, 0.300]}, pose: [1.353, 2.383]}
  - {shape: {box: [2.535, 0.941, 0.300]}, pose: [-0.744, 2.383]}
  - {shape: {box: [0.170, 0.100, 0.300]}, pose: [0.608, 2.803]}
