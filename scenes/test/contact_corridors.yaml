# The touching-only pattern of the rai puzzles (a22-4, a23-78, p3-maze: a 0.400 m agent in 0.400 m
# one-cell corridors), in a layout of the project's own: 0.4 m blocks on an 8 x 7 lattice shifted by
# 1 cm so that no map cell centre lies on a corridor's centre line. The 0.2 m box is carried east
# through a one-cell corridor into a 2 x 2 junction room, regrasped from below there, and carried
# north through a second one-cell corridor into the goal room: 1 regrasp. Feasible only touching
# (the agent keeps 0 mm from both corridor walls): infeasible under the comfort model, solvable under
# --clearance contact (core/clearance.h).
name: contact_corridors
bounds: [-1.7, -1.5, 1.7, 1.5]
robot: ../../robots/disc_agent_r20.urdf
agent_start: [-1.39, -0.79]
object:
  shape: {box: [0.2, 0.2, 0.2]}
  start: [-0.99, -0.79]
goal: {center: [1.01, 1.21], size: [0.2, 0.2]}
obstacles:
  - {shape: {box: [3.40, 0.1, 0.4]}, pose: [0.0100, -1.4400]}
  - {shape: {box: [3.40, 0.1, 0.4]}, pose: [0.0100, 1.4600]}
  - {shape: {box: [0.1, 2.80, 0.4]}, pose: [-1.6400, 0.0100]}
  - {shape: {box: [0.1, 2.80, 0.4]}, pose: [1.6600, 0.0100]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.59, -1.19]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.19, -1.19]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.21, -1.19]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [1.41, -1.19]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [1.41, -0.79]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-1.39, -0.39]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.99, -0.39]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.59, -0.39]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.19, -0.39]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.21, -0.39]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.61, -0.39]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [1.41, -0.39]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-1.39, 0.01]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.99, 0.01]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.59, 0.01]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.19, 0.01]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.21, 0.01]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.61, 0.01]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [1.41, 0.01]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-1.39, 0.41]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.99, 0.41]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.59, 0.41]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.19, 0.41]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.21, 0.41]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.61, 0.41]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [1.41, 0.41]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-1.39, 0.81]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.99, 0.81]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.59, 0.81]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.19, 0.81]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.21, 0.81]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-1.39, 1.21]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.99, 1.21]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.59, 1.21]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [-0.19, 1.21]}
  - {shape: {box: [0.4, 0.4, 0.4]}, pose: [0.21, 1.21]}
