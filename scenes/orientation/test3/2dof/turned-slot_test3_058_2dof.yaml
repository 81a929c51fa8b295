# turned-slot_test3_058: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000062: agent_radius=0.210 bar=0.847x0.204 aspect=4.152 slot=0.240x0.706 yaw=1.094 room=3.104
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.132 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 62.682 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_058_2dof
bounds: [-1.702, -2.408, 1.702, 1.702]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.127, -0.265]
object: {name: bar, shape: {box: [0.847, 0.204, 0.100]}, start: [0.876, 0.716, -1.094], mass: 0.3}
goal: {center: [-0.181, -1.734], size: [0.240, 0.100]}
obstacles:
  - {shape: {box: [3.304, 0.100, 0.300]}, pose: [0.000, 1.602]}
  - {shape: {box: [0.100, 3.104, 0.300]}, pose: [-1.602, -0.000]}
  - {shape: {box: [0.100, 3.104, 0.300]}, pose: [1.602, -0.000]}
  - {shape: {box: [1.351, 0.806, 0.300]}, pose: [-0.977, -1.955]}
  - {shape: {box: [1.713, 0.806, 0.300]}, pose: [0.796, -1.955]}
  - {shape: {box: [0.240, 0.100, 0.300]}, pose: [-0.181, -2.308]}
