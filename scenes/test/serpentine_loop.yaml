# serpentine_loop: generality dev problem serpentine_dev_006 (`regrasp scenes --family serpentine --set dev`,
# seed 6), kept here for the tests: a regrasp in place that the agent cannot finish where the
# optimizer really leaves the object, and a use_grasp re-solved from the configuration it made ends
# where it started (no_progress: 389 regrasps in 10.8 s before the check, 7 in 1.4 s after).
# serpentine seed 6: agent_radius=0.200 corridor=1.16 cell=0.464 shape=cylinder object=0.325x0.325 corners=6 run=12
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
#   ##################
name: serpentine_loop
bounds: [-4.176, -3.944, 4.176, 3.944]
robot: ../generality/dev/robots/disc_agent_r200.urdf
agent_start: [-3.480, -3.248]
object:
  shape: {cylinder: [0.163, 0.200]}
  start: [-3.016, -2.784]
goal: {center: [-3.480, 2.784], size: [0.278, 0.278]}
obstacles:
  - {shape: {box: [8.352, 0.464, 0.4]}, pose: [0.000, -3.712]}
  - {shape: {box: [0.464, 0.928, 0.4]}, pose: [-3.944, -3.016]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [0.696, -3.248]}
  - {shape: {box: [0.464, 2.320, 0.4]}, pose: [3.944, -1.856]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [-0.696, -2.320]}
  - {shape: {box: [7.424, 0.464, 0.4]}, pose: [-0.464, -1.856]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [-0.696, -1.392]}
  - {shape: {box: [0.464, 2.320, 0.4]}, pose: [-3.944, 0.000]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [0.696, -0.464]}
  - {shape: {box: [7.424, 0.464, 0.4]}, pose: [0.464, 0.000]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [0.696, 0.464]}
  - {shape: {box: [0.464, 2.320, 0.4]}, pose: [3.944, 1.856]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [-0.696, 1.392]}
  - {shape: {box: [7.424, 0.464, 0.4]}, pose: [-0.464, 1.856]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [-0.696, 2.320]}
  - {shape: {box: [0.464, 0.928, 0.4]}, pose: [-3.944, 3.016]}
  - {shape: {box: [6.960, 0.464, 0.4]}, pose: [0.696, 3.248]}
  - {shape: {box: [8.352, 0.464, 0.4]}, pose: [0.000, 3.712]}
