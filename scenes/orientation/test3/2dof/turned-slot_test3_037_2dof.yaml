# turned-slot_test3_037: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000040: agent_radius=0.160 bar=1.031x0.245 aspect=4.208 slot=0.293x0.819 yaw=-0.828 room=3.576
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.153 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 47.441 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_037_2dof
bounds: [-1.938, -1.938, 1.938, 2.757]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.369, -0.250]
object: {name: bar, shape: {box: [1.031, 0.245, 0.100]}, start: [-0.805, -1.123, 0.828], mass: 0.3}
goal: {center: [0.876, 1.991], size: [0.293, 0.100]}
obstacles:
  - {shape: {box: [3.776, 0.100, 0.300]}, pose: [-0.000, -1.838]}
  - {shape: {box: [0.100, 3.576, 0.300]}, pose: [1.838, 0.000]}
  - {shape: {box: [0.100, 3.576, 0.300]}, pose: [-1.838, 0.000]}
  - {shape: {box: [0.866, 0.919, 0.300]}, pose: [1.455, 2.248]}
  - {shape: {box: [2.618, 0.919, 0.300]}, pose: [-0.579, 2.248]}
  - {shape: {box: [0.293, 0.100, 0.300]}, pose: [0.876, 2.657]}
