# piano_test_025: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000030: agent_radius=0.130 kind=room bar=0.842x0.202 aspect=4.168 corridor=0.618 room=1.262
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.571 m past it), where a bar at its start yaw (along x, 0.842 m long) overlaps the walls of the 0.618 m leg: no placement unturned is in the goal
name: piano_test_025_2dof
bounds: [-0.781, -2.462, 2.799, 0.781]
robot: robots/disc_agent_r130.urdf
agent_start: [2.439, -0.000]
object: {name: bar, shape: {box: [0.842, 0.202, 0.100]}, start: [1.718, -0.188], mass: 0.3}
goal: {center: [-0.000, -1.352], size: [0.598, 0.300]}
obstacles:
  - {shape: {box: [2.118, 0.100, 0.300]}, pose: [1.690, 0.359]}
  - {shape: {box: [2.118, 0.100, 0.300]}, pose: [1.690, -0.359]}
  - {shape: {box: [0.100, 0.618, 0.300]}, pose: [2.699, -0.000]}
  - {shape: {box: [0.100, 0.422, 0.300]}, pose: [0.681, 0.520]}
  - {shape: {box: [0.100, 0.422, 0.300]}, pose: [0.681, -0.520]}
  - {shape: {box: [1.462, 0.100, 0.300]}, pose: [-0.000, 0.681]}
  - {shape: {box: [0.100, 1.462, 0.300]}, pose: [-0.681, -0.000]}
  - {shape: {box: [0.422, 0.100, 0.300]}, pose: [0.520, -0.681]}
  - {shape: {box: [0.422, 0.100, 0.300]}, pose: [-0.520, -0.681]}
  - {shape: {box: [0.100, 1.681, 0.300]}, pose: [0.359, -1.472]}
  - {shape: {box: [0.100, 1.681, 0.300]}, pose: [-0.359, -1.472]}
  - {shape: {box: [0.818, 0.100, 0.300]}, pose: [-0.000, -2.362]}
