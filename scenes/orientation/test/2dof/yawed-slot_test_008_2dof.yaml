# yawed-slot_test_008: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.509 rad is 0.730 rad from the start yaw 0.221 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000023: agent_radius=0.220 shape=stick aspect=4 object=0.672x0.168 walls=4 clearance=0.041 gap=0.522 slot=0.228 wall_thickness=0.372 yaw=0.221 goal_yaw=-0.509 yaw_tolerance=0.200
name: yawed-slot_test_008_2dof
bounds: [-5.864, -1.280, 5.864, 1.280]
robot: robots/disc_agent_r220.urdf
agent_start: [-5.341, -0.232]
object:
  shape: {box: [0.672, 0.168, 0.200]}
  start: [-4.951, -0.742, 0.221]
goal: {center: [4.201, -0.588], size: [0.300, 0.300], yaw: -0.509, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.372, 0.240, 0.4]}, pose: [-3.788, -1.160]}
  - {shape: {box: [0.372, 1.212, 0.4]}, pose: [-3.788, -0.206]}
  - {shape: {box: [0.372, 1.010, 0.4]}, pose: [-1.366, -0.775]}
  - {shape: {box: [0.372, 0.442, 0.4]}, pose: [-1.366, 0.179]}
  - {shape: {box: [0.372, 0.776, 0.4]}, pose: [1.206, -0.892]}
  - {shape: {box: [0.372, 0.676, 0.4]}, pose: [1.206, 0.062]}
  - {shape: {box: [0.372, 0.938, 0.4]}, pose: [3.438, -0.811]}
  - {shape: {box: [0.372, 0.514, 0.4]}, pose: [3.438, 0.143]}
  - {shape: {box: [0.494, 0.100, 0.4]}, pose: [-5.617, 0.350]}
  - {shape: {box: [0.874, 0.100, 0.4]}, pose: [-4.411, 0.350]}
  - {shape: {box: [1.110, 0.100, 0.4]}, pose: [-3.047, 0.350]}
  - {shape: {box: [0.418, 0.100, 0.4]}, pose: [-1.761, 0.350]}
  - {shape: {box: [1.093, 0.100, 0.4]}, pose: [-0.634, 0.350]}
  - {shape: {box: [0.585, 0.100, 0.4]}, pose: [0.728, 0.350]}
  - {shape: {box: [0.551, 0.100, 0.4]}, pose: [1.667, 0.350]}
  - {shape: {box: [0.787, 0.100, 0.4]}, pose: [2.859, 0.350]}
  - {shape: {box: [1.497, 0.100, 0.4]}, pose: [4.372, 0.350]}
  - {shape: {box: [0.221, 0.100, 0.4]}, pose: [5.753, 0.350]}
