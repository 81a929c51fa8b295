# The sofa pattern of rai's LGP puzzles (23-lgp-benchmarks puzzles/sofa.g), in a scene of the
# project's own: an agent that turns (joint:transXYPhi, a disc of radius 0.1 m), a 0.5 x 0.15 m box
# lying with its long side across a 0.3 m doorway (so it must turn to pass), and a poseEq goal
# (turn_door.lgp) on the far side turned by 90 degrees: the box must end there turned.
World { X:[0 0 0 1 0 0 0] }
table_base (World) { Q:[0 0 .6], shape:marker, size:[.03] }
table (table_base) { shape:ssBox, Q:[0 0 -.1], size:[2 2 .1 .02], contact:1, logical:{ is_place } }
agent (table_base) { joint:transXYPhi, limits:[-1 -1 -4 1 1 4], shape:ssCylinder, size:[.1 .1 .01], contact:1,
  Q:[-0.5 -0.6 0], logical:{ is_gripper } }
obj (table) { joint:rigid, shape:ssBox, size:[.5 .15 .1 .01], contact:1, Q:[0 -0.5 .1] }
goal (table_base) { shape:ssBox, size:[.2 .2 .1 .005], contact:0, Q:<t(0 .5 0) d(90 0 0 1)>, logical:{ is_pose } }
wall_w (table_base) { shape:ssBox, size:[.85 .05 .1 .005], contact:1, Q:[-0.575 0 0] }
wall_e (table_base) { shape:ssBox, size:[.85 .05 .1 .005], contact:1, Q:[0.575 0 0] }
bound_w (table_base) { shape:ssBox, size:[.05 2 .1 .005], contact:1, Q:[-0.975 0 0] }
bound_e (table_base) { shape:ssBox, size:[.05 2 .1 .005], contact:1, Q:[0.975 0 0] }
bound_s (table_base) { shape:ssBox, size:[2 .05 .1 .005], contact:1, Q:[0 -0.975 0] }
bound_n (table_base) { shape:ssBox, size:[2 .05 .1 .005], contact:1, Q:[0 0.975 0] }
