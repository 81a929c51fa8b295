# turned-slot_dev_009: orientation dev problem of `regrasp scenes --family turned-slot --set dev`. The 2-DoF twin.
# turned-slot seed 9: agent_radius=0.120 bar=0.677x0.105 aspect=6.448 slot=0.145x0.571 yaw=0.919 room=2.570
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.082 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 52.655 deg from the wall, >= 25 deg off the axis
name: turned-slot_dev_009_2dof
bounds: [-1.435, -2.006, 1.435, 1.435]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.392, 0.600]
object: {name: bar, shape: {box: [0.677, 0.105, 0.100]}, start: [0.289, 0.273, 0.919], mass: 0.3}
goal: {center: [-0.119, -1.417], size: [0.145, 0.100]}
obstacles:
  - {shape: {box: [2.770, 0.100, 0.300]}, pose: [-0.000, 1.335]}
  - {shape: {box: [0.100, 2.570, 0.300]}, pose: [1.335, -0.000]}
  - {shape: {box: [0.100, 2.570, 0.300]}, pose: [-1.335, -0.000]}
  - {shape: {box: [1.432, 0.671, 0.300]}, pose: [0.669, -1.620]}
  - {shape: {box: [1.194, 0.671, 0.300]}, pose: [-0.788, -1.620]}
  - {shape: {box: [0.145, 0.100, 0.300]}, pose: [-0.119, -1.906]}
