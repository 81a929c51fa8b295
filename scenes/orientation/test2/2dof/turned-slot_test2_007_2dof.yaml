# turned-slot_test2_007: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000009: agent_radius=0.210 bar=0.639x0.157 aspect=4.070 slot=0.197x0.579 yaw=0.148 room=2.848
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.109 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 8.480 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_007_2dof
bounds: [-1.574, -2.153, 1.574, 1.574]
robot: robots/disc_agent_r210.urdf
agent_start: [0.216, -0.822]
object: {name: bar, shape: {box: [0.639, 0.157, 0.100]}, start: [0.468, 0.386, 0.148], mass: 0.3}
goal: {center: [0.353, -1.583], size: [0.197, 0.100]}
obstacles:
  - {shape: {box: [3.048, 0.100, 0.300]}, pose: [-0.000, 1.474]}
  - {shape: {box: [0.100, 2.848, 0.300]}, pose: [1.474, -0.000]}
  - {shape: {box: [0.100, 2.848, 0.300]}, pose: [-1.474, -0.000]}
  - {shape: {box: [1.073, 0.679, 0.300]}, pose: [0.988, -1.764]}
  - {shape: {box: [1.779, 0.679, 0.300]}, pose: [-0.635, -1.764]}
  - {shape: {box: [0.197, 0.100, 0.300]}, pose: [0.353, -2.053]}
