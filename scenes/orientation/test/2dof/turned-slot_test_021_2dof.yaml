# turned-slot_test_021: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000023: agent_radius=0.140 bar=0.628x0.078 aspect=8.051 slot=0.114x0.533 yaw=0.949 room=2.216
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.069 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 54.374 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_021_2dof
bounds: [-1.258, -1.258, 1.258, 1.791]
robot: robots/disc_agent_r140.urdf
agent_start: [-0.241, -0.730]
object: {name: bar, shape: {box: [0.628, 0.078, 0.100]}, start: [0.483, -0.195, -0.949], mass: 0.3}
goal: {center: [-0.213, 1.227], size: [0.114, 0.100]}
obstacles:
  - {shape: {box: [2.416, 0.100, 0.300]}, pose: [-0.000, -1.158]}
  - {shape: {box: [0.100, 2.216, 0.300]}, pose: [1.158, 0.000]}
  - {shape: {box: [0.100, 2.216, 0.300]}, pose: [-1.158, 0.000]}
  - {shape: {box: [1.364, 0.633, 0.300]}, pose: [0.526, 1.425]}
  - {shape: {box: [0.938, 0.633, 0.300]}, pose: [-0.739, 1.425]}
  - {shape: {box: [0.114, 0.100, 0.300]}, pose: [-0.213, 1.691]}
