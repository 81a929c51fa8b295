# turned-slot_test2_065: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000074: agent_radius=0.250 bar=1.153x0.185 aspect=6.232 slot=0.225x0.850 yaw=0.400 room=3.988
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.123 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 22.918 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_065_2dof
bounds: [-2.144, -2.144, 2.144, 2.994]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.393, -1.150]
object: {name: bar, shape: {box: [1.153, 0.185, 0.100]}, start: [1.070, -0.852, 0.400], mass: 0.3}
goal: {center: [-0.636, 2.167], size: [0.225, 0.100]}
obstacles:
  - {shape: {box: [4.188, 0.100, 0.300]}, pose: [0.000, -2.044]}
  - {shape: {box: [0.100, 3.988, 0.300]}, pose: [-2.044, 0.000]}
  - {shape: {box: [0.100, 3.988, 0.300]}, pose: [2.044, 0.000]}
  - {shape: {box: [1.346, 0.950, 0.300]}, pose: [-1.421, 2.469]}
  - {shape: {box: [2.617, 0.950, 0.300]}, pose: [0.785, 2.469]}
  - {shape: {box: [0.225, 0.100, 0.300]}, pose: [-0.636, 2.894]}
