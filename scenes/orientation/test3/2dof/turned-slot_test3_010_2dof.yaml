# turned-slot_test3_010: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000010: agent_radius=0.130 bar=1.012x0.154 aspect=6.571 slot=0.200x0.763 yaw=0.353 room=3.328
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.107 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 20.225 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_010_2dof
bounds: [-1.814, -1.814, 1.814, 2.577]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.400, 0.204]
object: {name: bar, shape: {box: [1.012, 0.154, 0.100]}, start: [0.525, 0.629, 0.353], mass: 0.3}
goal: {center: [-0.662, 1.821], size: [0.200, 0.100]}
obstacles:
  - {shape: {box: [3.528, 0.100, 0.300]}, pose: [0.000, -1.714]}
  - {shape: {box: [0.100, 3.328, 0.300]}, pose: [-1.714, 0.000]}
  - {shape: {box: [0.100, 3.328, 0.300]}, pose: [1.714, 0.000]}
  - {shape: {box: [1.002, 0.863, 0.300]}, pose: [-1.263, 2.096]}
  - {shape: {box: [2.326, 0.863, 0.300]}, pose: [0.601, 2.096]}
  - {shape: {box: [0.200, 0.100, 0.300]}, pose: [-0.662, 2.477]}
