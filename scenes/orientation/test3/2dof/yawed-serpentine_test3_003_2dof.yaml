# yawed-serpentine_test3_003: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.620 rad is 1.839 rad from the start yaw -1.219 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000007: agent_radius=0.140 corridor=1.21 cell=0.339 shape=stick aspect=5 object=0.149x0.030 corners=8 run=8 yaw=-1.219 goal_yaw=0.620 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ###########..#
#   #............#
#   #..###########
#   #.############
#   #..###########
#   #............#
#   ###########..#
#   ############.#
#   ###########..#
#   #............#
#   #..###########
#   #.############
#   #..###########
#   #............#
#   ###########..#
#   ############.#
#   ###########..#
#   #............#
#   #..###########
#   ##############
name: yawed-serpentine_test3_003_2dof
bounds: [-2.373, -3.560, 2.373, 3.560]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.865, -3.051]
object:
  shape: {box: [0.149, 0.030, 0.200]}
  start: [-1.526, -2.712, -1.219]
goal: {center: [1.865, 2.712], size: [0.203, 0.203], yaw: 0.620, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.746, 0.339, 0.4]}, pose: [0.000, -3.390]}
  - {shape: {box: [0.339, 0.678, 0.4]}, pose: [-2.204, -2.882]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [0.509, -3.051]}
  - {shape: {box: [0.339, 1.695, 0.4]}, pose: [2.204, -2.034]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [-0.509, -2.373]}
  - {shape: {box: [4.068, 0.339, 0.4]}, pose: [-0.339, -2.034]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [-0.509, -1.695]}
  - {shape: {box: [0.339, 1.695, 0.4]}, pose: [-2.204, -0.678]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [0.509, -1.017]}
  - {shape: {box: [4.068, 0.339, 0.4]}, pose: [0.339, -0.678]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [0.509, -0.339]}
  - {shape: {box: [0.339, 1.695, 0.4]}, pose: [2.204, 0.678]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [-0.509, 0.339]}
  - {shape: {box: [4.068, 0.339, 0.4]}, pose: [-0.339, 0.678]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [-0.509, 1.017]}
  - {shape: {box: [0.339, 1.695, 0.4]}, pose: [-2.204, 2.034]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [0.509, 1.695]}
  - {shape: {box: [4.068, 0.339, 0.4]}, pose: [0.339, 2.034]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [0.509, 2.373]}
  - {shape: {box: [0.339, 0.678, 0.4]}, pose: [2.204, 2.882]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [-0.509, 3.051]}
  - {shape: {box: [4.746, 0.339, 0.4]}, pose: [0.000, 3.390]}
