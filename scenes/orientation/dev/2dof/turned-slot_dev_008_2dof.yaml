# turned-slot_dev_008: orientation dev problem of `regrasp scenes --family turned-slot --set dev`. The 2-DoF twin.
# turned-slot seed 8: agent_radius=0.170 bar=0.647x0.073 aspect=8.863 slot=0.115x0.541 yaw=-0.960 room=2.852
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.067 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 55.004 deg from the wall, >= 25 deg off the axis
name: turned-slot_dev_008_2dof
bounds: [-1.576, -1.576, 1.576, 2.117]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.118, -0.476]
object: {name: bar, shape: {box: [0.647, 0.073, 0.100]}, start: [1.011, 0.559, -0.960], mass: 0.3}
goal: {center: [0.028, 1.543], size: [0.115, 0.100]}
obstacles:
  - {shape: {box: [3.052, 0.100, 0.300]}, pose: [0.000, -1.476]}
  - {shape: {box: [0.100, 2.852, 0.300]}, pose: [-1.476, 0.000]}
  - {shape: {box: [0.100, 2.852, 0.300]}, pose: [1.476, 0.000]}
  - {shape: {box: [1.497, 0.641, 0.300]}, pose: [-0.778, 1.747]}
  - {shape: {box: [1.441, 0.641, 0.300]}, pose: [0.806, 1.747]}
  - {shape: {box: [0.115, 0.100, 0.300]}, pose: [0.028, 2.017]}
