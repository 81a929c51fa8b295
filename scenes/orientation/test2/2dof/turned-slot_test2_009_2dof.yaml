# turned-slot_test2_009: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000011: agent_radius=0.220 bar=1.090x0.222 aspect=4.910 slot=0.274x0.836 yaw=-0.295 room=3.570
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.141 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 16.902 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_009_2dof
bounds: [-1.935, -1.935, 1.935, 2.771]
robot: robots/disc_agent_r220.urdf
agent_start: [0.746, 0.357]
object: {name: bar, shape: {box: [1.090, 0.222, 0.100]}, start: [0.743, -1.249, 0.295], mass: 0.3}
goal: {center: [0.240, 1.976], size: [0.274, 0.100]}
obstacles:
  - {shape: {box: [3.770, 0.100, 0.300]}, pose: [-0.000, -1.835]}
  - {shape: {box: [0.100, 3.570, 0.300]}, pose: [1.835, 0.000]}
  - {shape: {box: [0.100, 3.570, 0.300]}, pose: [-1.835, 0.000]}
  - {shape: {box: [1.508, 0.936, 0.300]}, pose: [1.131, 2.253]}
  - {shape: {box: [1.988, 0.936, 0.300]}, pose: [-0.891, 2.253]}
  - {shape: {box: [0.274, 0.100, 0.300]}, pose: [0.240, 2.671]}
