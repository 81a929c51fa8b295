# turned-slot_test3_028: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000030: agent_radius=0.250 bar=1.020x0.227 aspect=4.493 slot=0.279x0.804 yaw=1.046 room=3.552
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.144 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 59.931 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_028_2dof
bounds: [-1.926, -2.730, 1.926, 1.926]
robot: robots/disc_agent_r250.urdf
agent_start: [1.039, -0.231]
object: {name: bar, shape: {box: [1.020, 0.227, 0.100]}, start: [-0.052, 1.138, -1.046], mass: 0.3}
goal: {center: [-0.737, -1.970], size: [0.279, 0.100]}
obstacles:
  - {shape: {box: [3.752, 0.100, 0.300]}, pose: [0.000, 1.826]}
  - {shape: {box: [0.100, 3.552, 0.300]}, pose: [-1.826, -0.000]}
  - {shape: {box: [0.100, 3.552, 0.300]}, pose: [1.826, -0.000]}
  - {shape: {box: [1.000, 0.904, 0.300]}, pose: [-1.376, -2.228]}
  - {shape: {box: [2.474, 0.904, 0.300]}, pose: [0.639, -2.228]}
  - {shape: {box: [0.279, 0.100, 0.300]}, pose: [-0.737, -2.630]}
