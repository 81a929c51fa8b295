# turned-slot_dev_002: orientation dev problem of `regrasp scenes --family turned-slot --set dev`. The 2-DoF twin.
# turned-slot seed 2: agent_radius=0.160 bar=0.641x0.144 aspect=4.451 slot=0.180x0.573 yaw=-0.669 room=2.772
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.102 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 38.331 deg from the wall, >= 25 deg off the axis
name: turned-slot_dev_002_2dof
bounds: [-1.536, -2.109, 1.536, 1.536]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.049, 0.434]
object: {name: bar, shape: {box: [0.641, 0.144, 0.100]}, start: [0.494, -0.046, -0.669], mass: 0.3}
goal: {center: [0.249, -1.538], size: [0.180, 0.100]}
obstacles:
  - {shape: {box: [2.972, 0.100, 0.300]}, pose: [-0.000, 1.436]}
  - {shape: {box: [0.100, 2.772, 0.300]}, pose: [1.436, -0.000]}
  - {shape: {box: [0.100, 2.772, 0.300]}, pose: [-1.436, -0.000]}
  - {shape: {box: [1.147, 0.673, 0.300]}, pose: [0.913, -1.722]}
  - {shape: {box: [1.645, 0.673, 0.300]}, pose: [-0.664, -1.722]}
  - {shape: {box: [0.180, 0.100, 0.300]}, pose: [0.249, -2.009]}
