# turned-slot_test_022: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000025: agent_radius=0.100 bar=0.787x0.150 aspect=5.247 slot=0.208x0.649 yaw=-0.208 room=3.124
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.105 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 11.918 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_022_2dof
bounds: [-1.712, -1.712, 1.712, 2.361]
robot: robots/disc_agent_r100.urdf
agent_start: [0.386, -0.334]
object: {name: bar, shape: {box: [0.787, 0.150, 0.100]}, start: [0.840, 0.458, -0.208], mass: 0.3}
goal: {center: [0.090, 1.717], size: [0.208, 0.100]}
obstacles:
  - {shape: {box: [3.324, 0.100, 0.300]}, pose: [0.000, -1.612]}
  - {shape: {box: [0.100, 3.124, 0.300]}, pose: [-1.612, 0.000]}
  - {shape: {box: [0.100, 3.124, 0.300]}, pose: [1.612, 0.000]}
  - {shape: {box: [1.648, 0.749, 0.300]}, pose: [-0.838, 1.937]}
  - {shape: {box: [1.468, 0.749, 0.300]}, pose: [0.928, 1.937]}
  - {shape: {box: [0.208, 0.100, 0.300]}, pose: [0.090, 2.261]}
