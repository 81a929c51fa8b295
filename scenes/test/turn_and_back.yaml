# Turn and turn back (issue 30; the pattern of 23-lgp-benchmarks' sofa.g, a scene of our own): a 0.3 x 0.6 m
# box, long along y, passes the 0.5 m corridor between two rooms only turned by about 90 degrees, and the goal
# asks for its start yaw again (0 +- 0.05 rad). The yaw disc (robots/disc_agent_yaw.urdf, radius 0.15 m)
# turns it in the left room, pushes it through from an end and turns it back in the right room: a net turn of
# zero. The 2-D map has no path (the box cannot pass unturned).
name: turn_and_back
bounds: [-2.0, -1.0, 2.0, 1.0]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [-1.6, 0.0]
object:
  shape: {box: [0.3, 0.6, 0.1]}
  start: [-1.1, 0.0]
  mass: 0.3
goal: {center: [1.1, 0.0], size: [0.3, 0.3], yaw: 0.0, yaw_tolerance: 0.05}
obstacles:
  - {shape: {box: [0.6, 0.75, 0.3]}, pose: [0.0, 0.625]}    # the dividing wall above the corridor
  - {shape: {box: [0.6, 0.75, 0.3]}, pose: [0.0, -0.625]}   # and below it
  - {shape: {box: [4.2, 0.1, 0.3]}, pose: [0.0, 1.05]}      # outer walls
  - {shape: {box: [4.2, 0.1, 0.3]}, pose: [0.0, -1.05]}
  - {shape: {box: [0.1, 2.2, 0.3]}, pose: [-2.05, 0.0]}
  - {shape: {box: [0.1, 2.2, 0.3]}, pose: [2.05, 0.0]}
