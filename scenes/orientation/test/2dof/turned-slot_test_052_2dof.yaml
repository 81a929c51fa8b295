# turned-slot_test_052: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000058: agent_radius=0.220 bar=0.850x0.126 aspect=6.746 slot=0.164x0.668 yaw=-0.572 room=3.124
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.093 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 32.773 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_052_2dof
bounds: [-1.712, -1.712, 1.712, 2.380]
robot: robots/disc_agent_r220.urdf
agent_start: [0.041, 0.713]
object: {name: bar, shape: {box: [0.850, 0.126, 0.100]}, start: [0.448, -0.188, -0.572], mass: 0.3}
goal: {center: [0.018, 1.705], size: [0.164, 0.100]}
obstacles:
  - {shape: {box: [3.324, 0.100, 0.300]}, pose: [0.000, -1.612]}
  - {shape: {box: [0.100, 3.124, 0.300]}, pose: [-1.612, 0.000]}
  - {shape: {box: [0.100, 3.124, 0.300]}, pose: [1.612, 0.000]}
  - {shape: {box: [1.598, 0.768, 0.300]}, pose: [-0.863, 1.946]}
  - {shape: {box: [1.562, 0.768, 0.300]}, pose: [0.881, 1.946]}
  - {shape: {box: [0.164, 0.100, 0.300]}, pose: [0.018, 2.280]}
