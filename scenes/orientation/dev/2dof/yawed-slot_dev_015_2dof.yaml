# yawed-slot_dev_015: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.861 rad is 0.526 rad from the start yaw -2.896 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 29: agent_radius=0.170 shape=stick aspect=2 object=0.466x0.233 walls=2 clearance=0.033 gap=0.406 slot=0.293 wall_thickness=0.166 yaw=-2.896 goal_yaw=2.861 yaw_tolerance=0.200
name: yawed-slot_dev_015_2dof
bounds: [-2.486, -1.250, 2.486, 1.250]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.302, 0.119]
object:
  shape: {box: [0.466, 0.233, 0.200]}
  start: [-1.778, -1.053, -2.896]
goal: {center: [2.043, 0.049], size: [0.300, 0.300], yaw: 2.861, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.166, 0.898, 0.4]}, pose: [-0.853, -0.801]}
  - {shape: {box: [0.166, 0.679, 0.4]}, pose: [-0.853, 0.281]}
  - {shape: {box: [0.166, 1.069, 0.4]}, pose: [0.783, -0.716]}
  - {shape: {box: [0.166, 0.508, 0.4]}, pose: [0.783, 0.366]}
  - {shape: {box: [0.156, 0.100, 0.4]}, pose: [-2.408, 0.570]}
  - {shape: {box: [0.988, 0.100, 0.4]}, pose: [-1.430, 0.570]}
  - {shape: {box: [0.721, 0.100, 0.4]}, pose: [-0.409, 0.570]}
  - {shape: {box: [0.343, 0.100, 0.4]}, pose: [0.529, 0.570]}
  - {shape: {box: [0.211, 0.100, 0.4]}, pose: [0.972, 0.570]}
  - {shape: {box: [1.003, 0.100, 0.4]}, pose: [1.984, 0.570]}
