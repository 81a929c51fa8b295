# turned-slot_test_062: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000068: agent_radius=0.170 bar=0.738x0.121 aspect=6.099 slot=0.179x0.610 yaw=0.680 room=2.920
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 38.961 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_062_2dof
bounds: [-1.610, -1.610, 1.610, 2.220]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.044, -0.062]
object: {name: bar, shape: {box: [0.738, 0.121, 0.100]}, start: [-0.578, -0.756, -0.680], mass: 0.3}
goal: {center: [0.687, 1.601], size: [0.179, 0.100]}
obstacles:
  - {shape: {box: [3.120, 0.100, 0.300]}, pose: [-0.000, -1.510]}
  - {shape: {box: [0.100, 2.920, 0.300]}, pose: [1.510, 0.000]}
  - {shape: {box: [0.100, 2.920, 0.300]}, pose: [-1.510, 0.000]}
  - {shape: {box: [0.784, 0.710, 0.300]}, pose: [1.168, 1.815]}
  - {shape: {box: [2.158, 0.710, 0.300]}, pose: [-0.481, 1.815]}
  - {shape: {box: [0.179, 0.100, 0.300]}, pose: [0.687, 2.120]}
