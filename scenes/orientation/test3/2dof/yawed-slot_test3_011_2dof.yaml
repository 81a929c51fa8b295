# yawed-slot_test3_011: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.397 rad is 3.116 rad from the start yaw -0.770 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000020: agent_radius=0.110 shape=stick aspect=4 object=0.383x0.096 walls=1 clearance=0.039 gap=0.298 slot=0.156 wall_thickness=0.083 yaw=-0.770 goal_yaw=2.397 yaw_tolerance=0.200
name: yawed-slot_test3_011_2dof
bounds: [-1.477, -0.800, 1.477, 0.800]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.941, -0.475]
object:
  shape: {box: [0.383, 0.096, 0.200]}
  start: [-0.561, -0.339, -0.770]
goal: {center: [0.779, -0.461], size: [0.300, 0.300], yaw: 2.397, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.083, 0.601, 0.4]}, pose: [-0.115, -0.499]}
  - {shape: {box: [0.083, 0.293, 0.4]}, pose: [-0.115, 0.103]}
  - {shape: {box: [0.572, 0.100, 0.4]}, pose: [-1.191, 0.200]}
  - {shape: {box: [0.450, 0.100, 0.4]}, pose: [-0.382, 0.200]}
  - {shape: {box: [0.554, 0.100, 0.4]}, pose: [0.204, 0.200]}
  - {shape: {box: [0.698, 0.100, 0.4]}, pose: [1.127, 0.200]}
