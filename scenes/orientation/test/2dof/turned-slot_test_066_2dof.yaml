# turned-slot_test_066: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000072: agent_radius=0.200 bar=1.020x0.164 aspect=6.220 slot=0.204x0.772 yaw=-0.656 room=3.650
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.112 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 37.586 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_066_2dof
bounds: [-1.975, -2.747, 1.975, 1.975]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.287, -0.131]
object: {name: bar, shape: {box: [1.020, 0.164, 0.100]}, start: [1.060, 1.341, 0.656], mass: 0.3}
goal: {center: [0.362, -1.987], size: [0.204, 0.100]}
obstacles:
  - {shape: {box: [3.850, 0.100, 0.300]}, pose: [0.000, 1.875]}
  - {shape: {box: [0.100, 3.650, 0.300]}, pose: [-1.875, -0.000]}
  - {shape: {box: [0.100, 3.650, 0.300]}, pose: [1.875, -0.000]}
  - {shape: {box: [2.185, 0.872, 0.300]}, pose: [-0.833, -2.261]}
  - {shape: {box: [1.461, 0.872, 0.300]}, pose: [1.195, -2.261]}
  - {shape: {box: [0.204, 0.100, 0.300]}, pose: [0.362, -2.647]}
