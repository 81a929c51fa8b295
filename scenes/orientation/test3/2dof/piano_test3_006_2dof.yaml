# piano_test3_006: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000007: agent_radius=0.220 kind=room bar=0.910x0.127 aspect=7.165 corridor=0.702 room=1.338
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.605 m past it), where a bar at its start yaw (along x, 0.910 m long) overlaps the walls of the 0.702 m leg: no placement unturned is in the goal
name: piano_test3_006_2dof
bounds: [-0.819, -2.493, 2.680, 0.819]
robot: robots/disc_agent_r220.urdf
agent_start: [2.230, -0.000]
object: {name: bar, shape: {box: [0.910, 0.127, 0.100]}, start: [1.385, 0.267], mass: 0.3}
goal: {center: [-0.000, -1.424], size: [0.682, 0.300]}
obstacles:
  - {shape: {box: [1.961, 0.100, 0.300]}, pose: [1.650, 0.401]}
  - {shape: {box: [1.961, 0.100, 0.300]}, pose: [1.650, -0.401]}
  - {shape: {box: [0.100, 0.702, 0.300]}, pose: [2.580, -0.000]}
  - {shape: {box: [0.100, 0.418, 0.300]}, pose: [0.719, 0.560]}
  - {shape: {box: [0.100, 0.418, 0.300]}, pose: [0.719, -0.560]}
  - {shape: {box: [1.538, 0.100, 0.300]}, pose: [-0.000, 0.719]}
  - {shape: {box: [0.100, 1.538, 0.300]}, pose: [-0.719, -0.000]}
  - {shape: {box: [0.418, 0.100, 0.300]}, pose: [0.560, -0.719]}
  - {shape: {box: [0.418, 0.100, 0.300]}, pose: [-0.560, -0.719]}
  - {shape: {box: [0.100, 1.674, 0.300]}, pose: [0.401, -1.506]}
  - {shape: {box: [0.100, 1.674, 0.300]}, pose: [-0.401, -1.506]}
  - {shape: {box: [0.902, 0.100, 0.300]}, pose: [-0.000, -2.393]}
