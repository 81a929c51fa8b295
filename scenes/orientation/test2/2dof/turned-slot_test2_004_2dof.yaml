# turned-slot_test2_004: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000005: agent_radius=0.220 bar=0.721x0.127 aspect=5.677 slot=0.177x0.605 yaw=-0.513 room=2.798
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.094 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 29.393 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_004_2dof
bounds: [-1.549, -2.154, 1.549, 1.549]
robot: robots/disc_agent_r220.urdf
agent_start: [-0.291, -0.923]
object: {name: bar, shape: {box: [0.721, 0.127, 0.100]}, start: [0.720, -0.022, 0.513], mass: 0.3}
goal: {center: [0.101, -1.543], size: [0.177, 0.100]}
obstacles:
  - {shape: {box: [2.998, 0.100, 0.300]}, pose: [0.000, 1.449]}
  - {shape: {box: [0.100, 2.798, 0.300]}, pose: [-1.449, -0.000]}
  - {shape: {box: [0.100, 2.798, 0.300]}, pose: [1.449, -0.000]}
  - {shape: {box: [1.512, 0.705, 0.300]}, pose: [-0.743, -1.752]}
  - {shape: {box: [1.310, 0.705, 0.300]}, pose: [0.844, -1.752]}
  - {shape: {box: [0.177, 0.100, 0.300]}, pose: [0.101, -2.054]}
