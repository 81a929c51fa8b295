# turned-slot_test_035: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000038: agent_radius=0.140 bar=1.147x0.282 aspect=4.067 slot=0.326x0.895 yaw=0.817 room=3.576
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.171 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 46.811 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_035_2dof
bounds: [-1.938, -1.938, 1.938, 2.833]
robot: robots/disc_agent_r140.urdf
agent_start: [0.265, 0.304]
object: {name: bar, shape: {box: [1.147, 0.282, 0.100]}, start: [-0.127, -0.730, 0.817], mass: 0.3}
goal: {center: [0.114, 2.009], size: [0.326, 0.100]}
obstacles:
  - {shape: {box: [3.776, 0.100, 0.300]}, pose: [0.000, -1.838]}
  - {shape: {box: [0.100, 3.576, 0.300]}, pose: [-1.838, 0.000]}
  - {shape: {box: [0.100, 3.576, 0.300]}, pose: [1.838, 0.000]}
  - {shape: {box: [1.839, 0.995, 0.300]}, pose: [-0.969, 2.286]}
  - {shape: {box: [1.611, 0.995, 0.300]}, pose: [1.083, 2.286]}
  - {shape: {box: [0.326, 0.100, 0.300]}, pose: [0.114, 2.733]}
