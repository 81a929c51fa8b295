# yawed-slot_test2_010: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.139 rad is 1.639 rad from the start yaw 0.500 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000023: agent_radius=0.170 shape=stick aspect=4 object=0.554x0.139 walls=1 clearance=0.025 gap=0.390 slot=0.199 wall_thickness=0.254 yaw=0.500 goal_yaw=-1.139 yaw_tolerance=0.200
name: yawed-slot_test2_010_2dof
bounds: [-1.892, -1.020, 1.892, 1.020]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.374, -0.318]
object:
  shape: {box: [0.554, 0.139, 0.200]}
  start: [-0.742, -0.155, 0.500]
goal: {center: [0.494, -0.613], size: [0.300, 0.300], yaw: -1.139, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.254, 0.597, 0.4]}, pose: [-0.195, -0.721]}
  - {shape: {box: [0.254, 0.654, 0.4]}, pose: [-0.195, 0.103]}
  - {shape: {box: [0.340, 0.100, 0.4]}, pose: [-1.722, 0.380]}
  - {shape: {box: [0.840, 0.100, 0.4]}, pose: [-0.742, 0.380]}
  - {shape: {box: [0.883, 0.100, 0.4]}, pose: [0.373, 0.380]}
  - {shape: {box: [0.687, 0.100, 0.4]}, pose: [1.549, 0.380]}
