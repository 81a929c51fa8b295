# piano_test2_023: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000027: agent_radius=0.140 kind=room bar=0.837x0.096 aspect=8.719 corridor=0.481 room=1.220
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.569 m past it), where a bar at its start yaw (along x, 0.837 m long) overlaps the walls of the 0.481 m leg: no placement unturned is in the goal
name: piano_test2_023_2dof
bounds: [-2.785, -2.342, 0.760, 0.760]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.415, -0.000]
object: {name: bar, shape: {box: [0.837, 0.096, 0.100]}, start: [-1.686, 0.173], mass: 0.3}
goal: {center: [0.000, -1.329], size: [0.461, 0.300]}
obstacles:
  - {shape: {box: [2.125, 0.100, 0.300]}, pose: [-1.672, 0.291]}
  - {shape: {box: [2.125, 0.100, 0.300]}, pose: [-1.672, -0.291]}
  - {shape: {box: [0.100, 0.481, 0.300]}, pose: [-2.685, -0.000]}
  - {shape: {box: [0.100, 0.470, 0.300]}, pose: [-0.660, 0.475]}
  - {shape: {box: [0.100, 0.470, 0.300]}, pose: [-0.660, -0.475]}
  - {shape: {box: [1.420, 0.100, 0.300]}, pose: [0.000, 0.660]}
  - {shape: {box: [0.100, 1.420, 0.300]}, pose: [0.660, -0.000]}
  - {shape: {box: [0.470, 0.100, 0.300]}, pose: [-0.475, -0.660]}
  - {shape: {box: [0.470, 0.100, 0.300]}, pose: [0.475, -0.660]}
  - {shape: {box: [0.100, 1.582, 0.300]}, pose: [-0.291, -1.401]}
  - {shape: {box: [0.100, 1.582, 0.300]}, pose: [0.291, -1.401]}
  - {shape: {box: [0.681, 0.100, 0.300]}, pose: [0.000, -2.242]}
