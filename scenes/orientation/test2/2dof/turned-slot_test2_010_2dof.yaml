# turned-slot_test2_010: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000012: agent_radius=0.110 bar=0.970x0.162 aspect=5.988 slot=0.194x0.746 yaw=-0.709 room=3.150
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.111 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 40.623 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_010_2dof
bounds: [-1.725, -2.471, 1.725, 1.725]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.020, 0.453]
object: {name: bar, shape: {box: [0.970, 0.162, 0.100]}, start: [0.693, -0.233, 0.709], mass: 0.3}
goal: {center: [0.760, -1.736], size: [0.194, 0.100]}
obstacles:
  - {shape: {box: [3.350, 0.100, 0.300]}, pose: [0.000, 1.625]}
  - {shape: {box: [0.100, 3.150, 0.300]}, pose: [-1.625, -0.000]}
  - {shape: {box: [0.100, 3.150, 0.300]}, pose: [1.625, -0.000]}
  - {shape: {box: [2.338, 0.846, 0.300]}, pose: [-0.506, -1.998]}
  - {shape: {box: [0.818, 0.846, 0.300]}, pose: [1.266, -1.998]}
  - {shape: {box: [0.194, 0.100, 0.300]}, pose: [0.760, -2.371]}
