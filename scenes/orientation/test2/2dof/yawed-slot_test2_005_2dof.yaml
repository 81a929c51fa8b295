# yawed-slot_test2_005: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.717 rad is 1.165 rad from the start yaw 2.882 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000010: agent_radius=0.110 shape=stick aspect=4 object=0.470x0.118 walls=1 clearance=0.017 gap=0.254 slot=0.178 wall_thickness=0.170 yaw=2.882 goal_yaw=1.717 yaw_tolerance=0.200
name: yawed-slot_test2_005_2dof
bounds: [-1.455, -0.970, 1.455, 0.970]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.533, -0.566]
object:
  shape: {box: [0.470, 0.118, 0.200]}
  start: [-0.939, -0.612, 2.882]
goal: {center: [0.397, -0.293], size: [0.300, 0.300], yaw: 1.717, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.170, 0.195, 0.4]}, pose: [-0.010, -0.873]}
  - {shape: {box: [0.170, 1.087, 0.4]}, pose: [-0.010, -0.053]}
  - {shape: {box: [0.797, 0.100, 0.4]}, pose: [-1.056, 0.440]}
  - {shape: {box: [0.309, 0.100, 0.4]}, pose: [-0.249, 0.440]}
  - {shape: {box: [0.567, 0.100, 0.4]}, pose: [0.358, 0.440]}
  - {shape: {box: [0.559, 0.100, 0.4]}, pose: [1.175, 0.440]}
