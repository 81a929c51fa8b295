# turned-slot_test3_005: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000005: agent_radius=0.170 bar=0.947x0.103 aspect=9.194 slot=0.147x0.705 yaw=-0.655 room=3.076
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.081 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 37.529 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_005_2dof
bounds: [-1.688, -2.393, 1.688, 1.688]
robot: robots/disc_agent_r170.urdf
agent_start: [1.304, 0.142]
object: {name: bar, shape: {box: [0.947, 0.103, 0.100]}, start: [0.176, -0.313, 0.655], mass: 0.3}
goal: {center: [-0.366, -1.669], size: [0.147, 0.100]}
obstacles:
  - {shape: {box: [3.276, 0.100, 0.300]}, pose: [0.000, 1.588]}
  - {shape: {box: [0.100, 3.076, 0.300]}, pose: [-1.588, -0.000]}
  - {shape: {box: [0.100, 3.076, 0.300]}, pose: [1.588, -0.000]}
  - {shape: {box: [1.199, 0.805, 0.300]}, pose: [-1.039, -1.941]}
  - {shape: {box: [1.931, 0.805, 0.300]}, pose: [0.673, -1.941]}
  - {shape: {box: [0.147, 0.100, 0.300]}, pose: [-0.366, -2.293]}
