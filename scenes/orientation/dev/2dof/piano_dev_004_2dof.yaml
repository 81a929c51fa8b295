# piano_dev_004: orientation dev problem of `regrasp scenes --family piano --set dev`. The 2-DoF twin.
# piano seed 4: agent_radius=0.220 kind=room bar=1.082x0.224 aspect=4.830 corridor=0.813 room=1.552
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.691 m past it), where a bar at its start yaw (along x, 1.082 m long) overlaps the walls of the 0.813 m leg: no placement unturned is in the goal
name: piano_dev_004_2dof
bounds: [-0.926, -0.926, 3.186, 2.792]
robot: robots/disc_agent_r220.urdf
agent_start: [2.736, 0.000]
object: {name: bar, shape: {box: [1.082, 0.224, 0.100]}, start: [1.805, -0.274], mass: 0.3}
goal: {center: [-0.000, 1.617], size: [0.793, 0.300]}
obstacles:
  - {shape: {box: [2.360, 0.100, 0.300]}, pose: [1.956, -0.456]}
  - {shape: {box: [2.360, 0.100, 0.300]}, pose: [1.956, 0.456]}
  - {shape: {box: [0.100, 0.813, 0.300]}, pose: [3.086, 0.000]}
  - {shape: {box: [0.100, 0.470, 0.300]}, pose: [0.826, -0.641]}
  - {shape: {box: [0.100, 0.470, 0.300]}, pose: [0.826, 0.641]}
  - {shape: {box: [1.752, 0.100, 0.300]}, pose: [-0.000, -0.826]}
  - {shape: {box: [0.100, 1.752, 0.300]}, pose: [-0.826, 0.000]}
  - {shape: {box: [0.470, 0.100, 0.300]}, pose: [0.641, 0.826]}
  - {shape: {box: [0.470, 0.100, 0.300]}, pose: [-0.641, 0.826]}
  - {shape: {box: [0.100, 1.866, 0.300]}, pose: [0.456, 1.709]}
  - {shape: {box: [0.100, 1.866, 0.300]}, pose: [-0.456, 1.709]}
  - {shape: {box: [1.013, 0.100, 0.300]}, pose: [-0.000, 2.692]}
