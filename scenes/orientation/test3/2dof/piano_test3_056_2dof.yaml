# piano_test3_056: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000061: agent_radius=0.230 kind=bend bar=1.134x0.207 aspect=5.478 corridor=0.756 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.717 m past it), where a bar at its start yaw (along x, 1.134 m long) overlaps the walls of the 0.756 m leg: no placement unturned is in the goal
name: piano_test3_056_2dof
bounds: [-3.081, -2.403, 0.528, 0.528]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.621, -0.000]
object: {name: bar, shape: {box: [1.134, 0.207, 0.100]}, start: [-1.654, -0.255], mass: 0.3}
goal: {center: [0.000, -1.245], size: [0.736, 0.300]}
obstacles:
  - {shape: {box: [2.653, 0.100, 0.300]}, pose: [-1.705, 0.428]}
  - {shape: {box: [2.653, 0.100, 0.300]}, pose: [-1.705, -0.428]}
  - {shape: {box: [0.100, 0.756, 0.300]}, pose: [-2.981, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.428, 0.428]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.428, -0.428]}
  - {shape: {box: [0.956, 0.100, 0.300]}, pose: [0.000, 0.428]}
  - {shape: {box: [0.100, 0.956, 0.300]}, pose: [0.428, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.428, -0.428]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.428, -0.428]}
  - {shape: {box: [0.100, 1.875, 0.300]}, pose: [-0.428, -1.316]}
  - {shape: {box: [0.100, 1.875, 0.300]}, pose: [0.428, -1.316]}
  - {shape: {box: [0.956, 0.100, 0.300]}, pose: [0.000, -2.303]}
