# turned-slot_test2_028: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000032: agent_radius=0.220 bar=0.884x0.152 aspect=5.816 slot=0.204x0.698 yaw=-0.564 room=3.208
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.106 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 32.315 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_028_2dof
bounds: [-1.754, -2.452, 1.754, 1.754]
robot: robots/disc_agent_r220.urdf
agent_start: [1.212, 0.444]
object: {name: bar, shape: {box: [0.884, 0.152, 0.100]}, start: [-0.864, 0.287, -0.564], mass: 0.3}
goal: {center: [-0.443, -1.760], size: [0.204, 0.100]}
obstacles:
  - {shape: {box: [3.408, 0.100, 0.300]}, pose: [-0.000, 1.654]}
  - {shape: {box: [0.100, 3.208, 0.300]}, pose: [1.654, -0.000]}
  - {shape: {box: [0.100, 3.208, 0.300]}, pose: [-1.654, -0.000]}
  - {shape: {box: [2.045, 0.798, 0.300]}, pose: [0.682, -2.003]}
  - {shape: {box: [1.159, 0.798, 0.300]}, pose: [-1.125, -2.003]}
  - {shape: {box: [0.204, 0.100, 0.300]}, pose: [-0.443, -2.352]}
