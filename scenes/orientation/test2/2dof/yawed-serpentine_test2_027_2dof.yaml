# yawed-serpentine_test2_027: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.704 rad is 0.269 rad from the start yaw 1.973 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000044: agent_radius=0.140 corridor=1.35 cell=0.378 shape=ell object=0.253x0.253 corners=16 run=5 yaw=1.973 goal_yaw=1.704 yaw_tolerance=0.200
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
name: yawed-serpentine_test2_027_2dof
bounds: [-2.079, -6.993, 2.079, 6.993]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.134, -6.426]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.421667}}
  start: [-1.134, -6.048, 1.973]
goal: {center: [1.512, 6.048], size: [0.227, 0.227], yaw: 1.704, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.158, 0.378, 0.4]}, pose: [0.000, -6.804]}
  - {shape: {box: [0.378, 0.756, 0.4]}, pose: [-1.890, -6.237]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, -6.426]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [1.890, -5.292]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, -5.670]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [-0.378, -5.292]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, -4.914]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [-1.890, -3.780]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, -4.158]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [0.378, -3.780]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, -3.402]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [1.890, -2.268]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, -2.646]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [-0.378, -2.268]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, -1.890]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [-1.890, -0.756]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, -1.134]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [0.378, -0.756]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, -0.378]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [1.890, 0.756]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, 0.378]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [-0.378, 0.756]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, 1.134]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [-1.890, 2.268]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, 1.890]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [0.378, 2.268]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, 2.646]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [1.890, 3.780]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, 3.402]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [-0.378, 3.780]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, 4.158]}
  - {shape: {box: [0.378, 1.890, 0.4]}, pose: [-1.890, 5.292]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, 4.914]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [0.378, 5.292]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [0.567, 5.670]}
  - {shape: {box: [0.378, 0.756, 0.4]}, pose: [1.890, 6.237]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-0.567, 6.426]}
  - {shape: {box: [4.158, 0.378, 0.4]}, pose: [0.000, 6.804]}
