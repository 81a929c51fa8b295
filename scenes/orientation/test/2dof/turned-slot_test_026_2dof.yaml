# turned-slot_test_026: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000029: agent_radius=0.200 bar=0.963x0.162 aspect=5.944 slot=0.214x0.743 yaw=-1.111 room=3.430
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.111 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 63.656 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_026_2dof
bounds: [-1.865, -1.865, 1.865, 2.608]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.089, -0.890]
object: {name: bar, shape: {box: [0.963, 0.162, 0.100]}, start: [-0.461, -0.452, -1.111], mass: 0.3}
goal: {center: [0.653, 1.876], size: [0.214, 0.100]}
obstacles:
  - {shape: {box: [3.630, 0.100, 0.300]}, pose: [0.000, -1.765]}
  - {shape: {box: [0.100, 3.430, 0.300]}, pose: [-1.765, 0.000]}
  - {shape: {box: [0.100, 3.430, 0.300]}, pose: [1.765, 0.000]}
  - {shape: {box: [2.361, 0.843, 0.300]}, pose: [-0.635, 2.137]}
  - {shape: {box: [1.055, 0.843, 0.300]}, pose: [1.288, 2.137]}
  - {shape: {box: [0.214, 0.100, 0.300]}, pose: [0.653, 2.508]}
