# yawed-serpentine_test2_008: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.949 rad is 1.895 rad from the start yaw -2.844 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000012: agent_radius=0.240 corridor=1.42 cell=0.682 shape=cylinder object=0.341x0.341 corners=10 run=12 yaw=-2.844 goal_yaw=-0.949 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   #..###############
#   #................#
#   ###############..#
#   ################.#
#   ###############..#
#   #................#
#   #..###############
#   #.################
#   #..###############
#   #................#
#   ###############..#
#   ################.#
#   ###############..#
#   #................#
#   #..###############
#   #.################
#   #..###############
#   #................#
#   ###############..#
#   ################.#
#   ###############..#
#   #................#
#   #..###############
#   ##################
name: yawed-serpentine_test2_008_2dof
bounds: [-6.138, -8.525, 6.138, 8.525]
robot: robots/disc_agent_r240.urdf
agent_start: [-4.433, -7.502]
object:
  shape: {cylinder: [0.171, 0.200]}
  start: [-4.433, -6.820, -2.844]
goal: {center: [-5.115, 6.820], size: [0.409, 0.409], yaw: -0.949, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [12.276, 0.682, 0.4]}, pose: [0.000, -8.184]}
  - {shape: {box: [0.682, 1.364, 0.4]}, pose: [-5.797, -7.161]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [1.023, -7.502]}
  - {shape: {box: [0.682, 3.410, 0.4]}, pose: [5.797, -5.456]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [-1.023, -6.138]}
  - {shape: {box: [10.912, 0.682, 0.4]}, pose: [-0.682, -5.456]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [-1.023, -4.774]}
  - {shape: {box: [0.682, 3.410, 0.4]}, pose: [-5.797, -2.728]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [1.023, -3.410]}
  - {shape: {box: [10.912, 0.682, 0.4]}, pose: [0.682, -2.728]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [1.023, -2.046]}
  - {shape: {box: [0.682, 3.410, 0.4]}, pose: [5.797, 0.000]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [-1.023, -0.682]}
  - {shape: {box: [10.912, 0.682, 0.4]}, pose: [-0.682, 0.000]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [-1.023, 0.682]}
  - {shape: {box: [0.682, 3.410, 0.4]}, pose: [-5.797, 2.728]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [1.023, 2.046]}
  - {shape: {box: [10.912, 0.682, 0.4]}, pose: [0.682, 2.728]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [1.023, 3.410]}
  - {shape: {box: [0.682, 3.410, 0.4]}, pose: [5.797, 5.456]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [-1.023, 4.774]}
  - {shape: {box: [10.912, 0.682, 0.4]}, pose: [-0.682, 5.456]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [-1.023, 6.138]}
  - {shape: {box: [0.682, 1.364, 0.4]}, pose: [-5.797, 7.161]}
  - {shape: {box: [10.230, 0.682, 0.4]}, pose: [1.023, 7.502]}
  - {shape: {box: [12.276, 0.682, 0.4]}, pose: [0.000, 8.184]}
