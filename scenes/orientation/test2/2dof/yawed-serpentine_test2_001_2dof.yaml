# yawed-serpentine_test2_001: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.414 rad is 1.213 rad from the start yaw -2.627 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000001: agent_radius=0.130 corridor=1.23 cell=0.320 shape=ell object=0.154x0.154 corners=9 run=10 yaw=-2.627 goal_yaw=-1.414 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #################
#   ##############..#
#   ##############..#
#   ##############.##
#   #############..##
#   #..............##
#   #..##############
#   #.###############
#   #..##############
#   #..............##
#   #############..##
#   ##############.##
#   #############..##
#   #..............##
#   #..##############
#   #.###############
#   #..##############
#   #..............##
#   #############..##
#   ##############.##
#   #############..##
#   #..............##
#   #..##############
#   #################
name: yawed-serpentine_test2_001_2dof
bounds: [-2.720, -3.840, 2.720, 3.840]
robot: robots/disc_agent_r130.urdf
agent_start: [-2.240, -3.040]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.256667}}
  start: [-1.920, -3.040, -2.627]
goal: {center: [1.920, 3.360], size: [0.192, 0.192], yaw: -1.414, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.440, 0.320, 0.4]}, pose: [0.000, -3.680]}
  - {shape: {box: [0.320, 0.640, 0.4]}, pose: [-2.560, -3.200]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [0.480, -3.360]}
  - {shape: {box: [0.640, 1.600, 0.4]}, pose: [2.400, -2.400]}
  - {shape: {box: [4.160, 0.320, 0.4]}, pose: [-0.640, -2.720]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [-0.480, -2.400]}
  - {shape: {box: [4.160, 0.320, 0.4]}, pose: [-0.640, -2.080]}
  - {shape: {box: [0.320, 1.600, 0.4]}, pose: [-2.560, -1.120]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [0.480, -1.440]}
  - {shape: {box: [4.800, 0.320, 0.4]}, pose: [0.320, -1.120]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [0.480, -0.800]}
  - {shape: {box: [0.640, 1.600, 0.4]}, pose: [2.400, 0.160]}
  - {shape: {box: [4.160, 0.320, 0.4]}, pose: [-0.640, -0.160]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [-0.480, 0.160]}
  - {shape: {box: [4.160, 0.320, 0.4]}, pose: [-0.640, 0.480]}
  - {shape: {box: [0.320, 1.600, 0.4]}, pose: [-2.560, 1.440]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [0.480, 1.120]}
  - {shape: {box: [4.800, 0.320, 0.4]}, pose: [0.320, 1.440]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [0.480, 1.760]}
  - {shape: {box: [0.640, 0.960, 0.4]}, pose: [2.400, 2.400]}
  - {shape: {box: [4.160, 0.320, 0.4]}, pose: [-0.640, 2.400]}
  - {shape: {box: [4.480, 0.960, 0.4]}, pose: [-0.480, 3.040]}
  - {shape: {box: [0.320, 0.640, 0.4]}, pose: [2.560, 3.200]}
  - {shape: {box: [5.440, 0.320, 0.4]}, pose: [0.000, 3.680]}
