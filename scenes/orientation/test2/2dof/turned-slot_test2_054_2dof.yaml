# turned-slot_test2_054: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000061: agent_radius=0.140 bar=0.627x0.071 aspect=8.831 slot=0.109x0.530 yaw=-0.570 room=2.398
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.066 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 32.659 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_054_2dof
bounds: [-1.349, -1.349, 1.349, 1.879]
robot: robots/disc_agent_r140.urdf
agent_start: [0.565, -1.001]
object: {name: bar, shape: {box: [0.627, 0.071, 0.100]}, start: [-0.259, -0.137, 0.570], mass: 0.3}
goal: {center: [0.007, 1.315], size: [0.109, 0.100]}
obstacles:
  - {shape: {box: [2.598, 0.100, 0.300]}, pose: [-0.000, -1.249]}
  - {shape: {box: [0.100, 2.398, 0.300]}, pose: [1.249, 0.000]}
  - {shape: {box: [0.100, 2.398, 0.300]}, pose: [-1.249, 0.000]}
  - {shape: {box: [1.238, 0.630, 0.300]}, pose: [0.680, 1.514]}
  - {shape: {box: [1.252, 0.630, 0.300]}, pose: [-0.673, 1.514]}
  - {shape: {box: [0.109, 0.100, 0.300]}, pose: [0.007, 1.779]}
