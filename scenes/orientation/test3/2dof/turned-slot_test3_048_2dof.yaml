# turned-slot_test3_048: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000051: agent_radius=0.250 bar=0.822x0.102 aspect=8.059 slot=0.138x0.642 yaw=-0.787 room=3.366
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.081 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 45.092 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_048_2dof
bounds: [-1.833, -2.475, 1.833, 1.833]
robot: robots/disc_agent_r250.urdf
agent_start: [-0.413, -1.075]
object: {name: bar, shape: {box: [0.822, 0.102, 0.100]}, start: [-1.035, -0.368, 0.787], mass: 0.3}
goal: {center: [-0.407, -1.814], size: [0.138, 0.100]}
obstacles:
  - {shape: {box: [3.566, 0.100, 0.300]}, pose: [0.000, 1.733]}
  - {shape: {box: [0.100, 3.366, 0.300]}, pose: [-1.733, -0.000]}
  - {shape: {box: [0.100, 3.366, 0.300]}, pose: [1.733, -0.000]}
  - {shape: {box: [1.307, 0.742, 0.300]}, pose: [-1.130, -2.054]}
  - {shape: {box: [2.121, 0.742, 0.300]}, pose: [0.723, -2.054]}
  - {shape: {box: [0.138, 0.100, 0.300]}, pose: [-0.407, -2.375]}
