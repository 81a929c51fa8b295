# turned-slot_test_053: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000059: agent_radius=0.190 bar=0.702x0.112 aspect=6.268 slot=0.150x0.587 yaw=1.072 room=2.748
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.086 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 61.421 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_053_2dof
bounds: [-1.524, -1.524, 1.524, 2.111]
robot: robots/disc_agent_r190.urdf
agent_start: [-0.809, 0.360]
object: {name: bar, shape: {box: [0.702, 0.112, 0.100]}, start: [-0.065, 0.335, 1.072], mass: 0.3}
goal: {center: [-0.169, 1.510], size: [0.150, 0.100]}
obstacles:
  - {shape: {box: [2.948, 0.100, 0.300]}, pose: [0.000, -1.424]}
  - {shape: {box: [0.100, 2.748, 0.300]}, pose: [-1.424, 0.000]}
  - {shape: {box: [0.100, 2.748, 0.300]}, pose: [1.424, 0.000]}
  - {shape: {box: [1.230, 0.687, 0.300]}, pose: [-0.859, 1.718]}
  - {shape: {box: [1.568, 0.687, 0.300]}, pose: [0.690, 1.718]}
  - {shape: {box: [0.150, 0.100, 0.300]}, pose: [-0.169, 2.011]}
