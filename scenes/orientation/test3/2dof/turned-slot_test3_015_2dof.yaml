# turned-slot_test3_015: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000015: agent_radius=0.150 bar=0.880x0.146 aspect=6.027 slot=0.188x0.693 yaw=-0.514 room=3.066
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.103 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 29.450 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_015_2dof
bounds: [-1.683, -2.376, 1.683, 1.683]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.213, -1.275]
object: {name: bar, shape: {box: [0.880, 0.146, 0.100]}, start: [-0.611, 0.584, 0.514], mass: 0.3}
goal: {center: [-0.591, -1.686], size: [0.188, 0.100]}
obstacles:
  - {shape: {box: [3.266, 0.100, 0.300]}, pose: [0.000, 1.583]}
  - {shape: {box: [0.100, 3.066, 0.300]}, pose: [-1.583, -0.000]}
  - {shape: {box: [0.100, 3.066, 0.300]}, pose: [1.583, -0.000]}
  - {shape: {box: [0.948, 0.793, 0.300]}, pose: [-1.159, -1.930]}
  - {shape: {box: [2.130, 0.793, 0.300]}, pose: [0.568, -1.930]}
  - {shape: {box: [0.188, 0.100, 0.300]}, pose: [-0.591, -2.276]}
