# turned-slot_test2_033: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000038: agent_radius=0.250 bar=0.819x0.130 aspect=6.300 slot=0.172x0.655 yaw=0.592 room=3.352
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.095 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 33.919 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_033_2dof
bounds: [-1.826, -1.826, 1.826, 2.481]
robot: robots/disc_agent_r250.urdf
agent_start: [1.140, 1.326]
object: {name: bar, shape: {box: [0.819, 0.130, 0.100]}, start: [0.492, -0.827, 0.592], mass: 0.3}
goal: {center: [-0.791, 1.821], size: [0.172, 0.100]}
obstacles:
  - {shape: {box: [3.552, 0.100, 0.300]}, pose: [0.000, -1.726]}
  - {shape: {box: [0.100, 3.352, 0.300]}, pose: [-1.726, 0.000]}
  - {shape: {box: [0.100, 3.352, 0.300]}, pose: [1.726, 0.000]}
  - {shape: {box: [0.899, 0.755, 0.300]}, pose: [-1.327, 2.054]}
  - {shape: {box: [2.481, 0.755, 0.300]}, pose: [0.536, 2.054]}
  - {shape: {box: [0.172, 0.100, 0.300]}, pose: [-0.791, 2.381]}
