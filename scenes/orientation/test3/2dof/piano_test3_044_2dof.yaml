# piano_test3_044: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000048: agent_radius=0.230 kind=bend bar=1.044x0.179 aspect=5.832 corridor=0.753 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.673 m past it), where a bar at its start yaw (along x, 1.044 m long) overlaps the walls of the 0.753 m leg: no placement unturned is in the goal
name: piano_test3_044_2dof
bounds: [-2.581, -0.527, 0.527, 2.206]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.121, 0.000]
object: {name: bar, shape: {box: [1.044, 0.179, 0.100]}, start: [-1.199, 0.267], mass: 0.3}
goal: {center: [0.000, 1.199], size: [0.733, 0.300]}
obstacles:
  - {shape: {box: [2.154, 0.100, 0.300]}, pose: [-1.454, -0.427]}
  - {shape: {box: [2.154, 0.100, 0.300]}, pose: [-1.454, 0.427]}
  - {shape: {box: [0.100, 0.753, 0.300]}, pose: [-2.481, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.427, -0.427]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.427, 0.427]}
  - {shape: {box: [0.953, 0.100, 0.300]}, pose: [0.000, -0.427]}
  - {shape: {box: [0.100, 0.953, 0.300]}, pose: [0.427, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.427, 0.427]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.427, 0.427]}
  - {shape: {box: [0.100, 1.679, 0.300]}, pose: [-0.427, 1.216]}
  - {shape: {box: [0.100, 1.679, 0.300]}, pose: [0.427, 1.216]}
  - {shape: {box: [0.953, 0.100, 0.300]}, pose: [0.000, 2.106]}
