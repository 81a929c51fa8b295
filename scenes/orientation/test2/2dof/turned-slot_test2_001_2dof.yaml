# turned-slot_test2_001: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000001: agent_radius=0.240 bar=0.815x0.086 aspect=9.477 slot=0.144x0.631 yaw=0.642 room=3.298
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.073 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 36.784 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_001_2dof
bounds: [-1.799, -1.799, 1.799, 2.430]
robot: robots/disc_agent_r240.urdf
agent_start: [-0.094, 1.292]
object: {name: bar, shape: {box: [0.815, 0.086, 0.100]}, start: [-0.252, 0.165, -0.642], mass: 0.3}
goal: {center: [-0.635, 1.772], size: [0.144, 0.100]}
obstacles:
  - {shape: {box: [3.498, 0.100, 0.300]}, pose: [-0.000, -1.699]}
  - {shape: {box: [0.100, 3.298, 0.300]}, pose: [1.699, 0.000]}
  - {shape: {box: [0.100, 3.298, 0.300]}, pose: [-1.699, 0.000]}
  - {shape: {box: [2.312, 0.731, 0.300]}, pose: [0.593, 2.015]}
  - {shape: {box: [1.042, 0.731, 0.300]}, pose: [-1.228, 2.015]}
  - {shape: {box: [0.144, 0.100, 0.300]}, pose: [-0.635, 2.330]}
