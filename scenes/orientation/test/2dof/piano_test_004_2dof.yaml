# piano_test_004: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000004: agent_radius=0.230 kind=room bar=0.917x0.094 aspect=9.755 corridor=0.701 room=1.272
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.609 m past it), where a bar at its start yaw (along x, 0.917 m long) overlaps the walls of the 0.701 m leg: no placement unturned is in the goal
name: piano_test_004_2dof
bounds: [-2.712, -0.786, 0.786, 2.646]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.252, 0.000]
object: {name: bar, shape: {box: [0.917, 0.094, 0.100]}, start: [-1.394, 0.284], mass: 0.3}
goal: {center: [0.000, 1.395], size: [0.681, 0.300]}
obstacles:
  - {shape: {box: [2.026, 0.100, 0.300]}, pose: [-1.649, -0.400]}
  - {shape: {box: [2.026, 0.100, 0.300]}, pose: [-1.649, 0.400]}
  - {shape: {box: [0.100, 0.701, 0.300]}, pose: [-2.612, 0.000]}
  - {shape: {box: [0.100, 0.386, 0.300]}, pose: [-0.686, -0.543]}
  - {shape: {box: [0.100, 0.386, 0.300]}, pose: [-0.686, 0.543]}
  - {shape: {box: [1.472, 0.100, 0.300]}, pose: [0.000, -0.686]}
  - {shape: {box: [0.100, 1.472, 0.300]}, pose: [0.686, 0.000]}
  - {shape: {box: [0.386, 0.100, 0.300]}, pose: [-0.543, 0.686]}
  - {shape: {box: [0.386, 0.100, 0.300]}, pose: [0.543, 0.686]}
  - {shape: {box: [0.100, 1.860, 0.300]}, pose: [-0.400, 1.566]}
  - {shape: {box: [0.100, 1.860, 0.300]}, pose: [0.400, 1.566]}
  - {shape: {box: [0.901, 0.100, 0.300]}, pose: [0.000, 2.546]}
