# turned-slot_test_024: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000027: agent_radius=0.200 bar=0.646x0.090 aspect=7.178 slot=0.138x0.548 yaw=-0.250 room=2.462
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.075 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 14.324 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_024_2dof
bounds: [-1.381, -1.381, 1.381, 1.929]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.809, -0.375]
object: {name: bar, shape: {box: [0.646, 0.090, 0.100]}, start: [-0.253, -0.958, 0.250], mass: 0.3}
goal: {center: [-0.038, 1.356], size: [0.138, 0.100]}
obstacles:
  - {shape: {box: [2.662, 0.100, 0.300]}, pose: [-0.000, -1.281]}
  - {shape: {box: [0.100, 2.462, 0.300]}, pose: [1.281, 0.000]}
  - {shape: {box: [0.100, 2.462, 0.300]}, pose: [-1.281, 0.000]}
  - {shape: {box: [1.300, 0.648, 0.300]}, pose: [0.681, 1.555]}
  - {shape: {box: [1.224, 0.648, 0.300]}, pose: [-0.719, 1.555]}
  - {shape: {box: [0.138, 0.100, 0.300]}, pose: [-0.038, 1.829]}
