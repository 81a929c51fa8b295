# yawed-slot_test_011: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.799 rad is 0.500 rad from the start yaw 0.299 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000027: agent_radius=0.230 shape=stick aspect=5 object=0.834x0.167 walls=3 clearance=0.037 gap=0.534 slot=0.227 wall_thickness=0.534 yaw=0.299 goal_yaw=0.799 yaw_tolerance=0.200
name: yawed-slot_test_011_2dof
bounds: [-5.151, -1.365, 5.151, 1.365]
robot: robots/disc_agent_r230.urdf
agent_start: [-3.387, -0.083]
object:
  shape: {box: [0.834, 0.167, 0.200]}
  start: [-4.159, -0.453, 0.299]
goal: {center: [4.368, -0.941], size: [0.300, 0.300], yaw: 0.799, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.534, 0.446, 0.4]}, pose: [-2.824, -1.142]}
  - {shape: {box: [0.534, 1.288, 0.4]}, pose: [-2.824, -0.049]}
  - {shape: {box: [0.534, 0.623, 0.4]}, pose: [-0.120, -1.053]}
  - {shape: {box: [0.534, 1.110, 0.4]}, pose: [-0.120, 0.040]}
  - {shape: {box: [0.534, 1.298, 0.4]}, pose: [2.814, -0.716]}
  - {shape: {box: [0.534, 0.436, 0.4]}, pose: [2.814, 0.377]}
  - {shape: {box: [0.460, 0.100, 0.4]}, pose: [-4.921, 0.545]}
  - {shape: {box: [1.066, 0.100, 0.4]}, pose: [-3.624, 0.545]}
  - {shape: {box: [1.285, 0.100, 0.4]}, pose: [-1.915, 0.545]}
  - {shape: {box: [0.351, 0.100, 0.4]}, pose: [-0.563, 0.545]}
  - {shape: {box: [0.460, 0.100, 0.4]}, pose: [0.377, 0.545]}
  - {shape: {box: [1.406, 0.100, 0.4]}, pose: [1.844, 0.545]}
  - {shape: {box: [0.988, 0.100, 0.4]}, pose: [3.575, 0.545]}
  - {shape: {box: [0.548, 0.100, 0.4]}, pose: [4.877, 0.545]}
