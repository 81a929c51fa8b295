# turned-slot_test3_063: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000067: agent_radius=0.130 bar=0.621x0.114 aspect=5.447 slot=0.144x0.548 yaw=-0.618 room=2.284
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.087 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.030 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 35.409 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_063_2dof
bounds: [-1.292, -1.292, 1.292, 1.840]
robot: robots/disc_agent_r130.urdf
agent_start: [0.399, -0.634]
object: {name: bar, shape: {box: [0.621, 0.114, 0.100]}, start: [0.502, 0.227, 0.618], mass: 0.3}
goal: {center: [0.555, 1.279], size: [0.144, 0.100]}
obstacles:
  - {shape: {box: [2.484, 0.100, 0.300]}, pose: [-0.000, -1.192]}
  - {shape: {box: [0.100, 2.284, 0.300]}, pose: [1.192, 0.000]}
  - {shape: {box: [0.100, 2.284, 0.300]}, pose: [-1.192, 0.000]}
  - {shape: {box: [0.615, 0.648, 0.300]}, pose: [0.935, 1.466]}
  - {shape: {box: [1.725, 0.648, 0.300]}, pose: [-0.379, 1.466]}
  - {shape: {box: [0.144, 0.100, 0.300]}, pose: [0.555, 1.740]}
