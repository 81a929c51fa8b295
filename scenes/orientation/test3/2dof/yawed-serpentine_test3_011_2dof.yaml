# yawed-serpentine_test3_011: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.157 rad is 3.086 rad from the start yaw 1.040 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000016: agent_radius=0.150 corridor=1.35 cell=0.405 shape=ell object=0.279x0.279 corners=8 run=5 yaw=1.040 goal_yaw=-2.157 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   ########..#
#   #.........#
#   #..########
#   #.#########
#   #..########
#   #.........#
#   ########..#
#   #########.#
#   ########..#
#   #.........#
#   #..########
#   #.#########
#   #..########
#   #.........#
#   ########..#
#   #########.#
#   ########..#
#   #.........#
#   #..########
#   ###########
name: yawed-serpentine_test3_011_2dof
bounds: [-2.228, -4.253, 2.228, 4.253]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.215, -3.645]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.465}}
  start: [-1.215, -3.240, 1.040]
goal: {center: [1.620, 3.240], size: [0.243, 0.243], yaw: -2.157, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.455, 0.405, 0.4]}, pose: [0.000, -4.050]}
  - {shape: {box: [0.405, 0.810, 0.4]}, pose: [-2.025, -3.443]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [0.607, -3.645]}
  - {shape: {box: [0.405, 2.025, 0.4]}, pose: [2.025, -2.430]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [-0.607, -2.835]}
  - {shape: {box: [3.645, 0.405, 0.4]}, pose: [-0.405, -2.430]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [-0.607, -2.025]}
  - {shape: {box: [0.405, 2.025, 0.4]}, pose: [-2.025, -0.810]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [0.607, -1.215]}
  - {shape: {box: [3.645, 0.405, 0.4]}, pose: [0.405, -0.810]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [0.607, -0.405]}
  - {shape: {box: [0.405, 2.025, 0.4]}, pose: [2.025, 0.810]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [-0.607, 0.405]}
  - {shape: {box: [3.645, 0.405, 0.4]}, pose: [-0.405, 0.810]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [-0.607, 1.215]}
  - {shape: {box: [0.405, 2.025, 0.4]}, pose: [-2.025, 2.430]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [0.607, 2.025]}
  - {shape: {box: [3.645, 0.405, 0.4]}, pose: [0.405, 2.430]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [0.607, 2.835]}
  - {shape: {box: [0.405, 0.810, 0.4]}, pose: [2.025, 3.442]}
  - {shape: {box: [3.240, 0.405, 0.4]}, pose: [-0.607, 3.645]}
  - {shape: {box: [4.455, 0.405, 0.4]}, pose: [0.000, 4.050]}
