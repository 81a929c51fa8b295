# turned-slot_test3_006: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000006: agent_radius=0.180 bar=1.100x0.135 aspect=8.148 slot=0.189x0.798 yaw=-0.736 room=3.444
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.098 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 42.170 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_006_2dof
bounds: [-1.872, -1.872, 1.872, 2.670]
robot: robots/disc_agent_r180.urdf
agent_start: [-0.675, 0.179]
object: {name: bar, shape: {box: [1.100, 0.135, 0.100]}, start: [0.925, -1.167, -0.736], mass: 0.3}
goal: {center: [-0.616, 1.870], size: [0.189, 0.100]}
obstacles:
  - {shape: {box: [3.644, 0.100, 0.300]}, pose: [0.000, -1.772]}
  - {shape: {box: [0.100, 3.444, 0.300]}, pose: [-1.772, 0.000]}
  - {shape: {box: [0.100, 3.444, 0.300]}, pose: [1.772, 0.000]}
  - {shape: {box: [1.112, 0.898, 0.300]}, pose: [-1.266, 2.171]}
  - {shape: {box: [2.344, 0.898, 0.300]}, pose: [0.650, 2.171]}
  - {shape: {box: [0.189, 0.100, 0.300]}, pose: [-0.616, 2.570]}
