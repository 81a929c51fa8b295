# yawed-serpentine_dev_003: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.25, 185 yaw step(s) of 2.5 deg (grid 0.020 m, 548606 nodes expanded)
# needs a turn: the goal yaw -2.976 rad is 1.217 rad from the start yaw -1.759 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 5: agent_radius=0.100 corridor=1.40 cell=0.280 shape=ell object=0.176x0.176 corners=10 run=3 yaw=-1.759 goal_yaw=-2.976 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #.#######
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #.#######
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #########
name: yawed-serpentine_dev_003
bounds: [-1.260, -3.500, 1.260, 3.500]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.840, -2.800]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.293333}}
  start: [-0.560, -2.800, -1.759]
goal: {center: [-0.840, 2.800], size: [0.168, 0.168], yaw: -2.976, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.520, 0.280, 0.4]}, pose: [0.000, -3.360]}
  - {shape: {box: [0.280, 0.560, 0.4]}, pose: [-1.120, -2.940]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [0.420, -3.080]}
  - {shape: {box: [0.280, 1.400, 0.4]}, pose: [1.120, -2.240]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [-0.420, -2.520]}
  - {shape: {box: [1.960, 0.280, 0.4]}, pose: [-0.280, -2.240]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [-0.420, -1.960]}
  - {shape: {box: [0.280, 1.400, 0.4]}, pose: [-1.120, -1.120]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [0.420, -1.400]}
  - {shape: {box: [1.960, 0.280, 0.4]}, pose: [0.280, -1.120]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [0.420, -0.840]}
  - {shape: {box: [0.280, 1.400, 0.4]}, pose: [1.120, 0.000]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [-0.420, -0.280]}
  - {shape: {box: [1.960, 0.280, 0.4]}, pose: [-0.280, 0.000]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [-0.420, 0.280]}
  - {shape: {box: [0.280, 1.400, 0.4]}, pose: [-1.120, 1.120]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [0.420, 0.840]}
  - {shape: {box: [1.960, 0.280, 0.4]}, pose: [0.280, 1.120]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [0.420, 1.400]}
  - {shape: {box: [0.280, 1.400, 0.4]}, pose: [1.120, 2.240]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [-0.420, 1.960]}
  - {shape: {box: [1.960, 0.280, 0.4]}, pose: [-0.280, 2.240]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [-0.420, 2.520]}
  - {shape: {box: [0.280, 0.560, 0.4]}, pose: [-1.120, 2.940]}
  - {shape: {box: [1.680, 0.280, 0.4]}, pose: [0.420, 3.080]}
  - {shape: {box: [2.520, 0.280, 0.4]}, pose: [0.000, 3.360]}
