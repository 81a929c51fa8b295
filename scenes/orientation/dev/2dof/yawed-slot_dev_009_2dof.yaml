# yawed-slot_dev_009: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.603 rad is 2.287 rad from the start yaw -0.316 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 15: agent_radius=0.180 shape=stick aspect=4 object=0.656x0.164 walls=4 clearance=0.048 gap=0.456 slot=0.224 wall_thickness=0.356 yaw=-0.316 goal_yaw=-2.603 yaw_tolerance=0.200
name: yawed-slot_dev_009_2dof
bounds: [-5.387, -1.170, 5.387, 1.170]
robot: robots/disc_agent_r180.urdf
agent_start: [-4.449, 0.128]
object:
  shape: {box: [0.656, 0.164, 0.200]}
  start: [-4.496, -0.866, -0.316]
goal: {center: [4.169, -0.382], size: [0.300, 0.300], yaw: -2.603, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.356, 0.511, 0.4]}, pose: [-3.159, -0.915]}
  - {shape: {box: [0.356, 0.955, 0.4]}, pose: [-3.159, 0.042]}
  - {shape: {box: [0.356, 1.011, 0.4]}, pose: [-0.913, -0.665]}
  - {shape: {box: [0.356, 0.455, 0.4]}, pose: [-0.913, 0.292]}
  - {shape: {box: [0.356, 1.185, 0.4]}, pose: [1.193, -0.578]}
  - {shape: {box: [0.356, 0.281, 0.4]}, pose: [1.193, 0.379]}
  - {shape: {box: [0.356, 0.256, 0.4]}, pose: [3.289, -1.042]}
  - {shape: {box: [0.356, 1.210, 0.4]}, pose: [3.289, -0.085]}
  - {shape: {box: [1.432, 0.100, 0.4]}, pose: [-4.671, 0.470]}
  - {shape: {box: [0.162, 0.100, 0.4]}, pose: [-3.418, 0.470]}
  - {shape: {box: [0.784, 0.100, 0.4]}, pose: [-2.589, 0.470]}
  - {shape: {box: [0.650, 0.100, 0.4]}, pose: [-1.416, 0.470]}
  - {shape: {box: [0.464, 0.100, 0.4]}, pose: [-0.503, 0.470]}
  - {shape: {box: [0.830, 0.100, 0.4]}, pose: [0.600, 0.470]}
  - {shape: {box: [0.166, 0.100, 0.4]}, pose: [1.454, 0.470]}
  - {shape: {box: [1.118, 0.100, 0.4]}, pose: [2.552, 0.470]}
  - {shape: {box: [0.331, 0.100, 0.4]}, pose: [3.633, 0.470]}
  - {shape: {box: [1.133, 0.100, 0.4]}, pose: [4.821, 0.470]}
