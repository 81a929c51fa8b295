# piano_test3_010: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000011: agent_radius=0.180 kind=room bar=1.084x0.222 aspect=4.883 corridor=0.717 room=1.634
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.692 m past it), where a bar at its start yaw (along x, 1.084 m long) overlaps the walls of the 0.717 m leg: no placement unturned is in the goal
name: piano_test3_010_2dof
bounds: [-0.967, -0.967, 3.238, 2.967]
robot: robots/disc_agent_r180.urdf
agent_start: [2.828, 0.000]
object: {name: bar, shape: {box: [1.084, 0.222, 0.100]}, start: [1.936, -0.228], mass: 0.3}
goal: {center: [-0.000, 1.659], size: [0.697, 0.300]}
obstacles:
  - {shape: {box: [2.371, 0.100, 0.300]}, pose: [2.003, -0.409]}
  - {shape: {box: [2.371, 0.100, 0.300]}, pose: [2.003, 0.409]}
  - {shape: {box: [0.100, 0.717, 0.300]}, pose: [3.138, 0.000]}
  - {shape: {box: [0.100, 0.559, 0.300]}, pose: [0.867, -0.638]}
  - {shape: {box: [0.100, 0.559, 0.300]}, pose: [0.867, 0.638]}
  - {shape: {box: [1.834, 0.100, 0.300]}, pose: [-0.000, -0.867]}
  - {shape: {box: [0.100, 1.834, 0.300]}, pose: [-0.867, 0.000]}
  - {shape: {box: [0.559, 0.100, 0.300]}, pose: [0.638, 0.867]}
  - {shape: {box: [0.559, 0.100, 0.300]}, pose: [-0.638, 0.867]}
  - {shape: {box: [0.100, 2.000, 0.300]}, pose: [0.409, 1.817]}
  - {shape: {box: [0.100, 2.000, 0.300]}, pose: [-0.409, 1.817]}
  - {shape: {box: [0.917, 0.100, 0.300]}, pose: [-0.000, 2.867]}
