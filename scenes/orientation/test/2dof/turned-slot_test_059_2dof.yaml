# turned-slot_test_059: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000065: agent_radius=0.240 bar=0.648x0.127 aspect=5.102 slot=0.183x0.568 yaw=0.645 room=2.832
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.094 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 36.956 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_059_2dof
bounds: [-1.566, -1.566, 1.566, 2.134]
robot: robots/disc_agent_r240.urdf
agent_start: [-0.011, 0.876]
object: {name: bar, shape: {box: [0.648, 0.127, 0.100]}, start: [0.069, -0.069, -0.645], mass: 0.3}
goal: {center: [-0.480, 1.560], size: [0.183, 0.100]}
obstacles:
  - {shape: {box: [3.032, 0.100, 0.300]}, pose: [-0.000, -1.466]}
  - {shape: {box: [0.100, 2.832, 0.300]}, pose: [1.466, 0.000]}
  - {shape: {box: [0.100, 2.832, 0.300]}, pose: [-1.466, 0.000]}
  - {shape: {box: [1.905, 0.668, 0.300]}, pose: [0.564, 1.750]}
  - {shape: {box: [0.945, 0.668, 0.300]}, pose: [-1.044, 1.750]}
  - {shape: {box: [0.183, 0.100, 0.300]}, pose: [-0.480, 2.034]}
