# A rectangular pusher that turns (robots/pusher_yaw.urdf: a box 0.15 m deep, 0.5 m wide) left of a
# wall with a 0.3 m doorway; the box to carry lies right of it. At yaw 0 the pusher is too wide for the
# doorway (0.5 > 0.3 m); turned by pi/2 it passes with 0.075 m each side. `regrasp info`, `render`,
# `view` and `replay` take it (tests/sim/box_agent_replay_test.cpp replays a plan through the doorway);
# `regrasp plan` does not plan for a box agent yet (exit 2).
name: pusher_doorway
bounds: [-1.5, -1.0, 1.5, 1.0]
robot: ../../robots/pusher_yaw.urdf
agent_start: [-0.8, 0.0]
object:
  shape: {box: [0.2, 0.2, 0.1]}
  start: [0.9, -0.5]
  mass: 0.3
goal: {center: [0.9, 0.5], size: [0.2, 0.2]}
obstacles:
  - {shape: {box: [0.1, 0.85, 0.3]}, pose: [0.0, -0.575]}
  - {shape: {box: [0.1, 0.85, 0.3]}, pose: [0.0, 0.575]}
