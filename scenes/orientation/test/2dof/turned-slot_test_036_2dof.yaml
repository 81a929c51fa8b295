# turned-slot_test_036: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000039: agent_radius=0.180 bar=0.827x0.122 aspect=6.779 slot=0.174x0.655 yaw=-0.898 room=3.224
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 51.452 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_036_2dof
bounds: [-1.762, -1.762, 1.762, 2.417]
robot: robots/disc_agent_r180.urdf
agent_start: [-0.653, 0.161]
object: {name: bar, shape: {box: [0.827, 0.122, 0.100]}, start: [-0.099, -1.008, -0.898], mass: 0.3}
goal: {center: [-0.668, 1.753], size: [0.174, 0.100]}
obstacles:
  - {shape: {box: [3.424, 0.100, 0.300]}, pose: [0.000, -1.662]}
  - {shape: {box: [0.100, 3.224, 0.300]}, pose: [-1.662, 0.000]}
  - {shape: {box: [0.100, 3.224, 0.300]}, pose: [1.662, 0.000]}
  - {shape: {box: [0.957, 0.755, 0.300]}, pose: [-1.234, 1.990]}
  - {shape: {box: [2.293, 0.755, 0.300]}, pose: [0.566, 1.990]}
  - {shape: {box: [0.174, 0.100, 0.300]}, pose: [-0.668, 2.317]}
