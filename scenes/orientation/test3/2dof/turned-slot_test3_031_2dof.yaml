# turned-slot_test3_031: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000033: agent_radius=0.120 bar=0.842x0.085 aspect=9.906 slot=0.117x0.644 yaw=0.792 room=3.026
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.073 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 45.378 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_031_2dof
bounds: [-1.663, -1.663, 1.663, 2.307]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.694, 0.272]
object: {name: bar, shape: {box: [0.842, 0.085, 0.100]}, start: [-0.976, -0.638, -0.792], mass: 0.3}
goal: {center: [0.442, 1.636], size: [0.117, 0.100]}
obstacles:
  - {shape: {box: [3.226, 0.100, 0.300]}, pose: [-0.000, -1.563]}
  - {shape: {box: [0.100, 3.026, 0.300]}, pose: [1.563, 0.000]}
  - {shape: {box: [0.100, 3.026, 0.300]}, pose: [-1.563, 0.000]}
  - {shape: {box: [1.112, 0.744, 0.300]}, pose: [1.057, 1.885]}
  - {shape: {box: [1.997, 0.744, 0.300]}, pose: [-0.615, 1.885]}
  - {shape: {box: [0.117, 0.100, 0.300]}, pose: [0.442, 2.207]}
