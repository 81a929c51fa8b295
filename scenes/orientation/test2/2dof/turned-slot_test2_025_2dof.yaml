# turned-slot_test2_025: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000029: agent_radius=0.210 bar=1.093x0.158 aspect=6.918 slot=0.212x0.806 yaw=0.788 room=3.410
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.109 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 45.149 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_025_2dof
bounds: [-1.855, -1.855, 1.855, 2.661]
robot: robots/disc_agent_r210.urdf
agent_start: [-0.147, -1.103]
object: {name: bar, shape: {box: [1.093, 0.158, 0.100]}, start: [-1.077, -0.800, -0.788], mass: 0.3}
goal: {center: [-0.142, 1.864], size: [0.212, 0.100]}
obstacles:
  - {shape: {box: [3.610, 0.100, 0.300]}, pose: [-0.000, -1.755]}
  - {shape: {box: [0.100, 3.410, 0.300]}, pose: [1.755, 0.000]}
  - {shape: {box: [0.100, 3.410, 0.300]}, pose: [-1.755, 0.000]}
  - {shape: {box: [1.841, 0.906, 0.300]}, pose: [0.885, 2.158]}
  - {shape: {box: [1.557, 0.906, 0.300]}, pose: [-1.027, 2.158]}
  - {shape: {box: [0.212, 0.100, 0.300]}, pose: [-0.142, 2.561]}
