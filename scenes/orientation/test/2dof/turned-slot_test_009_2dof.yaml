# turned-slot_test_009: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000010: agent_radius=0.120 bar=0.665x0.090 aspect=7.389 slot=0.122x0.558 yaw=-0.634 room=2.778
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.075 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 36.326 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_009_2dof
bounds: [-1.539, -2.097, 1.539, 1.539]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.866, 0.992]
object: {name: bar, shape: {box: [0.665, 0.090, 0.100]}, start: [-0.206, 0.107, -0.634], mass: 0.3}
goal: {center: [-0.649, -1.514], size: [0.122, 0.100]}
obstacles:
  - {shape: {box: [2.978, 0.100, 0.300]}, pose: [-0.000, 1.439]}
  - {shape: {box: [0.100, 2.778, 0.300]}, pose: [1.439, -0.000]}
  - {shape: {box: [0.100, 2.778, 0.300]}, pose: [-1.439, -0.000]}
  - {shape: {box: [2.077, 0.658, 0.300]}, pose: [0.451, -1.718]}
  - {shape: {box: [0.779, 0.658, 0.300]}, pose: [-1.100, -1.718]}
  - {shape: {box: [0.122, 0.100, 0.300]}, pose: [-0.649, -1.997]}
