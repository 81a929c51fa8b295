# yawed-serpentine_test3_018: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.135 rad is 2.953 rad from the start yaw 3.088 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000023: agent_radius=0.180 corridor=1.47 cell=0.529 shape=stick aspect=3 object=0.328x0.109 corners=9 run=4 yaw=3.088 goal_yaw=0.135 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   ########..#
#   ########..#
#   ########.##
#   #######..##
#   #........##
#   #..########
#   #.#########
#   #..########
#   #........##
#   #######..##
#   ########.##
#   #######..##
#   #........##
#   #..########
#   #.#########
#   #..########
#   #........##
#   #######..##
#   ########.##
#   #######..##
#   #........##
#   #..########
#   ###########
name: yawed-serpentine_test3_018_2dof
bounds: [-2.909, -6.348, 2.909, 6.348]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.587, -5.555]
object:
  shape: {box: [0.328, 0.109, 0.200]}
  start: [-1.587, -5.026, 3.088]
goal: {center: [1.587, 5.554], size: [0.317, 0.317], yaw: 0.135, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.819, 0.529, 0.4]}, pose: [0.000, -6.084]}
  - {shape: {box: [0.529, 1.058, 0.4]}, pose: [-2.645, -5.290]}
  - {shape: {box: [4.232, 0.529, 0.4]}, pose: [0.794, -5.555]}
  - {shape: {box: [1.058, 2.645, 0.4]}, pose: [2.381, -3.968]}
  - {shape: {box: [3.703, 0.529, 0.4]}, pose: [-1.058, -4.497]}
  - {shape: {box: [4.232, 0.529, 0.4]}, pose: [-0.793, -3.968]}
  - {shape: {box: [3.703, 0.529, 0.4]}, pose: [-1.058, -3.439]}
  - {shape: {box: [0.529, 2.645, 0.4]}, pose: [-2.645, -1.852]}
  - {shape: {box: [4.232, 0.529, 0.4]}, pose: [0.794, -2.381]}
  - {shape: {box: [4.761, 0.529, 0.4]}, pose: [0.529, -1.852]}
  - {shape: {box: [4.232, 0.529, 0.4]}, pose: [0.794, -1.323]}
  - {shape: {box: [1.058, 2.645, 0.4]}, pose: [2.381, 0.264]}
  - {shape: {box: [3.703, 0.529, 0.4]}, pose: [-1.058, -0.265]}
  - {shape: {box: [4.232, 0.529, 0.4]}, pose: [-0.793, 0.264]}
  - {shape: {box: [3.703, 0.529, 0.4]}, pose: [-1.058, 0.793]}
  - {shape: {box: [0.529, 2.645, 0.4]}, pose: [-2.645, 2.380]}
  - {shape: {box: [4.232, 0.529, 0.4]}, pose: [0.794, 1.851]}
  - {shape: {box: [4.761, 0.529, 0.4]}, pose: [0.529, 2.380]}
  - {shape: {box: [4.232, 0.529, 0.4]}, pose: [0.794, 2.909]}
  - {shape: {box: [1.058, 1.587, 0.4]}, pose: [2.381, 3.967]}
  - {shape: {box: [3.703, 0.529, 0.4]}, pose: [-1.058, 3.967]}
  - {shape: {box: [4.232, 1.587, 0.4]}, pose: [-0.793, 5.025]}
  - {shape: {box: [0.529, 1.058, 0.4]}, pose: [2.645, 5.290]}
  - {shape: {box: [5.819, 0.529, 0.4]}, pose: [0.000, 6.083]}
