# yawed-slot_dev_004: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 3.100 rad is 1.412 rad from the start yaw -1.771 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 5: agent_radius=0.100 shape=stick aspect=5 object=0.362x0.072 walls=1 clearance=0.049 gap=0.298 slot=0.132 wall_thickness=0.062 yaw=-1.771 goal_yaw=3.100 yaw_tolerance=0.200
name: yawed-slot_dev_004_2dof
bounds: [-1.281, -0.900, 1.281, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.042, -0.403]
object:
  shape: {box: [0.362, 0.072, 0.200]}
  start: [-0.475, 0.062, -1.771]
goal: {center: [0.371, -0.687], size: [0.300, 0.300], yaw: 3.100, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.062, 0.672, 0.4]}, pose: [0.100, -0.564]}
  - {shape: {box: [0.062, 0.466, 0.4]}, pose: [0.100, 0.137]}
  - {shape: {box: [0.687, 0.100, 0.4]}, pose: [-0.938, 0.320]}
  - {shape: {box: [0.365, 0.100, 0.4]}, pose: [-0.114, 0.320]}
  - {shape: {box: [0.512, 0.100, 0.4]}, pose: [0.387, 0.320]}
  - {shape: {box: [0.340, 0.100, 0.4]}, pose: [1.111, 0.320]}
