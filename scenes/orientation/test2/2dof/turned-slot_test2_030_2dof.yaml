# turned-slot_test2_030: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000035: agent_radius=0.130 bar=0.836x0.085 aspect=9.835 slot=0.125x0.641 yaw=0.296 room=2.848
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.073 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 16.960 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_030_2dof
bounds: [-1.574, -1.574, 1.574, 2.215]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.173, 0.894]
object: {name: bar, shape: {box: [0.836, 0.085, 0.100]}, start: [0.093, -0.415, -0.296], mass: 0.3}
goal: {center: [-0.494, 1.547], size: [0.125, 0.100]}
obstacles:
  - {shape: {box: [3.048, 0.100, 0.300]}, pose: [-0.000, -1.474]}
  - {shape: {box: [0.100, 2.848, 0.300]}, pose: [1.474, 0.000]}
  - {shape: {box: [0.100, 2.848, 0.300]}, pose: [-1.474, 0.000]}
  - {shape: {box: [1.956, 0.741, 0.300]}, pose: [0.546, 1.795]}
  - {shape: {box: [0.968, 0.741, 0.300]}, pose: [-1.040, 1.795]}
  - {shape: {box: [0.125, 0.100, 0.300]}, pose: [-0.494, 2.115]}
