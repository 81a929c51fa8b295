# yawed-slot_test3_016: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.243 rad is 2.661 rad from the start yaw -1.379 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000028: agent_radius=0.160 shape=stick aspect=2 object=0.422x0.211 walls=1 clearance=0.021 gap=0.362 slot=0.271 wall_thickness=0.122 yaw=-1.379 goal_yaw=2.243 yaw_tolerance=0.200
name: yawed-slot_test3_016_2dof
bounds: [-1.706, -1.360, 1.706, 1.360]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.469, -0.745]
object:
  shape: {box: [0.422, 0.211, 0.200]}
  start: [-0.140, -0.915, -1.379]
goal: {center: [0.606, -1.080], size: [0.300, 0.300], yaw: 2.243, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.122, 0.927, 0.4]}, pose: [0.205, -0.897]}
  - {shape: {box: [0.122, 0.733, 0.4]}, pose: [0.205, 0.204]}
  - {shape: {box: [0.592, 0.100, 0.4]}, pose: [-1.410, 0.520]}
  - {shape: {box: [0.896, 0.100, 0.4]}, pose: [-0.304, 0.520]}
  - {shape: {box: [0.307, 0.100, 0.4]}, pose: [0.419, 0.520]}
  - {shape: {box: [0.771, 0.100, 0.4]}, pose: [1.321, 0.520]}
