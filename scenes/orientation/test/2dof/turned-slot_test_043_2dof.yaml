# turned-slot_test_043: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000048: agent_radius=0.120 bar=0.897x0.110 aspect=8.155 slot=0.154x0.684 yaw=-0.026 room=3.156
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.085 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 1.490 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_043_2dof
bounds: [-1.728, -1.728, 1.728, 2.412]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.428, 1.196]
object: {name: bar, shape: {box: [0.897, 0.110, 0.100]}, start: [0.566, -0.139, -0.026], mass: 0.3}
goal: {center: [-0.118, 1.713], size: [0.154, 0.100]}
obstacles:
  - {shape: {box: [3.356, 0.100, 0.300]}, pose: [0.000, -1.628]}
  - {shape: {box: [0.100, 3.156, 0.300]}, pose: [-1.628, 0.000]}
  - {shape: {box: [0.100, 3.156, 0.300]}, pose: [1.628, 0.000]}
  - {shape: {box: [1.483, 0.784, 0.300]}, pose: [-0.937, 1.970]}
  - {shape: {box: [1.719, 0.784, 0.300]}, pose: [0.819, 1.970]}
  - {shape: {box: [0.154, 0.100, 0.300]}, pose: [-0.118, 2.312]}
