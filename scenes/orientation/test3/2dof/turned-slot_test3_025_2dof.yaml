# turned-slot_test3_025: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000027: agent_radius=0.150 bar=0.684x0.120 aspect=5.700 slot=0.152x0.582 yaw=-0.325 room=2.596
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.090 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 18.621 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_025_2dof
bounds: [-1.448, -2.030, 1.448, 1.448]
robot: robots/disc_agent_r150.urdf
agent_start: [1.023, 1.011]
object: {name: bar, shape: {box: [0.684, 0.120, 0.100]}, start: [0.038, 0.510, 0.325], mass: 0.3}
goal: {center: [0.004, -1.438], size: [0.152, 0.100]}
obstacles:
  - {shape: {box: [2.796, 0.100, 0.300]}, pose: [0.000, 1.348]}
  - {shape: {box: [0.100, 2.596, 0.300]}, pose: [-1.348, -0.000]}
  - {shape: {box: [0.100, 2.596, 0.300]}, pose: [1.348, -0.000]}
  - {shape: {box: [1.326, 0.682, 0.300]}, pose: [-0.735, -1.639]}
  - {shape: {box: [1.318, 0.682, 0.300]}, pose: [0.739, -1.639]}
  - {shape: {box: [0.152, 0.100, 0.300]}, pose: [0.004, -1.930]}
