# turned-slot_test3_012: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000012: agent_radius=0.220 bar=0.935x0.098 aspect=9.541 slot=0.148x0.697 yaw=-0.655 room=3.358
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.079 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 37.529 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_012_2dof
bounds: [-1.829, -2.526, 1.829, 1.829]
robot: robots/disc_agent_r220.urdf
agent_start: [0.531, 0.027]
object: {name: bar, shape: {box: [0.935, 0.098, 0.100]}, start: [-0.239, 0.513, -0.655], mass: 0.3}
goal: {center: [-0.093, -1.808], size: [0.148, 0.100]}
obstacles:
  - {shape: {box: [3.558, 0.100, 0.300]}, pose: [-0.000, 1.729]}
  - {shape: {box: [0.100, 3.358, 0.300]}, pose: [1.729, -0.000]}
  - {shape: {box: [0.100, 3.358, 0.300]}, pose: [-1.729, -0.000]}
  - {shape: {box: [1.798, 0.797, 0.300]}, pose: [0.880, -2.078]}
  - {shape: {box: [1.612, 0.797, 0.300]}, pose: [-0.973, -2.078]}
  - {shape: {box: [0.148, 0.100, 0.300]}, pose: [-0.093, -2.426]}
