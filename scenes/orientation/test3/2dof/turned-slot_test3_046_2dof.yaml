# turned-slot_test3_046: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000049: agent_radius=0.220 bar=1.096x0.163 aspect=6.724 slot=0.205x0.810 yaw=-0.048 room=3.768
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.112 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 2.750 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_046_2dof
bounds: [-2.034, -2.844, 2.034, 2.034]
robot: robots/disc_agent_r220.urdf
agent_start: [-0.961, 0.913]
object: {name: bar, shape: {box: [1.096, 0.163, 0.100]}, start: [-0.112, 0.240, -0.048], mass: 0.3}
goal: {center: [0.053, -2.046], size: [0.205, 0.100]}
obstacles:
  - {shape: {box: [3.968, 0.100, 0.300]}, pose: [-0.000, 1.934]}
  - {shape: {box: [0.100, 3.768, 0.300]}, pose: [1.934, -0.000]}
  - {shape: {box: [0.100, 3.768, 0.300]}, pose: [-1.934, -0.000]}
  - {shape: {box: [1.829, 0.910, 0.300]}, pose: [1.070, -2.339]}
  - {shape: {box: [1.935, 0.910, 0.300]}, pose: [-1.017, -2.339]}
  - {shape: {box: [0.205, 0.100, 0.300]}, pose: [0.053, -2.744]}
