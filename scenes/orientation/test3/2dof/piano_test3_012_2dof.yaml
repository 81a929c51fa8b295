# piano_test3_012: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000013: agent_radius=0.100 kind=room bar=0.663x0.069 aspect=9.609 corridor=0.371 room=0.954
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.482 m past it), where a bar at its start yaw (along x, 0.663 m long) overlaps the walls of the 0.371 m leg: no placement unturned is in the goal
name: piano_test3_012_2dof
bounds: [-0.627, -2.208, 2.284, 0.627]
robot: robots/disc_agent_r100.urdf
agent_start: [1.954, -0.000]
object: {name: bar, shape: {box: [0.663, 0.069, 0.100]}, start: [1.353, 0.131], mass: 0.3}
goal: {center: [-0.000, -1.109], size: [0.351, 0.300]}
obstacles:
  - {shape: {box: [1.757, 0.100, 0.300]}, pose: [1.356, 0.236]}
  - {shape: {box: [1.757, 0.100, 0.300]}, pose: [1.356, -0.236]}
  - {shape: {box: [0.100, 0.371, 0.300]}, pose: [2.184, -0.000]}
  - {shape: {box: [0.100, 0.391, 0.300]}, pose: [0.527, 0.381]}
  - {shape: {box: [0.100, 0.391, 0.300]}, pose: [0.527, -0.381]}
  - {shape: {box: [1.154, 0.100, 0.300]}, pose: [-0.000, 0.527]}
  - {shape: {box: [0.100, 1.154, 0.300]}, pose: [-0.527, -0.000]}
  - {shape: {box: [0.391, 0.100, 0.300]}, pose: [0.381, -0.527]}
  - {shape: {box: [0.391, 0.100, 0.300]}, pose: [-0.381, -0.527]}
  - {shape: {box: [0.100, 1.581, 0.300]}, pose: [0.236, -1.267]}
  - {shape: {box: [0.100, 1.581, 0.300]}, pose: [-0.236, -1.267]}
  - {shape: {box: [0.571, 0.100, 0.300]}, pose: [-0.000, -2.108]}
