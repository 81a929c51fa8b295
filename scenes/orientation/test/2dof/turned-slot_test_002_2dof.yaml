# turned-slot_test_002: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000002: agent_radius=0.150 bar=1.177x0.214 aspect=5.500 slot=0.266x0.876 yaw=0.060 room=3.718
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.137 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 3.438 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_002_2dof
bounds: [-2.009, -2.885, 2.009, 2.009]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.656, 1.039]
object: {name: bar, shape: {box: [1.177, 0.214, 0.100]}, start: [1.006, 0.940, -0.060], mass: 0.3}
goal: {center: [0.421, -2.046], size: [0.266, 0.100]}
obstacles:
  - {shape: {box: [3.918, 0.100, 0.300]}, pose: [0.000, 1.909]}
  - {shape: {box: [0.100, 3.718, 0.300]}, pose: [-1.909, -0.000]}
  - {shape: {box: [0.100, 3.718, 0.300]}, pose: [1.909, -0.000]}
  - {shape: {box: [2.247, 0.976, 0.300]}, pose: [-0.836, -2.347]}
  - {shape: {box: [1.405, 0.976, 0.300]}, pose: [1.257, -2.347]}
  - {shape: {box: [0.266, 0.100, 0.300]}, pose: [0.421, -2.785]}
