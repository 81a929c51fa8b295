# turned-slot_test2_066: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000075: agent_radius=0.170 bar=0.652x0.073 aspect=8.932 slot=0.131x0.543 yaw=0.904 room=2.720
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.067 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 51.795 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_066_2dof
bounds: [-1.510, -2.053, 1.510, 1.510]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.941, 0.331]
object: {name: bar, shape: {box: [0.652, 0.073, 0.100]}, start: [-0.112, 0.138, 0.904], mass: 0.3}
goal: {center: [-0.032, -1.477], size: [0.131, 0.100]}
obstacles:
  - {shape: {box: [2.920, 0.100, 0.300]}, pose: [-0.000, 1.410]}
  - {shape: {box: [0.100, 2.720, 0.300]}, pose: [1.410, -0.000]}
  - {shape: {box: [0.100, 2.720, 0.300]}, pose: [-1.410, -0.000]}
  - {shape: {box: [1.427, 0.643, 0.300]}, pose: [0.747, -1.682]}
  - {shape: {box: [1.363, 0.643, 0.300]}, pose: [-0.779, -1.682]}
  - {shape: {box: [0.131, 0.100, 0.300]}, pose: [-0.032, -1.953]}
