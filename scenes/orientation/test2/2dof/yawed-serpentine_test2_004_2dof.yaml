# yawed-serpentine_test2_004: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.575 rad is 2.059 rad from the start yaw -1.649 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000005: agent_radius=0.150 corridor=1.31 cell=0.393 shape=box object=0.263x0.263 corners=2 run=5 yaw=-1.649 goal_yaw=2.575 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   #..########
#   #.........#
#   ########..#
#   #########.#
#   ########..#
#   #.........#
#   #..########
#   ###########
name: yawed-serpentine_test2_004_2dof
bounds: [-2.162, -1.768, 2.162, 1.768]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.179, -1.179]
object:
  shape: {box: [0.263, 0.263, 0.200]}
  start: [-1.179, -0.786, -1.649]
goal: {center: [-1.572, 0.786], size: [0.236, 0.236], yaw: 2.575, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.323, 0.393, 0.4]}, pose: [0.000, -1.572]}
  - {shape: {box: [0.393, 0.786, 0.4]}, pose: [-1.965, -0.982]}
  - {shape: {box: [3.144, 0.393, 0.4]}, pose: [0.590, -1.179]}
  - {shape: {box: [0.393, 1.965, 0.4]}, pose: [1.965, 0.000]}
  - {shape: {box: [3.144, 0.393, 0.4]}, pose: [-0.590, -0.393]}
  - {shape: {box: [3.537, 0.393, 0.4]}, pose: [-0.393, 0.000]}
  - {shape: {box: [3.144, 0.393, 0.4]}, pose: [-0.590, 0.393]}
  - {shape: {box: [0.393, 0.786, 0.4]}, pose: [-1.965, 0.983]}
  - {shape: {box: [3.144, 0.393, 0.4]}, pose: [0.590, 1.179]}
  - {shape: {box: [4.323, 0.393, 0.4]}, pose: [0.000, 1.572]}
