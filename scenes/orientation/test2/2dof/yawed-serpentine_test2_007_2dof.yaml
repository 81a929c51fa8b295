# yawed-serpentine_test2_007: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.989 rad is 0.899 rad from the start yaw -1.090 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000011: agent_radius=0.130 corridor=1.16 cell=0.302 shape=cylinder object=0.148x0.148 corners=4 run=6 yaw=-1.090 goal_yaw=-1.989 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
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
name: yawed-serpentine_test2_007_2dof
bounds: [-1.812, -1.963, 1.812, 1.963]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.359, -1.510]
object:
  shape: {cylinder: [0.074, 0.200]}
  start: [-1.057, -1.208, -1.090]
goal: {center: [1.359, 1.208], size: [0.181, 0.181], yaw: -1.989, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.624, 0.302, 0.4]}, pose: [0.000, -1.812]}
  - {shape: {box: [0.302, 0.604, 0.4]}, pose: [-1.661, -1.359]}
  - {shape: {box: [2.718, 0.302, 0.4]}, pose: [0.453, -1.510]}
  - {shape: {box: [0.302, 1.510, 0.4]}, pose: [1.661, -0.604]}
  - {shape: {box: [2.718, 0.302, 0.4]}, pose: [-0.453, -0.906]}
  - {shape: {box: [3.020, 0.302, 0.4]}, pose: [-0.302, -0.604]}
  - {shape: {box: [2.718, 0.302, 0.4]}, pose: [-0.453, -0.302]}
  - {shape: {box: [0.302, 1.510, 0.4]}, pose: [-1.661, 0.604]}
  - {shape: {box: [2.718, 0.302, 0.4]}, pose: [0.453, 0.302]}
  - {shape: {box: [3.020, 0.302, 0.4]}, pose: [0.302, 0.604]}
  - {shape: {box: [2.718, 0.302, 0.4]}, pose: [0.453, 0.906]}
  - {shape: {box: [0.302, 0.604, 0.4]}, pose: [1.661, 1.359]}
  - {shape: {box: [2.718, 0.302, 0.4]}, pose: [-0.453, 1.510]}
  - {shape: {box: [3.624, 0.302, 0.4]}, pose: [0.000, 1.812]}
