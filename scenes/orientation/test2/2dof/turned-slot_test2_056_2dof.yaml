# turned-slot_test2_056: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000063: agent_radius=0.150 bar=1.095x0.128 aspect=8.555 slot=0.184x0.792 yaw=-1.042 room=3.494
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.094 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 59.702 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_056_2dof
bounds: [-1.897, -1.897, 1.897, 2.689]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.955, -1.523]
object: {name: bar, shape: {box: [1.095, 0.128, 0.100]}, start: [0.690, -0.620, -1.042], mass: 0.3}
goal: {center: [-0.332, 1.891], size: [0.184, 0.100]}
obstacles:
  - {shape: {box: [3.694, 0.100, 0.300]}, pose: [0.000, -1.797]}
  - {shape: {box: [0.100, 3.494, 0.300]}, pose: [-1.797, 0.000]}
  - {shape: {box: [0.100, 3.494, 0.300]}, pose: [1.797, 0.000]}
  - {shape: {box: [1.423, 0.892, 0.300]}, pose: [-1.136, 2.193]}
  - {shape: {box: [2.087, 0.892, 0.300]}, pose: [0.804, 2.193]}
  - {shape: {box: [0.184, 0.100, 0.300]}, pose: [-0.332, 2.589]}
