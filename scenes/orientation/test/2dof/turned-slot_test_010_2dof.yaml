# turned-slot_test_010: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000011: agent_radius=0.180 bar=1.064x0.172 aspect=6.186 slot=0.228x0.798 yaw=0.836 room=3.586
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.116 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 47.899 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_010_2dof
bounds: [-1.943, -1.943, 1.943, 2.741]
robot: robots/disc_agent_r180.urdf
agent_start: [-0.343, 0.729]
object: {name: bar, shape: {box: [1.064, 0.172, 0.100]}, start: [-0.441, -0.130, -0.836], mass: 0.3}
goal: {center: [-0.183, 1.959], size: [0.228, 0.100]}
obstacles:
  - {shape: {box: [3.786, 0.100, 0.300]}, pose: [-0.000, -1.843]}
  - {shape: {box: [0.100, 3.586, 0.300]}, pose: [1.843, 0.000]}
  - {shape: {box: [0.100, 3.586, 0.300]}, pose: [-1.843, 0.000]}
  - {shape: {box: [1.962, 0.898, 0.300]}, pose: [0.912, 2.242]}
  - {shape: {box: [1.596, 0.898, 0.300]}, pose: [-1.095, 2.242]}
  - {shape: {box: [0.228, 0.100, 0.300]}, pose: [-0.183, 2.641]}
