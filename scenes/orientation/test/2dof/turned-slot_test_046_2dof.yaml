# turned-slot_test_046: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000052: agent_radius=0.220 bar=1.074x0.124 aspect=8.661 slot=0.164x0.779 yaw=0.936 room=3.316
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.092 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 53.629 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_046_2dof
bounds: [-1.808, -1.808, 1.808, 2.587]
robot: robots/disc_agent_r220.urdf
agent_start: [-0.465, -1.244]
object: {name: bar, shape: {box: [1.074, 0.124, 0.100]}, start: [-0.295, -0.341, 0.936], mass: 0.3}
goal: {center: [0.058, 1.800], size: [0.164, 0.100]}
obstacles:
  - {shape: {box: [3.516, 0.100, 0.300]}, pose: [0.000, -1.708]}
  - {shape: {box: [0.100, 3.316, 0.300]}, pose: [-1.708, 0.000]}
  - {shape: {box: [0.100, 3.316, 0.300]}, pose: [1.708, 0.000]}
  - {shape: {box: [1.734, 0.879, 0.300]}, pose: [-0.891, 2.098]}
  - {shape: {box: [1.618, 0.879, 0.300]}, pose: [0.949, 2.098]}
  - {shape: {box: [0.164, 0.100, 0.300]}, pose: [0.058, 2.487]}
