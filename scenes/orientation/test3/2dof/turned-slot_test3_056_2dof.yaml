# turned-slot_test3_056: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000060: agent_radius=0.180 bar=0.837x0.089 aspect=9.404 slot=0.123x0.644 yaw=-0.468 room=2.748
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.075 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 26.814 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_056_2dof
bounds: [-1.524, -2.168, 1.524, 1.524]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.061, 0.135]
object: {name: bar, shape: {box: [0.837, 0.089, 0.100]}, start: [0.021, -0.591, -0.468], mass: 0.3}
goal: {center: [-0.203, -1.499], size: [0.123, 0.100]}
obstacles:
  - {shape: {box: [2.948, 0.100, 0.300]}, pose: [-0.000, 1.424]}
  - {shape: {box: [0.100, 2.748, 0.300]}, pose: [1.424, -0.000]}
  - {shape: {box: [0.100, 2.748, 0.300]}, pose: [-1.424, -0.000]}
  - {shape: {box: [1.616, 0.744, 0.300]}, pose: [0.666, -1.746]}
  - {shape: {box: [1.210, 0.744, 0.300]}, pose: [-0.869, -1.746]}
  - {shape: {box: [0.123, 0.100, 0.300]}, pose: [-0.203, -2.068]}
