# turned-slot_test2_052: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000059: agent_radius=0.200 bar=0.931x0.112 aspect=8.312 slot=0.152x0.702 yaw=0.436 room=3.480
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.086 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 24.981 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_052_2dof
bounds: [-1.890, -1.890, 1.890, 2.592]
robot: robots/disc_agent_r200.urdf
agent_start: [1.008, -0.154]
object: {name: bar, shape: {box: [0.931, 0.112, 0.100]}, start: [-0.099, 0.096, -0.436], mass: 0.3}
goal: {center: [-0.376, 1.876], size: [0.152, 0.100]}
obstacles:
  - {shape: {box: [3.680, 0.100, 0.300]}, pose: [-0.000, -1.790]}
  - {shape: {box: [0.100, 3.480, 0.300]}, pose: [1.790, 0.000]}
  - {shape: {box: [0.100, 3.480, 0.300]}, pose: [-1.790, 0.000]}
  - {shape: {box: [2.140, 0.802, 0.300]}, pose: [0.770, 2.141]}
  - {shape: {box: [1.388, 0.802, 0.300]}, pose: [-1.146, 2.141]}
  - {shape: {box: [0.152, 0.100, 0.300]}, pose: [-0.376, 2.492]}
