# turned-slot_test_017: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000019: agent_radius=0.180 bar=0.960x0.131 aspect=7.328 slot=0.171x0.726 yaw=0.725 room=3.126
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.096 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 41.539 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_017_2dof
bounds: [-1.713, -1.713, 1.713, 2.439]
robot: robots/disc_agent_r180.urdf
agent_start: [-0.567, 0.628]
object: {name: bar, shape: {box: [0.960, 0.131, 0.100]}, start: [-0.194, -0.266, 0.725], mass: 0.3}
goal: {center: [-0.162, 1.709], size: [0.171, 0.100]}
obstacles:
  - {shape: {box: [3.326, 0.100, 0.300]}, pose: [0.000, -1.613]}
  - {shape: {box: [0.100, 3.126, 0.300]}, pose: [-1.613, 0.000]}
  - {shape: {box: [0.100, 3.126, 0.300]}, pose: [1.613, 0.000]}
  - {shape: {box: [1.416, 0.826, 0.300]}, pose: [-0.955, 1.976]}
  - {shape: {box: [1.740, 0.826, 0.300]}, pose: [0.793, 1.976]}
  - {shape: {box: [0.171, 0.100, 0.300]}, pose: [-0.162, 2.339]}
