# piano_test3_004: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000005: agent_radius=0.250 kind=room bar=0.917x0.110 aspect=8.336 corridor=0.697 room=1.294
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.609 m past it), where a bar at its start yaw (along x, 0.917 m long) overlaps the walls of the 0.697 m leg: no placement unturned is in the goal
name: piano_test3_004_2dof
bounds: [-0.797, -0.797, 2.862, 2.362]
robot: robots/disc_agent_r250.urdf
agent_start: [2.382, 0.000]
object: {name: bar, shape: {box: [0.917, 0.110, 0.100]}, start: [1.503, 0.273], mass: 0.3}
goal: {center: [-0.000, 1.406], size: [0.677, 0.300]}
obstacles:
  - {shape: {box: [2.165, 0.100, 0.300]}, pose: [1.729, -0.398]}
  - {shape: {box: [2.165, 0.100, 0.300]}, pose: [1.729, 0.398]}
  - {shape: {box: [0.100, 0.697, 0.300]}, pose: [2.762, 0.000]}
  - {shape: {box: [0.100, 0.399, 0.300]}, pose: [0.697, -0.548]}
  - {shape: {box: [0.100, 0.399, 0.300]}, pose: [0.697, 0.548]}
  - {shape: {box: [1.494, 0.100, 0.300]}, pose: [-0.000, -0.697]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [-0.697, 0.000]}
  - {shape: {box: [0.399, 0.100, 0.300]}, pose: [0.548, 0.697]}
  - {shape: {box: [0.399, 0.100, 0.300]}, pose: [-0.548, 0.697]}
  - {shape: {box: [0.100, 1.565, 0.300]}, pose: [0.398, 1.430]}
  - {shape: {box: [0.100, 1.565, 0.300]}, pose: [-0.398, 1.430]}
  - {shape: {box: [0.897, 0.100, 0.300]}, pose: [-0.000, 2.262]}
