# turned-slot_test2_027: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000031: agent_radius=0.140 bar=0.694x0.105 aspect=6.610 slot=0.157x0.579 yaw=0.342 room=2.670
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.082 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 19.595 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_027_2dof
bounds: [-1.485, -1.485, 1.485, 2.064]
robot: robots/disc_agent_r140.urdf
agent_start: [0.150, -1.025]
object: {name: bar, shape: {box: [0.694, 0.105, 0.100]}, start: [0.459, 0.423, -0.342], mass: 0.3}
goal: {center: [0.348, 1.467], size: [0.157, 0.100]}
obstacles:
  - {shape: {box: [2.870, 0.100, 0.300]}, pose: [-0.000, -1.385]}
  - {shape: {box: [0.100, 2.670, 0.300]}, pose: [1.385, 0.000]}
  - {shape: {box: [0.100, 2.670, 0.300]}, pose: [-1.385, 0.000]}
  - {shape: {box: [1.009, 0.679, 0.300]}, pose: [0.931, 1.674]}
  - {shape: {box: [1.705, 0.679, 0.300]}, pose: [-0.583, 1.674]}
  - {shape: {box: [0.157, 0.100, 0.300]}, pose: [0.348, 1.964]}
