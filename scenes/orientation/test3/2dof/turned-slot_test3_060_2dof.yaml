# turned-slot_test3_060: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000064: agent_radius=0.120 bar=0.789x0.081 aspect=9.741 slot=0.135x0.616 yaw=1.058 room=2.750
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.071 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 60.619 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_060_2dof
bounds: [-1.525, -1.525, 1.525, 2.141]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.213, 0.212]
object: {name: bar, shape: {box: [0.789, 0.081, 0.100]}, start: [0.762, -0.219, -1.058], mass: 0.3}
goal: {center: [0.632, 1.496], size: [0.135, 0.100]}
obstacles:
  - {shape: {box: [2.950, 0.100, 0.300]}, pose: [-0.000, -1.425]}
  - {shape: {box: [0.100, 2.750, 0.300]}, pose: [1.425, 0.000]}
  - {shape: {box: [0.100, 2.750, 0.300]}, pose: [-1.425, 0.000]}
  - {shape: {box: [0.776, 0.716, 0.300]}, pose: [1.087, 1.733]}
  - {shape: {box: [2.040, 0.716, 0.300]}, pose: [-0.455, 1.733]}
  - {shape: {box: [0.135, 0.100, 0.300]}, pose: [0.632, 2.041]}
