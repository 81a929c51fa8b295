# yawed-slot_test2_017: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.587 rad is 1.190 rad from the start yaw 1.777 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000032: agent_radius=0.200 shape=stick aspect=2 object=0.590x0.295 walls=1 clearance=0.041 gap=0.482 slot=0.355 wall_thickness=0.290 yaw=1.777 goal_yaw=0.587 yaw_tolerance=0.200
name: yawed-slot_test2_017_2dof
bounds: [-2.240, -1.230, 2.240, 1.230]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.606, -0.804]
object:
  shape: {box: [0.590, 0.295, 0.200]}
  start: [-1.307, -0.645, 1.777]
goal: {center: [1.424, -0.883], size: [0.300, 0.300], yaw: 0.587, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.290, 0.737, 0.4]}, pose: [0.005, -0.862]}
  - {shape: {box: [0.290, 0.569, 0.4]}, pose: [0.005, 0.146]}
  - {shape: {box: [1.347, 0.100, 0.4]}, pose: [-1.567, 0.380]}
  - {shape: {box: [0.271, 0.100, 0.4]}, pose: [-0.276, 0.380]}
  - {shape: {box: [0.096, 0.100, 0.4]}, pose: [0.198, 0.380]}
  - {shape: {box: [1.512, 0.100, 0.4]}, pose: [1.484, 0.380]}
