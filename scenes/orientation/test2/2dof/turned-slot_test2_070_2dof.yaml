# turned-slot_test2_070: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000079: agent_radius=0.170 bar=1.091x0.144 aspect=7.576 slot=0.180x0.798 yaw=0.989 room=3.414
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.102 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 56.666 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_070_2dof
bounds: [-1.857, -1.857, 1.857, 2.655]
robot: robots/disc_agent_r170.urdf
agent_start: [0.376, -0.746]
object: {name: bar, shape: {box: [1.091, 0.144, 0.100]}, start: [-0.562, 0.459, 0.989], mass: 0.3}
goal: {center: [-0.496, 1.859], size: [0.180, 0.100]}
obstacles:
  - {shape: {box: [3.614, 0.100, 0.300]}, pose: [0.000, -1.757]}
  - {shape: {box: [0.100, 3.414, 0.300]}, pose: [-1.757, 0.000]}
  - {shape: {box: [0.100, 3.414, 0.300]}, pose: [1.757, 0.000]}
  - {shape: {box: [1.221, 0.898, 0.300]}, pose: [-1.197, 2.156]}
  - {shape: {box: [2.213, 0.898, 0.300]}, pose: [0.701, 2.156]}
  - {shape: {box: [0.180, 0.100, 0.300]}, pose: [-0.496, 2.555]}
