# piano_dev_003: orientation dev problem of `regrasp scenes --family piano --set dev`. The 2-DoF twin.
# piano seed 3: agent_radius=0.210 kind=room bar=0.926x0.095 aspect=9.747 corridor=0.661 room=1.246
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.613 m past it), where a bar at its start yaw (along x, 0.926 m long) overlaps the walls of the 0.661 m leg: no placement unturned is in the goal
name: piano_dev_003_2dof
bounds: [-2.996, -0.773, 0.773, 2.353]
robot: robots/disc_agent_r210.urdf
agent_start: [-2.556, 0.000]
object: {name: bar, shape: {box: [0.926, 0.095, 0.100]}, start: [-1.713, -0.263], mass: 0.3}
goal: {center: [0.000, 1.386], size: [0.641, 0.300]}
obstacles:
  - {shape: {box: [2.323, 0.100, 0.300]}, pose: [-1.785, -0.381]}
  - {shape: {box: [2.323, 0.100, 0.300]}, pose: [-1.785, 0.381]}
  - {shape: {box: [0.100, 0.661, 0.300]}, pose: [-2.896, 0.000]}
  - {shape: {box: [0.100, 0.392, 0.300]}, pose: [-0.673, -0.527]}
  - {shape: {box: [0.100, 0.392, 0.300]}, pose: [-0.673, 0.527]}
  - {shape: {box: [1.446, 0.100, 0.300]}, pose: [0.000, -0.673]}
  - {shape: {box: [0.100, 1.446, 0.300]}, pose: [0.673, 0.000]}
  - {shape: {box: [0.392, 0.100, 0.300]}, pose: [-0.527, 0.673]}
  - {shape: {box: [0.392, 0.100, 0.300]}, pose: [0.527, 0.673]}
  - {shape: {box: [0.100, 1.580, 0.300]}, pose: [-0.381, 1.413]}
  - {shape: {box: [0.100, 1.580, 0.300]}, pose: [0.381, 1.413]}
  - {shape: {box: [0.861, 0.100, 0.300]}, pose: [0.000, 2.253]}
