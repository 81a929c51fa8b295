# Two detour gaps of the slot families' kind, off each other's seed grid (issue 30, yawed-slot): a 0.4 x
# 0.08 m stick, lying across, must be turned along and carried through two gaps of 2r + 4 cm (0.34 m, the
# 0.15 m yaw disc) in two walls, up into the goal, which asks it turned by 90 degrees. Gap A (x = -0.40) lies
# on the columns of the 5 cm turning seed grid shifted by half a cell, 2.5 cm off the unshifted ones; gap B
# (x = 0.425) on the unshifted columns, 2.5 cm off the shifted ones: with 1.6 cm of play either side after
# the seed clearance, no grid of cell centres holds both (yawed-slot_dev_012's pattern); snapped nodes do.
name: stick_two_gaps
bounds: [-0.96, -1.7, 0.96, 1.22]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [0.1, -1.1]
object:
  shape: {box: [0.4, 0.08, 0.1]}
  start: [-0.35, -1.1]
  mass: 0.3
goal: {center: [0.425, 0.85], size: [0.4, 0.4], yaw: 1.5708, yaw_tolerance: 0.3}
obstacles:
  # the lower wall (y = -0.45), gap A at x in [-0.57, -0.23]
  - {shape: {box: [0.39, 0.1, 0.3]}, pose: [-0.765, -0.45]}
  - {shape: {box: [1.19, 0.1, 0.3]}, pose: [0.365, -0.45]}
  # the upper wall (y = 0.45), gap B at x in [0.255, 0.595]
  - {shape: {box: [1.215, 0.1, 0.3]}, pose: [-0.3525, 0.45]}
  - {shape: {box: [0.365, 0.1, 0.3]}, pose: [0.7775, 0.45]}
