# turned-slot_test2_008: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000010: agent_radius=0.240 bar=0.872x0.107 aspect=8.150 slot=0.155x0.669 yaw=0.007 room=3.506
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.083 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 0.401 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_008_2dof
bounds: [-1.903, -2.572, 1.903, 1.903]
robot: robots/disc_agent_r240.urdf
agent_start: [1.404, 0.121]
object: {name: bar, shape: {box: [0.872, 0.107, 0.100]}, start: [0.208, 0.938, -0.007], mass: 0.3}
goal: {center: [-0.206, -1.886], size: [0.155, 0.100]}
obstacles:
  - {shape: {box: [3.706, 0.100, 0.300]}, pose: [0.000, 1.803]}
  - {shape: {box: [0.100, 3.506, 0.300]}, pose: [-1.803, -0.000]}
  - {shape: {box: [0.100, 3.506, 0.300]}, pose: [1.803, -0.000]}
  - {shape: {box: [1.570, 0.769, 0.300]}, pose: [-1.068, -2.137]}
  - {shape: {box: [1.982, 0.769, 0.300]}, pose: [0.862, -2.137]}
  - {shape: {box: [0.155, 0.100, 0.300]}, pose: [-0.206, -2.472]}
