# turned-slot_test3_039: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000042: agent_radius=0.230 bar=0.706x0.103 aspect=6.854 slot=0.149x0.584 yaw=0.558 room=3.060
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.081 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 31.971 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_039_2dof
bounds: [-1.680, -1.680, 1.680, 2.264]
robot: robots/disc_agent_r230.urdf
agent_start: [0.832, -0.595]
object: {name: bar, shape: {box: [0.706, 0.103, 0.100]}, start: [-0.289, 0.529, 0.558], mass: 0.3}
goal: {center: [-0.595, 1.661], size: [0.149, 0.100]}
obstacles:
  - {shape: {box: [3.260, 0.100, 0.300]}, pose: [0.000, -1.580]}
  - {shape: {box: [0.100, 3.060, 0.300]}, pose: [-1.580, 0.000]}
  - {shape: {box: [0.100, 3.060, 0.300]}, pose: [1.580, 0.000]}
  - {shape: {box: [0.961, 0.684, 0.300]}, pose: [-1.150, 1.872]}
  - {shape: {box: [2.151, 0.684, 0.300]}, pose: [0.555, 1.872]}
  - {shape: {box: [0.149, 0.100, 0.300]}, pose: [-0.595, 2.164]}
