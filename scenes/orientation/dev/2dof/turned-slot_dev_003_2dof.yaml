# turned-slot_dev_003: orientation dev problem of `regrasp scenes --family turned-slot --set dev`. The 2-DoF twin.
# turned-slot seed 3: agent_radius=0.170 bar=0.981x0.109 aspect=9.000 slot=0.157x0.725 yaw=-0.039 room=3.058
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.084 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 2.235 deg from the wall, >= 25 deg off the axis
name: turned-slot_dev_003_2dof
bounds: [-1.679, -1.679, 1.679, 2.404]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.347, -0.988]
object: {name: bar, shape: {box: [0.981, 0.109, 0.100]}, start: [0.630, 0.807, -0.039], mass: 0.3}
goal: {center: [-0.337, 1.663], size: [0.157, 0.100]}
obstacles:
  - {shape: {box: [3.258, 0.100, 0.300]}, pose: [0.000, -1.579]}
  - {shape: {box: [0.100, 3.058, 0.300]}, pose: [-1.579, 0.000]}
  - {shape: {box: [0.100, 3.058, 0.300]}, pose: [1.579, 0.000]}
  - {shape: {box: [1.214, 0.825, 0.300]}, pose: [-1.022, 1.942]}
  - {shape: {box: [1.888, 0.825, 0.300]}, pose: [0.685, 1.942]}
  - {shape: {box: [0.157, 0.100, 0.300]}, pose: [-0.337, 2.304]}
