# turned-slot_dev_007: orientation dev problem of `regrasp scenes --family turned-slot --set dev`. The 2-DoF twin.
# turned-slot seed 7: agent_radius=0.100 bar=0.907x0.184 aspect=4.929 slot=0.226x0.726 yaw=0.747 room=2.858
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.122 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 42.800 deg from the wall, >= 25 deg off the axis
name: turned-slot_dev_007_2dof
bounds: [-1.579, -2.305, 1.579, 1.579]
robot: robots/disc_agent_r100.urdf
agent_start: [0.480, -1.158]
object: {name: bar, shape: {box: [0.907, 0.184, 0.100]}, start: [0.360, 0.664, 0.747], mass: 0.3}
goal: {center: [0.069, -1.601], size: [0.226, 0.100]}
obstacles:
  - {shape: {box: [3.058, 0.100, 0.300]}, pose: [-0.000, 1.479]}
  - {shape: {box: [0.100, 2.858, 0.300]}, pose: [1.479, -0.000]}
  - {shape: {box: [0.100, 2.858, 0.300]}, pose: [-1.479, -0.000]}
  - {shape: {box: [1.347, 0.826, 0.300]}, pose: [0.856, -1.842]}
  - {shape: {box: [1.485, 0.826, 0.300]}, pose: [-0.787, -1.842]}
  - {shape: {box: [0.226, 0.100, 0.300]}, pose: [0.069, -2.205]}
