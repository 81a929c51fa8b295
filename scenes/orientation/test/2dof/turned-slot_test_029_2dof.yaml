# turned-slot_test_029: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000032: agent_radius=0.170 bar=0.732x0.075 aspect=9.760 slot=0.107x0.584 yaw=0.347 room=3.018
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.068 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 19.882 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_029_2dof
bounds: [-1.659, -2.243, 1.659, 1.659]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.721, 0.593]
object: {name: bar, shape: {box: [0.732, 0.075, 0.100]}, start: [-0.779, -0.546, -0.347], mass: 0.3}
goal: {center: [-0.116, -1.627], size: [0.107, 0.100]}
obstacles:
  - {shape: {box: [3.218, 0.100, 0.300]}, pose: [0.000, 1.559]}
  - {shape: {box: [0.100, 3.018, 0.300]}, pose: [-1.559, -0.000]}
  - {shape: {box: [0.100, 3.018, 0.300]}, pose: [1.559, -0.000]}
  - {shape: {box: [1.440, 0.684, 0.300]}, pose: [-0.889, -1.851]}
  - {shape: {box: [1.672, 0.684, 0.300]}, pose: [0.773, -1.851]}
  - {shape: {box: [0.107, 0.100, 0.300]}, pose: [-0.116, -2.143]}
