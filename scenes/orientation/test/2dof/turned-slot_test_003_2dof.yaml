# turned-slot_test_003: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000003: agent_radius=0.230 bar=0.760x0.100 aspect=7.600 slot=0.140x0.610 yaw=-0.126 room=2.966
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.080 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 7.219 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_003_2dof
bounds: [-1.633, -2.243, 1.633, 1.633]
robot: robots/disc_agent_r230.urdf
agent_start: [-0.404, -0.331]
object: {name: bar, shape: {box: [0.760, 0.100, 0.100]}, start: [0.230, -0.754, 0.126], mass: 0.3}
goal: {center: [0.410, -1.613], size: [0.140, 0.100]}
obstacles:
  - {shape: {box: [3.166, 0.100, 0.300]}, pose: [0.000, 1.533]}
  - {shape: {box: [0.100, 2.966, 0.300]}, pose: [-1.533, -0.000]}
  - {shape: {box: [0.100, 2.966, 0.300]}, pose: [1.533, -0.000]}
  - {shape: {box: [1.923, 0.710, 0.300]}, pose: [-0.622, -1.838]}
  - {shape: {box: [1.103, 0.710, 0.300]}, pose: [1.032, -1.838]}
  - {shape: {box: [0.140, 0.100, 0.300]}, pose: [0.410, -2.143]}
