# piano_test_067: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000075: agent_radius=0.220 kind=room bar=0.833x0.097 aspect=8.588 corridor=0.647 room=1.246
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.567 m past it), where a bar at its start yaw (along x, 0.833 m long) overlaps the walls of the 0.647 m leg: no placement unturned is in the goal
name: piano_test_067_2dof
bounds: [-0.773, -0.773, 3.018, 2.311]
robot: robots/disc_agent_r220.urdf
agent_start: [2.568, 0.000]
object: {name: bar, shape: {box: [0.833, 0.097, 0.100]}, start: [1.762, 0.255], mass: 0.3}
goal: {center: [-0.000, 1.340], size: [0.627, 0.300]}
obstacles:
  - {shape: {box: [2.345, 0.100, 0.300]}, pose: [1.796, -0.374]}
  - {shape: {box: [2.345, 0.100, 0.300]}, pose: [1.796, 0.374]}
  - {shape: {box: [0.100, 0.647, 0.300]}, pose: [2.918, 0.000]}
  - {shape: {box: [0.100, 0.399, 0.300]}, pose: [0.673, -0.523]}
  - {shape: {box: [0.100, 0.399, 0.300]}, pose: [0.673, 0.523]}
  - {shape: {box: [1.446, 0.100, 0.300]}, pose: [-0.000, -0.673]}
  - {shape: {box: [0.100, 1.446, 0.300]}, pose: [-0.673, 0.000]}
  - {shape: {box: [0.399, 0.100, 0.300]}, pose: [0.523, 0.673]}
  - {shape: {box: [0.399, 0.100, 0.300]}, pose: [-0.523, 0.673]}
  - {shape: {box: [0.100, 1.538, 0.300]}, pose: [0.374, 1.392]}
  - {shape: {box: [0.100, 1.538, 0.300]}, pose: [-0.374, 1.392]}
  - {shape: {box: [0.847, 0.100, 0.300]}, pose: [-0.000, 2.211]}
