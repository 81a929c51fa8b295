# A world in the 23-lgp-benchmarks dialect (is_* roles; objects are rigid frames on a place), written
# for the tests after that set's pattern of two objects into one place: a pocket along the north wall.
World { X: [0, 0, 0, 1, 0, 0, 0] }
table_base (World) { Q: [0 0 .6] shape: marker, size: [.03] }
table (table_base) { shape: ssBox, Q: [0 0 -.1], size: [2.4 2.2 .1 .02], contact, logical: { is_place } }
agent (table_base) { joint: transXY, limits: [-1.1 -1 1.1 1], shape: ssCylinder, size: [.1 .15 .01], contact: 1,
  Q: [0 -.2 0], logical: { is_gripper } }
a (table) { joint: rigid, shape: ssBox, size: [.25 .25 .1 .01], contact: 1, Q: [.6 -.4 .1] }
b (table) { joint: rigid, shape: ssBox, size: [.25 .25 .1 .01], contact: 1, Q: [-.5 -.5 .1] }
pocket (table_base) { shape: ssBox, size: [.8 .2 .1 .005], contact: 0, Q: [-.7 .8 0], logical: { is_place } }
spot (table_base) { shape: ssBox, size: [.1 .1 .1 .005], contact: 0, Q: [.5 .5 0], logical: { is_pose } }
_shelf (table_base) { shape: ssBox, size: [1.4 .1 .1 .005], contact: 1, Q: [-.5 .45 0] }
_n (table_base) { shape: ssBox, size: [2.4 .05 .1 .005], contact: 1, Q: [0 1.075 0] }
_s (table_base) { shape: ssBox, size: [2.4 .05 .1 .005], contact: 1, Q: [0 -1.075 0] }
_e (table_base) { shape: ssBox, size: [.05 2.2 .1 .005], contact: 1, Q: [1.175 0 0] }
_w (table_base) { shape: ssBox, size: [.05 2.2 .1 .005], contact: 1, Q: [-1.175 0 0] }
camera_init: { X: [0 0 3 0 1 0 0], width: 400 height: 400, focalLength: 1, zRange: [.5, 10] }
