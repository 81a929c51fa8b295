# turned-slot_test3_021: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000022: agent_radius=0.250 bar=1.190x0.224 aspect=5.312 slot=0.268x0.887 yaw=0.978 room=3.982
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.142 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 56.035 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_021_2dof
bounds: [-2.141, -3.028, 2.141, 2.141]
robot: robots/disc_agent_r250.urdf
agent_start: [1.176, -0.865]
object: {name: bar, shape: {box: [1.190, 0.224, 0.100]}, start: [1.163, 0.250, 0.978], mass: 0.3}
goal: {center: [-0.763, -2.183], size: [0.268, 0.100]}
obstacles:
  - {shape: {box: [4.182, 0.100, 0.300]}, pose: [-0.000, 2.041]}
  - {shape: {box: [0.100, 3.982, 0.300]}, pose: [2.041, -0.000]}
  - {shape: {box: [0.100, 3.982, 0.300]}, pose: [-2.041, -0.000]}
  - {shape: {box: [2.720, 0.987, 0.300]}, pose: [0.731, -2.485]}
  - {shape: {box: [1.194, 0.987, 0.300]}, pose: [-1.494, -2.485]}
  - {shape: {box: [0.268, 0.100, 0.300]}, pose: [-0.763, -2.928]}
