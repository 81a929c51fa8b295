# turned-slot_test2_063: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000072: agent_radius=0.240 bar=0.830x0.099 aspect=8.384 slot=0.141x0.645 yaw=-1.034 room=2.904
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.080 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 59.244 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_063_2dof
bounds: [-1.602, -2.247, 1.602, 1.602]
robot: robots/disc_agent_r240.urdf
agent_start: [-0.585, 1.077]
object: {name: bar, shape: {box: [0.830, 0.099, 0.100]}, start: [0.757, -0.207, -1.034], mass: 0.3}
goal: {center: [-0.264, -1.582], size: [0.141, 0.100]}
obstacles:
  - {shape: {box: [3.104, 0.100, 0.300]}, pose: [-0.000, 1.502]}
  - {shape: {box: [0.100, 2.904, 0.300]}, pose: [1.502, -0.000]}
  - {shape: {box: [0.100, 2.904, 0.300]}, pose: [-1.502, -0.000]}
  - {shape: {box: [1.746, 0.745, 0.300]}, pose: [0.679, -1.825]}
  - {shape: {box: [1.218, 0.745, 0.300]}, pose: [-0.943, -1.825]}
  - {shape: {box: [0.141, 0.100, 0.300]}, pose: [-0.264, -2.147]}
