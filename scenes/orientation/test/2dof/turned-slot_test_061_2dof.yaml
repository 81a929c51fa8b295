# turned-slot_test_061: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000067: agent_radius=0.100 bar=1.055x0.165 aspect=6.394 slot=0.199x0.791 yaw=0.566 room=3.418
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.113 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 32.429 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_061_2dof
bounds: [-1.859, -1.859, 1.859, 2.650]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.491, 0.095]
object: {name: bar, shape: {box: [1.055, 0.165, 0.100]}, start: [0.806, -0.605, 0.566], mass: 0.3}
goal: {center: [-0.327, 1.872], size: [0.199, 0.100]}
obstacles:
  - {shape: {box: [3.618, 0.100, 0.300]}, pose: [0.000, -1.759]}
  - {shape: {box: [0.100, 3.418, 0.300]}, pose: [-1.759, 0.000]}
  - {shape: {box: [0.100, 3.418, 0.300]}, pose: [1.759, 0.000]}
  - {shape: {box: [1.383, 0.891, 0.300]}, pose: [-1.118, 2.155]}
  - {shape: {box: [2.037, 0.891, 0.300]}, pose: [0.791, 2.155]}
  - {shape: {box: [0.199, 0.100, 0.300]}, pose: [-0.327, 2.550]}
