# turned-slot_test3_061: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000065: agent_radius=0.130 bar=0.961x0.100 aspect=9.610 slot=0.146x0.711 yaw=0.877 room=3.456
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.080 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 50.248 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_061_2dof
bounds: [-1.878, -2.589, 1.878, 1.878]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.565, -0.610]
object: {name: bar, shape: {box: [0.961, 0.100, 0.100]}, start: [0.741, 0.403, 0.877], mass: 0.3}
goal: {center: [0.802, -1.858], size: [0.146, 0.100]}
obstacles:
  - {shape: {box: [3.656, 0.100, 0.300]}, pose: [-0.000, 1.778]}
  - {shape: {box: [0.100, 3.456, 0.300]}, pose: [1.778, -0.000]}
  - {shape: {box: [0.100, 3.456, 0.300]}, pose: [-1.778, -0.000]}
  - {shape: {box: [0.953, 0.811, 0.300]}, pose: [1.352, -2.134]}
  - {shape: {box: [2.557, 0.811, 0.300]}, pose: [-0.550, -2.134]}
  - {shape: {box: [0.146, 0.100, 0.300]}, pose: [0.802, -2.489]}
