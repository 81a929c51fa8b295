# yawed-serpentine_test2_025: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.744 rad is 0.499 rad from the start yaw 3.040 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000042: agent_radius=0.160 corridor=1.34 cell=0.429 shape=box object=0.262x0.262 corners=3 run=4 yaw=3.040 goal_yaw=-2.744 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   #..########
#   #..########
#   ##.########
#   ##..#######
#   ##........#
#   ########..#
#   #########.#
#   ########..#
#   ##........#
#   ##..#######
#   ###########
name: yawed-serpentine_test2_025_2dof
bounds: [-2.360, -2.574, 2.360, 2.574]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.858, -1.930]
object:
  shape: {box: [0.262, 0.262, 0.200]}
  start: [-0.858, -1.501, 3.040]
goal: {center: [-1.287, 1.931], size: [0.257, 0.257], yaw: -2.744, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.719, 0.429, 0.4]}, pose: [0.000, -2.359]}
  - {shape: {box: [0.858, 0.858, 0.4]}, pose: [-1.931, -1.716]}
  - {shape: {box: [3.003, 0.429, 0.4]}, pose: [0.858, -1.930]}
  - {shape: {box: [0.429, 2.145, 0.4]}, pose: [2.145, -0.643]}
  - {shape: {box: [3.432, 0.429, 0.4]}, pose: [-0.644, -1.072]}
  - {shape: {box: [3.861, 0.429, 0.4]}, pose: [-0.429, -0.643]}
  - {shape: {box: [3.432, 0.429, 0.4]}, pose: [-0.644, -0.214]}
  - {shape: {box: [0.858, 1.287, 0.4]}, pose: [-1.931, 0.643]}
  - {shape: {box: [3.003, 0.429, 0.4]}, pose: [0.858, 0.643]}
  - {shape: {box: [3.432, 1.287, 0.4]}, pose: [0.643, 1.502]}
  - {shape: {box: [0.429, 0.858, 0.4]}, pose: [-2.145, 1.716]}
  - {shape: {box: [4.719, 0.429, 0.4]}, pose: [0.000, 2.359]}
