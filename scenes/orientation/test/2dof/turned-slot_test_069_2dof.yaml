# turned-slot_test_069: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000075: agent_radius=0.150 bar=0.603x0.116 aspect=5.198 slot=0.150x0.540 yaw=0.392 room=2.656
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.088 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 22.460 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_069_2dof
bounds: [-1.478, -1.478, 1.478, 2.018]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.486, -0.679]
object: {name: bar, shape: {box: [0.603, 0.116, 0.100]}, start: [0.303, 0.371, -0.392], mass: 0.3}
goal: {center: [-0.023, 1.466], size: [0.150, 0.100]}
obstacles:
  - {shape: {box: [2.856, 0.100, 0.300]}, pose: [-0.000, -1.378]}
  - {shape: {box: [0.100, 2.656, 0.300]}, pose: [1.378, 0.000]}
  - {shape: {box: [0.100, 2.656, 0.300]}, pose: [-1.378, 0.000]}
  - {shape: {box: [1.376, 0.640, 0.300]}, pose: [0.740, 1.648]}
  - {shape: {box: [1.330, 0.640, 0.300]}, pose: [-0.763, 1.648]}
  - {shape: {box: [0.150, 0.100, 0.300]}, pose: [-0.023, 1.918]}
