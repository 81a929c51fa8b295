# turned-slot_test3_051: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000054: agent_radius=0.240 bar=1.066x0.213 aspect=5.005 slot=0.251x0.820 yaw=0.491 room=3.482
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.137 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 28.132 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_051_2dof
bounds: [-1.891, -1.891, 1.891, 2.711]
robot: robots/disc_agent_r240.urdf
agent_start: [0.044, -1.274]
object: {name: bar, shape: {box: [1.066, 0.213, 0.100]}, start: [0.409, -0.385, -0.491], mass: 0.3}
goal: {center: [0.719, 1.928], size: [0.251, 0.100]}
obstacles:
  - {shape: {box: [3.682, 0.100, 0.300]}, pose: [-0.000, -1.791]}
  - {shape: {box: [0.100, 3.482, 0.300]}, pose: [1.791, 0.000]}
  - {shape: {box: [0.100, 3.482, 0.300]}, pose: [-1.791, 0.000]}
  - {shape: {box: [0.997, 0.920, 0.300]}, pose: [1.343, 2.201]}
  - {shape: {box: [2.435, 0.920, 0.300]}, pose: [-0.624, 2.201]}
  - {shape: {box: [0.251, 0.100, 0.300]}, pose: [0.719, 2.611]}
