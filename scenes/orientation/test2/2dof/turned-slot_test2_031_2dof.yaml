# turned-slot_test2_031: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000036: agent_radius=0.160 bar=0.861x0.186 aspect=4.629 slot=0.220x0.704 yaw=1.126 room=3.300
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.123 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 64.515 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_031_2dof
bounds: [-1.800, -1.800, 1.800, 2.504]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.051, -1.215]
object: {name: bar, shape: {box: [0.861, 0.186, 0.100]}, start: [-0.166, 0.422, 1.126], mass: 0.3}
goal: {center: [-0.377, 1.823], size: [0.220, 0.100]}
obstacles:
  - {shape: {box: [3.500, 0.100, 0.300]}, pose: [0.000, -1.700]}
  - {shape: {box: [0.100, 3.300, 0.300]}, pose: [-1.700, 0.000]}
  - {shape: {box: [0.100, 3.300, 0.300]}, pose: [1.700, 0.000]}
  - {shape: {box: [1.263, 0.804, 0.300]}, pose: [-1.119, 2.052]}
  - {shape: {box: [2.017, 0.804, 0.300]}, pose: [0.742, 2.052]}
  - {shape: {box: [0.220, 0.100, 0.300]}, pose: [-0.377, 2.404]}
