# turned-slot_test3_003: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000003: agent_radius=0.130 bar=1.175x0.242 aspect=4.855 slot=0.280x0.889 yaw=0.735 room=3.832
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.151 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 42.112 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_003_2dof
bounds: [-2.066, -2.955, 2.066, 2.066]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.889, -0.132]
object: {name: bar, shape: {box: [1.175, 0.242, 0.100]}, start: [-1.089, 1.168, -0.735], mass: 0.3}
goal: {center: [0.778, -2.117], size: [0.280, 0.100]}
obstacles:
  - {shape: {box: [4.032, 0.100, 0.300]}, pose: [0.000, 1.966]}
  - {shape: {box: [0.100, 3.832, 0.300]}, pose: [-1.966, -0.000]}
  - {shape: {box: [0.100, 3.832, 0.300]}, pose: [1.966, -0.000]}
  - {shape: {box: [2.654, 0.989, 0.300]}, pose: [-0.689, -2.411]}
  - {shape: {box: [1.098, 0.989, 0.300]}, pose: [1.467, -2.411]}
  - {shape: {box: [0.280, 0.100, 0.300]}, pose: [0.778, -2.855]}
