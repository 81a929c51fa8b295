# turned-slot_test_058: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000064: agent_radius=0.250 bar=1.059x0.226 aspect=4.686 slot=0.276x0.823 yaw=0.159 room=3.624
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.143 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 9.110 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_058_2dof
bounds: [-1.962, -2.785, 1.962, 1.962]
robot: robots/disc_agent_r250.urdf
agent_start: [-0.111, 1.069]
object: {name: bar, shape: {box: [1.059, 0.226, 0.100]}, start: [-0.074, -0.923, 0.159], mass: 0.3}
goal: {center: [-0.795, -2.005], size: [0.276, 0.100]}
obstacles:
  - {shape: {box: [3.824, 0.100, 0.300]}, pose: [-0.000, 1.862]}
  - {shape: {box: [0.100, 3.624, 0.300]}, pose: [1.862, -0.000]}
  - {shape: {box: [0.100, 3.624, 0.300]}, pose: [-1.862, -0.000]}
  - {shape: {box: [2.569, 0.923, 0.300]}, pose: [0.628, -2.274]}
  - {shape: {box: [0.979, 0.923, 0.300]}, pose: [-1.423, -2.274]}
  - {shape: {box: [0.276, 0.100, 0.300]}, pose: [-0.795, -2.685]}
