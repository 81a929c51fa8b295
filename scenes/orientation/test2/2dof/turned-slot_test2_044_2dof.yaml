# turned-slot_test2_044: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000049: agent_radius=0.180 bar=1.193x0.126 aspect=9.468 slot=0.160x0.840 yaw=0.141 room=3.756
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.093 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 8.079 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_044_2dof
bounds: [-2.028, -2.868, 2.028, 2.028]
robot: robots/disc_agent_r180.urdf
agent_start: [1.475, -1.070]
object: {name: bar, shape: {box: [1.193, 0.126, 0.100]}, start: [-0.505, -1.323, 0.141], mass: 0.3}
goal: {center: [0.623, -2.021], size: [0.160, 0.100]}
obstacles:
  - {shape: {box: [3.956, 0.100, 0.300]}, pose: [-0.000, 1.928]}
  - {shape: {box: [0.100, 3.756, 0.300]}, pose: [1.928, -0.000]}
  - {shape: {box: [0.100, 3.756, 0.300]}, pose: [-1.928, -0.000]}
  - {shape: {box: [1.275, 0.940, 0.300]}, pose: [1.341, -2.348]}
  - {shape: {box: [2.521, 0.940, 0.300]}, pose: [-0.718, -2.348]}
  - {shape: {box: [0.160, 0.100, 0.300]}, pose: [0.623, -2.768]}
