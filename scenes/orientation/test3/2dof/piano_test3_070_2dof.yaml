# piano_test3_070: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000077: agent_radius=0.140 kind=bend bar=0.862x0.121 aspect=7.124 corridor=0.531 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.581 m past it), where a bar at its start yaw (along x, 0.862 m long) overlaps the walls of the 0.531 m leg: no placement unturned is in the goal
name: piano_test3_070_2dof
bounds: [-2.155, -2.182, 0.416, 0.416]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.785, -0.000]
object: {name: bar, shape: {box: [0.862, 0.121, 0.100]}, start: [-1.044, -0.185], mass: 0.3}
goal: {center: [0.000, -0.996], size: [0.511, 0.300]}
obstacles:
  - {shape: {box: [1.839, 0.100, 0.300]}, pose: [-1.185, 0.316]}
  - {shape: {box: [1.839, 0.100, 0.300]}, pose: [-1.185, -0.316]}
  - {shape: {box: [0.100, 0.531, 0.300]}, pose: [-2.055, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.316, 0.316]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.316, -0.316]}
  - {shape: {box: [0.731, 0.100, 0.300]}, pose: [0.000, 0.316]}
  - {shape: {box: [0.100, 0.731, 0.300]}, pose: [0.316, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.316, -0.316]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.316, -0.316]}
  - {shape: {box: [0.100, 1.766, 0.300]}, pose: [-0.316, -1.148]}
  - {shape: {box: [0.100, 1.766, 0.300]}, pose: [0.316, -1.148]}
  - {shape: {box: [0.731, 0.100, 0.300]}, pose: [0.000, -2.082]}
