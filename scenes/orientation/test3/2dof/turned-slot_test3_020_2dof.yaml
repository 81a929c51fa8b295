# turned-slot_test3_020: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000020: agent_radius=0.230 bar=0.827x0.159 aspect=5.201 slot=0.201x0.674 yaw=-0.516 room=3.212
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.110 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 29.565 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_020_2dof
bounds: [-1.756, -1.756, 1.756, 2.430]
robot: robots/disc_agent_r230.urdf
agent_start: [-0.428, 1.243]
object: {name: bar, shape: {box: [0.827, 0.159, 0.100]}, start: [-0.159, 0.271, 0.516], mass: 0.3}
goal: {center: [0.742, 1.766], size: [0.201, 0.100]}
obstacles:
  - {shape: {box: [3.412, 0.100, 0.300]}, pose: [-0.000, -1.656]}
  - {shape: {box: [0.100, 3.212, 0.300]}, pose: [1.656, 0.000]}
  - {shape: {box: [0.100, 3.212, 0.300]}, pose: [-1.656, 0.000]}
  - {shape: {box: [0.864, 0.774, 0.300]}, pose: [1.274, 1.993]}
  - {shape: {box: [2.348, 0.774, 0.300]}, pose: [-0.532, 1.993]}
  - {shape: {box: [0.201, 0.100, 0.300]}, pose: [0.742, 2.330]}
