# turned-slot_test_064: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000070: agent_radius=0.110 bar=0.806x0.170 aspect=4.741 slot=0.218x0.668 yaw=0.661 room=2.864
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.115 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 37.873 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_064_2dof
bounds: [-1.582, -2.250, 1.582, 1.582]
robot: robots/disc_agent_r110.urdf
agent_start: [0.867, -0.504]
object: {name: bar, shape: {box: [0.806, 0.170, 0.100]}, start: [0.840, 1.001, 0.661], mass: 0.3}
goal: {center: [0.375, -1.597], size: [0.218, 0.100]}
obstacles:
  - {shape: {box: [3.064, 0.100, 0.300]}, pose: [-0.000, 1.482]}
  - {shape: {box: [0.100, 2.864, 0.300]}, pose: [1.482, -0.000]}
  - {shape: {box: [0.100, 2.864, 0.300]}, pose: [-1.482, -0.000]}
  - {shape: {box: [1.048, 0.768, 0.300]}, pose: [1.008, -1.816]}
  - {shape: {box: [1.798, 0.768, 0.300]}, pose: [-0.633, -1.816]}
  - {shape: {box: [0.218, 0.100, 0.300]}, pose: [0.375, -2.150]}
