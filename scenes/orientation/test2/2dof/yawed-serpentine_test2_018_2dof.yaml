# yawed-serpentine_test2_018: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.900 rad is 1.115 rad from the start yaw -0.785 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000030: agent_radius=0.110 corridor=1.38 cell=0.304 shape=cylinder object=0.125x0.125 corners=4 run=11 yaw=-0.785 goal_yaw=-1.900 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #################
#   ##############..#
#   #...............#
#   #..##############
#   #.###############
#   #..##############
#   #...............#
#   ##############..#
#   ###############.#
#   ##############..#
#   #...............#
#   #..##############
#   #################
name: yawed-serpentine_test2_018_2dof
bounds: [-2.584, -1.976, 2.584, 1.976]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.824, -1.520]
object:
  shape: {cylinder: [0.062, 0.200]}
  start: [-1.824, -1.216, -0.785]
goal: {center: [2.128, 1.216], size: [0.182, 0.182], yaw: -1.900, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.168, 0.304, 0.4]}, pose: [0.000, -1.824]}
  - {shape: {box: [0.304, 0.608, 0.4]}, pose: [-2.432, -1.368]}
  - {shape: {box: [4.256, 0.304, 0.4]}, pose: [0.456, -1.520]}
  - {shape: {box: [0.304, 1.520, 0.4]}, pose: [2.432, -0.608]}
  - {shape: {box: [4.256, 0.304, 0.4]}, pose: [-0.456, -0.912]}
  - {shape: {box: [4.560, 0.304, 0.4]}, pose: [-0.304, -0.608]}
  - {shape: {box: [4.256, 0.304, 0.4]}, pose: [-0.456, -0.304]}
  - {shape: {box: [0.304, 1.520, 0.4]}, pose: [-2.432, 0.608]}
  - {shape: {box: [4.256, 0.304, 0.4]}, pose: [0.456, 0.304]}
  - {shape: {box: [4.560, 0.304, 0.4]}, pose: [0.304, 0.608]}
  - {shape: {box: [4.256, 0.304, 0.4]}, pose: [0.456, 0.912]}
  - {shape: {box: [0.304, 0.608, 0.4]}, pose: [2.432, 1.368]}
  - {shape: {box: [4.256, 0.304, 0.4]}, pose: [-0.456, 1.520]}
  - {shape: {box: [5.168, 0.304, 0.4]}, pose: [0.000, 1.824]}
