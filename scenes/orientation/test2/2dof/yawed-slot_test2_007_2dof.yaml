# yawed-slot_test2_007: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.618 rad is 1.854 rad from the start yaw 0.236 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000016: agent_radius=0.140 shape=stick aspect=3 object=0.419x0.140 walls=1 clearance=0.028 gap=0.336 slot=0.200 wall_thickness=0.119 yaw=0.236 goal_yaw=-1.618 yaw_tolerance=0.200
name: yawed-slot_test2_007_2dof
bounds: [-1.395, -1.170, 1.395, 1.170]
robot: robots/disc_agent_r140.urdf
agent_start: [-0.918, -0.483]
object:
  shape: {box: [0.419, 0.140, 0.200]}
  start: [-0.520, -0.513, 0.236]
goal: {center: [0.433, -0.055], size: [0.300, 0.300], yaw: -1.618, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.119, 0.381, 0.4]}, pose: [-0.015, -0.979]}
  - {shape: {box: [0.119, 1.189, 0.4]}, pose: [-0.015, 0.006]}
  - {shape: {box: [0.058, 0.100, 0.4]}, pose: [-1.366, 0.550]}
  - {shape: {box: [0.926, 0.100, 0.4]}, pose: [-0.538, 0.550]}
  - {shape: {box: [0.436, 0.100, 0.4]}, pose: [0.262, 0.550]}
  - {shape: {box: [0.578, 0.100, 0.4]}, pose: [1.105, 0.550]}
