# yawed-slot_test2_003: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.999 rad is 0.251 rad from the start yaw -1.250 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000004: agent_radius=0.110 shape=stick aspect=4 object=0.377x0.094 walls=4 clearance=0.038 gap=0.296 slot=0.154 wall_thickness=0.077 yaw=-1.250 goal_yaw=-0.999 yaw_tolerance=0.200
name: yawed-slot_test2_003_2dof
bounds: [-3.704, -0.900, 3.704, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.532, -0.183]
object:
  shape: {box: [0.377, 0.094, 0.200]}
  start: [-3.245, -0.518, -1.250]
goal: {center: [2.834, -0.139], size: [0.300, 0.300], yaw: -0.999, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.077, 0.154, 0.4]}, pose: [-2.196, -0.823]}
  - {shape: {box: [0.077, 1.012, 0.4]}, pose: [-2.196, -0.086]}
  - {shape: {box: [0.077, 0.520, 0.4]}, pose: [-0.619, -0.640]}
  - {shape: {box: [0.077, 0.646, 0.4]}, pose: [-0.619, 0.097]}
  - {shape: {box: [0.077, 0.149, 0.4]}, pose: [0.979, -0.826]}
  - {shape: {box: [0.077, 1.017, 0.4]}, pose: [0.979, -0.089]}
  - {shape: {box: [0.077, 0.166, 0.4]}, pose: [2.446, -0.817]}
  - {shape: {box: [0.077, 1.000, 0.4]}, pose: [2.446, -0.080]}
  - {shape: {box: [0.115, 0.100, 0.4]}, pose: [-3.646, 0.370]}
  - {shape: {box: [1.059, 0.100, 0.4]}, pose: [-2.763, 0.370]}
  - {shape: {box: [0.338, 0.100, 0.4]}, pose: [-1.988, 0.370]}
  - {shape: {box: [0.866, 0.100, 0.4]}, pose: [-1.090, 0.370]}
  - {shape: {box: [0.399, 0.100, 0.4]}, pose: [-0.380, 0.370]}
  - {shape: {box: [0.825, 0.100, 0.4]}, pose: [0.528, 0.370]}
  - {shape: {box: [0.286, 0.100, 0.4]}, pose: [1.160, 0.370]}
  - {shape: {box: [0.808, 0.100, 0.4]}, pose: [2.003, 0.370]}
  - {shape: {box: [0.091, 0.100, 0.4]}, pose: [2.529, 0.370]}
  - {shape: {box: [0.833, 0.100, 0.4]}, pose: [3.288, 0.370]}
