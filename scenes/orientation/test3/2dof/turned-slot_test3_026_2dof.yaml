# turned-slot_test3_026: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000028: agent_radius=0.160 bar=0.974x0.100 aspect=9.740 slot=0.154x0.717 yaw=-0.388 room=3.086
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.080 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 22.231 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_026_2dof
bounds: [-1.693, -1.693, 1.693, 2.410]
robot: robots/disc_agent_r160.urdf
agent_start: [1.283, -1.087]
object: {name: bar, shape: {box: [0.974, 0.100, 0.100]}, start: [-0.634, -0.083, -0.388], mass: 0.3}
goal: {center: [0.539, 1.673], size: [0.154, 0.100]}
obstacles:
  - {shape: {box: [3.286, 0.100, 0.300]}, pose: [0.000, -1.593]}
  - {shape: {box: [0.100, 3.086, 0.300]}, pose: [-1.593, 0.000]}
  - {shape: {box: [0.100, 3.086, 0.300]}, pose: [1.593, 0.000]}
  - {shape: {box: [2.105, 0.817, 0.300]}, pose: [-0.591, 1.951]}
  - {shape: {box: [1.027, 0.817, 0.300]}, pose: [1.130, 1.951]}
  - {shape: {box: [0.154, 0.100, 0.300]}, pose: [0.539, 2.310]}
