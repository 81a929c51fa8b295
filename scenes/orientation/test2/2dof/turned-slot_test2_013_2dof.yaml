# turned-slot_test2_013: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000015: agent_radius=0.110 bar=0.755x0.124 aspect=6.089 slot=0.176x0.620 yaw=-0.410 room=2.488
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.092 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 23.491 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_013_2dof
bounds: [-1.394, -2.014, 1.394, 1.394]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.242, 0.927]
object: {name: bar, shape: {box: [0.755, 0.124, 0.100]}, start: [0.333, 0.301, 0.410], mass: 0.3}
goal: {center: [0.193, -1.386], size: [0.176, 0.100]}
obstacles:
  - {shape: {box: [2.688, 0.100, 0.300]}, pose: [0.000, 1.294]}
  - {shape: {box: [0.100, 2.488, 0.300]}, pose: [-1.294, -0.000]}
  - {shape: {box: [0.100, 2.488, 0.300]}, pose: [1.294, -0.000]}
  - {shape: {box: [1.449, 0.720, 0.300]}, pose: [-0.620, -1.604]}
  - {shape: {box: [1.063, 0.720, 0.300]}, pose: [0.813, -1.604]}
  - {shape: {box: [0.176, 0.100, 0.300]}, pose: [0.193, -1.914]}
