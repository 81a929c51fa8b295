# turned-slot_test2_015: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000017: agent_radius=0.240 bar=0.689x0.130 aspect=5.300 slot=0.180x0.590 yaw=0.135 room=3.158
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.095 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 7.735 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_015_2dof
bounds: [-1.729, -2.319, 1.729, 1.729]
robot: robots/disc_agent_r240.urdf
agent_start: [0.123, -0.979]
object: {name: bar, shape: {box: [0.689, 0.130, 0.100]}, start: [1.091, 1.107, 0.135], mass: 0.3}
goal: {center: [0.459, -1.724], size: [0.180, 0.100]}
obstacles:
  - {shape: {box: [3.358, 0.100, 0.300]}, pose: [-0.000, 1.629]}
  - {shape: {box: [0.100, 3.158, 0.300]}, pose: [1.629, -0.000]}
  - {shape: {box: [0.100, 3.158, 0.300]}, pose: [-1.629, -0.000]}
  - {shape: {box: [1.130, 0.690, 0.300]}, pose: [1.114, -1.924]}
  - {shape: {box: [2.048, 0.690, 0.300]}, pose: [-0.655, -1.924]}
  - {shape: {box: [0.180, 0.100, 0.300]}, pose: [0.459, -2.219]}
