# A bar resting turned by an earlier turn (issue 30, yawed-slot): the yaw disc picks it up again and turns it
# into the goal. The tests start turning_use_grasp from the bar at this start turned by 0.4 rad (the end
# of a relaxed plan that turned it, as solve_then_turn does); before the fix the first transfer's grasp was
# written in world axes rather than the object's frame, so every such pick failed the densified check
# ("the pick does not touch the resting object"), as on yawed-slot_dev_059 of the 60-problem dev set.
name: turned_rest_room
bounds: [-1.5, -1.0, 1.5, 1.0]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [-1.0, 0.5]
object:
  shape: {box: [0.6, 0.1, 0.1]}
  start: [-0.5, 0.0]
  mass: 0.3
goal: {center: [0.8, 0.0], size: [0.4, 0.4], yaw: 1.2, yaw_tolerance: 0.2}
obstacles:
  - {shape: {box: [0.1, 0.8, 0.3]}, pose: [0.2, -0.6]}
