# turned-slot_test3_029: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000031: agent_radius=0.150 bar=0.786x0.086 aspect=9.140 slot=0.130x0.616 yaw=-1.103 room=2.808
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.073 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 63.197 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_029_2dof
bounds: [-1.554, -1.554, 1.554, 2.170]
robot: robots/disc_agent_r150.urdf
agent_start: [0.440, 0.047]
object: {name: bar, shape: {box: [0.786, 0.086, 0.100]}, start: [-0.184, 0.569, -1.103], mass: 0.3}
goal: {center: [-0.440, 1.527], size: [0.130, 0.100]}
obstacles:
  - {shape: {box: [3.008, 0.100, 0.300]}, pose: [0.000, -1.454]}
  - {shape: {box: [0.100, 2.808, 0.300]}, pose: [-1.454, 0.000]}
  - {shape: {box: [0.100, 2.808, 0.300]}, pose: [1.454, 0.000]}
  - {shape: {box: [0.999, 0.716, 0.300]}, pose: [-1.005, 1.762]}
  - {shape: {box: [1.879, 0.716, 0.300]}, pose: [0.565, 1.762]}
  - {shape: {box: [0.130, 0.100, 0.300]}, pose: [-0.440, 2.070]}
