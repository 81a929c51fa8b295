# turned-slot_test2_019: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000021: agent_radius=0.100 bar=0.989x0.194 aspect=5.098 slot=0.236x0.772 yaw=-0.530 room=3.522
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.127 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 30.367 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_019_2dof
bounds: [-1.911, -2.683, 1.911, 1.911]
robot: robots/disc_agent_r100.urdf
agent_start: [1.379, -0.870]
object: {name: bar, shape: {box: [0.989, 0.194, 0.100]}, start: [-1.068, 1.139, 0.530], mass: 0.3}
goal: {center: [0.530, -1.938], size: [0.236, 0.100]}
obstacles:
  - {shape: {box: [3.722, 0.100, 0.300]}, pose: [0.000, 1.811]}
  - {shape: {box: [0.100, 3.522, 0.300]}, pose: [-1.811, -0.000]}
  - {shape: {box: [0.100, 3.522, 0.300]}, pose: [1.811, -0.000]}
  - {shape: {box: [2.273, 0.872, 0.300]}, pose: [-0.724, -2.197]}
  - {shape: {box: [1.213, 0.872, 0.300]}, pose: [1.255, -2.197]}
  - {shape: {box: [0.236, 0.100, 0.300]}, pose: [0.530, -2.583]}
