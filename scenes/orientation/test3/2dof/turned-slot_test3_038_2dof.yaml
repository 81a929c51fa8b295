# turned-slot_test3_038: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000041: agent_radius=0.130 bar=0.832x0.088 aspect=9.455 slot=0.120x0.640 yaw=-1.093 room=2.850
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.074 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 62.624 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_038_2dof
bounds: [-1.575, -1.575, 1.575, 2.215]
robot: robots/disc_agent_r130.urdf
agent_start: [0.894, 0.998]
object: {name: bar, shape: {box: [0.832, 0.088, 0.100]}, start: [0.983, 0.029, -1.093], mass: 0.3}
goal: {center: [0.117, 1.549], size: [0.120, 0.100]}
obstacles:
  - {shape: {box: [3.050, 0.100, 0.300]}, pose: [0.000, -1.475]}
  - {shape: {box: [0.100, 2.850, 0.300]}, pose: [-1.475, 0.000]}
  - {shape: {box: [0.100, 2.850, 0.300]}, pose: [1.475, 0.000]}
  - {shape: {box: [1.582, 0.740, 0.300]}, pose: [-0.734, 1.795]}
  - {shape: {box: [1.348, 0.740, 0.300]}, pose: [0.851, 1.795]}
  - {shape: {box: [0.120, 0.100, 0.300]}, pose: [0.117, 2.115]}
