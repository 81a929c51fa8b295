# turned-slot_test_025: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000028: agent_radius=0.250 bar=1.127x0.123 aspect=9.163 slot=0.165x0.806 yaw=0.046 room=3.658
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.092 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 2.636 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_025_2dof
bounds: [-1.979, -2.785, 1.979, 1.979]
robot: robots/disc_agent_r250.urdf
agent_start: [0.168, 0.501]
object: {name: bar, shape: {box: [1.127, 0.123, 0.100]}, start: [-1.082, 0.442, 0.046], mass: 0.3}
goal: {center: [0.438, -1.971], size: [0.165, 0.100]}
obstacles:
  - {shape: {box: [3.858, 0.100, 0.300]}, pose: [-0.000, 1.879]}
  - {shape: {box: [0.100, 3.658, 0.300]}, pose: [1.879, -0.000]}
  - {shape: {box: [0.100, 3.658, 0.300]}, pose: [-1.879, -0.000]}
  - {shape: {box: [1.409, 0.906, 0.300]}, pose: [1.225, -2.282]}
  - {shape: {box: [2.285, 0.906, 0.300]}, pose: [-0.787, -2.282]}
  - {shape: {box: [0.165, 0.100, 0.300]}, pose: [0.438, -2.685]}
