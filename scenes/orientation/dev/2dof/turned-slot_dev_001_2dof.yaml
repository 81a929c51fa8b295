# turned-slot_dev_001: orientation dev problem of `regrasp scenes --family turned-slot --set dev`. The 2-DoF twin.
# turned-slot seed 1: agent_radius=0.180 bar=1.084x0.175 aspect=6.194 slot=0.215x0.810 yaw=0.851 room=3.496
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.118 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 48.759 deg from the wall, >= 25 deg off the axis
name: turned-slot_dev_001_2dof
bounds: [-1.898, -1.898, 1.898, 2.708]
robot: robots/disc_agent_r180.urdf
agent_start: [0.533, 0.783]
object: {name: bar, shape: {box: [1.084, 0.175, 0.100]}, start: [0.269, -0.573, 0.851], mass: 0.3}
goal: {center: [0.254, 1.916], size: [0.215, 0.100]}
obstacles:
  - {shape: {box: [3.696, 0.100, 0.300]}, pose: [0.000, -1.798]}
  - {shape: {box: [0.100, 3.496, 0.300]}, pose: [-1.798, 0.000]}
  - {shape: {box: [0.100, 3.496, 0.300]}, pose: [1.798, 0.000]}
  - {shape: {box: [1.995, 0.910, 0.300]}, pose: [-0.851, 2.203]}
  - {shape: {box: [1.487, 0.910, 0.300]}, pose: [1.105, 2.203]}
  - {shape: {box: [0.215, 0.100, 0.300]}, pose: [0.254, 2.608]}
