# turned-slot_test2_047: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000053: agent_radius=0.150 bar=0.893x0.105 aspect=8.505 slot=0.151x0.679 yaw=0.380 room=2.986
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.082 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 21.772 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_047_2dof
bounds: [-1.643, -1.643, 1.643, 2.322]
robot: robots/disc_agent_r150.urdf
agent_start: [1.229, -0.753]
object: {name: bar, shape: {box: [0.893, 0.105, 0.100]}, start: [-0.807, 0.080, 0.380], mass: 0.3}
goal: {center: [-0.495, 1.625], size: [0.151, 0.100]}
obstacles:
  - {shape: {box: [3.186, 0.100, 0.300]}, pose: [0.000, -1.543]}
  - {shape: {box: [0.100, 2.986, 0.300]}, pose: [-1.543, 0.000]}
  - {shape: {box: [0.100, 2.986, 0.300]}, pose: [1.543, 0.000]}
  - {shape: {box: [1.023, 0.779, 0.300]}, pose: [-1.082, 1.883]}
  - {shape: {box: [2.013, 0.779, 0.300]}, pose: [0.587, 1.883]}
  - {shape: {box: [0.151, 0.100, 0.300]}, pose: [-0.495, 2.222]}
