# turned-slot_test2_020: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000022: agent_radius=0.160 bar=0.747x0.083 aspect=9.000 slot=0.121x0.596 yaw=-0.368 room=2.574
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.072 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 21.085 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_020_2dof
bounds: [-1.437, -1.437, 1.437, 2.033]
robot: robots/disc_agent_r160.urdf
agent_start: [0.661, 0.080]
object: {name: bar, shape: {box: [0.747, 0.083, 0.100]}, start: [-0.346, 0.254, -0.368], mass: 0.3}
goal: {center: [-0.515, 1.409], size: [0.121, 0.100]}
obstacles:
  - {shape: {box: [2.774, 0.100, 0.300]}, pose: [0.000, -1.337]}
  - {shape: {box: [0.100, 2.574, 0.300]}, pose: [-1.337, 0.000]}
  - {shape: {box: [0.100, 2.574, 0.300]}, pose: [1.337, 0.000]}
  - {shape: {box: [0.812, 0.696, 0.300]}, pose: [-0.981, 1.635]}
  - {shape: {box: [1.842, 0.696, 0.300]}, pose: [0.466, 1.635]}
  - {shape: {box: [0.121, 0.100, 0.300]}, pose: [-0.515, 1.933]}
