# serpentine_test2_031: generality test2 problem of `regrasp scenes --family serpentine --set test2`.
# serpentine seed 2000031: agent_radius=0.150 corridor=1.33 cell=0.399 shape=box object=0.211x0.211 corners=3 run=12
# Layout ('#' wall cell, '.' free):
#   ###################
#   #..################
#   #..################
#   ##.################
#   ##..###############
#   ##................#
#   ################..#
#   #################.#
#   ################..#
#   ##................#
#   ##..###############
#   ###################
name: serpentine_test2_031
bounds: [-3.791, -2.394, 3.791, 2.394]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.793, -1.397]
object:
  shape: {box: [0.211, 0.211, 0.200]}
  start: [-2.394, -1.397]
goal: {center: [-2.793, 1.796], size: [0.239, 0.239]}
obstacles:
  - {shape: {box: [7.581, 0.399, 0.4]}, pose: [0.000, -2.195]}
  - {shape: {box: [0.798, 0.798, 0.4]}, pose: [-3.392, -1.596]}
  - {shape: {box: [5.985, 0.399, 0.4]}, pose: [0.798, -1.796]}
  - {shape: {box: [0.399, 1.995, 0.4]}, pose: [3.591, -0.599]}
  - {shape: {box: [6.384, 0.399, 0.4]}, pose: [-0.599, -0.998]}
  - {shape: {box: [6.783, 0.399, 0.4]}, pose: [-0.399, -0.599]}
  - {shape: {box: [6.384, 0.399, 0.4]}, pose: [-0.599, -0.200]}
  - {shape: {box: [0.798, 1.197, 0.4]}, pose: [-3.392, 0.599]}
  - {shape: {box: [5.985, 0.399, 0.4]}, pose: [0.798, 0.599]}
  - {shape: {box: [6.384, 1.197, 0.4]}, pose: [0.599, 1.397]}
  - {shape: {box: [0.399, 0.798, 0.4]}, pose: [-3.591, 1.596]}
  - {shape: {box: [7.581, 0.399, 0.4]}, pose: [0.000, 2.194]}
