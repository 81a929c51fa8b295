# yawed-slot_dev_005: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.670 rad is 1.273 rad from the start yaw -2.943 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 6: agent_radius=0.200 shape=stick aspect=3 object=0.591x0.197 walls=1 clearance=0.019 gap=0.438 slot=0.257 wall_thickness=0.291 yaw=-2.943 goal_yaw=-1.670 yaw_tolerance=0.200
name: yawed-slot_dev_005_2dof
bounds: [-2.311, -1.340, 2.311, 1.340]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.455, -0.693]
object:
  shape: {box: [0.591, 0.197, 0.200]}
  start: [-0.928, -0.870, -2.943]
goal: {center: [0.727, -1.016], size: [0.300, 0.300], yaw: -1.670, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.291, 0.859, 0.4]}, pose: [0.015, -0.910]}
  - {shape: {box: [0.291, 0.893, 0.4]}, pose: [0.015, 0.223]}
  - {shape: {box: [1.123, 0.100, 0.4]}, pose: [-1.749, 0.620]}
  - {shape: {box: [0.619, 0.100, 0.4]}, pose: [-0.440, 0.620]}
  - {shape: {box: [0.906, 0.100, 0.4]}, pose: [0.613, 0.620]}
  - {shape: {box: [0.806, 0.100, 0.4]}, pose: [1.907, 0.620]}
