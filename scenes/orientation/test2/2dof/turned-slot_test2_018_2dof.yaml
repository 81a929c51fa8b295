# turned-slot_test2_018: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000020: agent_radius=0.160 bar=1.117x0.191 aspect=5.848 slot=0.237x0.835 yaw=-0.563 room=3.838
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.126 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 32.258 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_018_2dof
bounds: [-2.069, -2.904, 2.069, 2.069]
robot: robots/disc_agent_r160.urdf
agent_start: [1.334, 0.720]
object: {name: bar, shape: {box: [1.117, 0.191, 0.100]}, start: [0.556, 0.871, -0.563], mass: 0.3}
goal: {center: [0.487, -2.095], size: [0.237, 0.100]}
obstacles:
  - {shape: {box: [4.038, 0.100, 0.300]}, pose: [-0.000, 1.969]}
  - {shape: {box: [0.100, 3.838, 0.300]}, pose: [1.969, -0.000]}
  - {shape: {box: [0.100, 3.838, 0.300]}, pose: [-1.969, -0.000]}
  - {shape: {box: [1.414, 0.935, 0.300]}, pose: [1.312, -2.387]}
  - {shape: {box: [2.388, 0.935, 0.300]}, pose: [-0.825, -2.387]}
  - {shape: {box: [0.237, 0.100, 0.300]}, pose: [0.487, -2.804]}
