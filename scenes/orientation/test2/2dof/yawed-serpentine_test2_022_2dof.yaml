# yawed-serpentine_test2_022: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.829 rad is 3.098 rad from the start yaw -2.356 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000037: agent_radius=0.190 corridor=1.27 cell=0.483 shape=cylinder object=0.280x0.280 corners=5 run=9 yaw=-2.356 goal_yaw=0.829 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #############..#
#   #############..#
#   #############.##
#   ############..##
#   #.............##
#   #..#############
#   #.##############
#   #..#############
#   #.............##
#   ############..##
#   #############.##
#   ############..##
#   #.............##
#   #..#############
#   ################
name: yawed-serpentine_test2_022_2dof
bounds: [-3.864, -3.864, 3.864, 3.864]
robot: robots/disc_agent_r190.urdf
agent_start: [-3.139, -3.139]
object:
  shape: {cylinder: [0.140, 0.200]}
  start: [-2.656, -2.656, -2.356]
goal: {center: [2.657, 3.139], size: [0.290, 0.290], yaw: 0.829, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.728, 0.483, 0.4]}, pose: [0.000, -3.623]}
  - {shape: {box: [0.483, 0.966, 0.4]}, pose: [-3.623, -2.898]}
  - {shape: {box: [6.279, 0.483, 0.4]}, pose: [0.724, -3.139]}
  - {shape: {box: [0.966, 2.415, 0.4]}, pose: [3.381, -1.691]}
  - {shape: {box: [5.796, 0.483, 0.4]}, pose: [-0.966, -2.173]}
  - {shape: {box: [6.279, 0.483, 0.4]}, pose: [-0.724, -1.691]}
  - {shape: {box: [5.796, 0.483, 0.4]}, pose: [-0.966, -1.208]}
  - {shape: {box: [0.483, 2.415, 0.4]}, pose: [-3.623, 0.242]}
  - {shape: {box: [6.279, 0.483, 0.4]}, pose: [0.724, -0.241]}
  - {shape: {box: [6.762, 0.483, 0.4]}, pose: [0.483, 0.242]}
  - {shape: {box: [6.279, 0.483, 0.4]}, pose: [0.724, 0.724]}
  - {shape: {box: [0.966, 1.449, 0.4]}, pose: [3.381, 1.691]}
  - {shape: {box: [5.796, 0.483, 0.4]}, pose: [-0.966, 1.691]}
  - {shape: {box: [6.279, 1.449, 0.4]}, pose: [-0.724, 2.657]}
  - {shape: {box: [0.483, 0.966, 0.4]}, pose: [3.622, 2.898]}
  - {shape: {box: [7.728, 0.483, 0.4]}, pose: [0.000, 3.622]}
