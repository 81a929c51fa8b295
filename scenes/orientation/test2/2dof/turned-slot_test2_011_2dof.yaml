# turned-slot_test2_011: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000013: agent_radius=0.250 bar=1.103x0.191 aspect=5.775 slot=0.241x0.828 yaw=0.432 room=3.530
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.126 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 24.752 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_011_2dof
bounds: [-1.915, -1.915, 1.915, 2.743]
robot: robots/disc_agent_r250.urdf
agent_start: [1.245, 0.205]
object: {name: bar, shape: {box: [1.103, 0.191, 0.100]}, start: [-0.565, -0.696, 0.432], mass: 0.3}
goal: {center: [0.525, 1.941], size: [0.241, 0.100]}
obstacles:
  - {shape: {box: [3.730, 0.100, 0.300]}, pose: [0.000, -1.815]}
  - {shape: {box: [0.100, 3.530, 0.300]}, pose: [-1.815, 0.000]}
  - {shape: {box: [0.100, 3.530, 0.300]}, pose: [1.815, 0.000]}
  - {shape: {box: [2.270, 0.928, 0.300]}, pose: [-0.730, 2.229]}
  - {shape: {box: [1.220, 0.928, 0.300]}, pose: [1.255, 2.229]}
  - {shape: {box: [0.241, 0.100, 0.300]}, pose: [0.525, 2.643]}
