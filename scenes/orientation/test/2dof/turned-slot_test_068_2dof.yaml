# turned-slot_test_068: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000074: agent_radius=0.120 bar=0.789x0.142 aspect=5.556 slot=0.186x0.646 yaw=-0.767 room=2.824
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.101 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 43.946 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_068_2dof
bounds: [-1.562, -2.208, 1.562, 1.562]
robot: robots/disc_agent_r120.urdf
agent_start: [0.127, 0.214]
object: {name: bar, shape: {box: [0.789, 0.142, 0.100]}, start: [-0.192, 0.931, 0.767], mass: 0.3}
goal: {center: [0.417, -1.563], size: [0.186, 0.100]}
obstacles:
  - {shape: {box: [3.024, 0.100, 0.300]}, pose: [0.000, 1.462]}
  - {shape: {box: [0.100, 2.824, 0.300]}, pose: [-1.462, -0.000]}
  - {shape: {box: [0.100, 2.824, 0.300]}, pose: [1.462, -0.000]}
  - {shape: {box: [1.836, 0.746, 0.300]}, pose: [-0.594, -1.785]}
  - {shape: {box: [1.002, 0.746, 0.300]}, pose: [1.011, -1.785]}
  - {shape: {box: [0.186, 0.100, 0.300]}, pose: [0.417, -2.108]}
