# yawed-serpentine_test_011: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.186 rad is 2.324 rad from the start yaw -1.773 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000013: agent_radius=0.120 corridor=1.30 cell=0.312 shape=stick aspect=5 object=0.037x0.184 corners=10 run=6 yaw=-1.773 goal_yaw=2.186 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   ############
name: yawed-serpentine_test_011_2dof
bounds: [-1.872, -3.900, 1.872, 3.900]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.092, -3.432]
object:
  shape: {box: [0.037, 0.184, 0.200]}
  start: [-1.092, -3.120, -1.773]
goal: {center: [-1.404, 3.120], size: [0.187, 0.187], yaw: 2.186, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.744, 0.312, 0.4]}, pose: [0.000, -3.744]}
  - {shape: {box: [0.312, 0.624, 0.4]}, pose: [-1.716, -3.276]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [0.468, -3.432]}
  - {shape: {box: [0.312, 1.560, 0.4]}, pose: [1.716, -2.496]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [-0.468, -2.808]}
  - {shape: {box: [3.120, 0.312, 0.4]}, pose: [-0.312, -2.496]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [-0.468, -2.184]}
  - {shape: {box: [0.312, 1.560, 0.4]}, pose: [-1.716, -1.248]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [0.468, -1.560]}
  - {shape: {box: [3.120, 0.312, 0.4]}, pose: [0.312, -1.248]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [0.468, -0.936]}
  - {shape: {box: [0.312, 1.560, 0.4]}, pose: [1.716, 0.000]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [-0.468, -0.312]}
  - {shape: {box: [3.120, 0.312, 0.4]}, pose: [-0.312, 0.000]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [-0.468, 0.312]}
  - {shape: {box: [0.312, 1.560, 0.4]}, pose: [-1.716, 1.248]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [0.468, 0.936]}
  - {shape: {box: [3.120, 0.312, 0.4]}, pose: [0.312, 1.248]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [0.468, 1.560]}
  - {shape: {box: [0.312, 1.560, 0.4]}, pose: [1.716, 2.496]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [-0.468, 2.184]}
  - {shape: {box: [3.120, 0.312, 0.4]}, pose: [-0.312, 2.496]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [-0.468, 2.808]}
  - {shape: {box: [0.312, 0.624, 0.4]}, pose: [-1.716, 3.276]}
  - {shape: {box: [2.808, 0.312, 0.4]}, pose: [0.468, 3.432]}
  - {shape: {box: [3.744, 0.312, 0.4]}, pose: [0.000, 3.744]}
