# turned-slot_test2_036: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000041: agent_radius=0.230 bar=0.757x0.113 aspect=6.699 slot=0.163x0.616 yaw=0.333 room=3.006
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.087 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 19.079 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_036_2dof
bounds: [-1.653, -2.269, 1.653, 1.653]
robot: robots/disc_agent_r230.urdf
agent_start: [-0.326, -0.657]
object: {name: bar, shape: {box: [0.757, 0.113, 0.100]}, start: [0.280, 0.008, -0.333], mass: 0.3}
goal: {center: [0.404, -1.640], size: [0.163, 0.100]}
obstacles:
  - {shape: {box: [3.206, 0.100, 0.300]}, pose: [0.000, 1.553]}
  - {shape: {box: [0.100, 3.006, 0.300]}, pose: [-1.553, -0.000]}
  - {shape: {box: [0.100, 3.006, 0.300]}, pose: [1.553, -0.000]}
  - {shape: {box: [1.926, 0.716, 0.300]}, pose: [-0.640, -1.861]}
  - {shape: {box: [1.118, 0.716, 0.300]}, pose: [1.044, -1.861]}
  - {shape: {box: [0.163, 0.100, 0.300]}, pose: [0.404, -2.169]}
