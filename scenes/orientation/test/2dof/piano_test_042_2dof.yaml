# piano_test_042: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000048: agent_radius=0.180 kind=room bar=1.139x0.153 aspect=7.444 corridor=0.658 room=1.584
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.720 m past it), where a bar at its start yaw (along x, 1.139 m long) overlaps the walls of the 0.658 m leg: no placement unturned is in the goal
name: piano_test_042_2dof
bounds: [-3.255, -3.053, 0.942, 0.942]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.845, -0.000]
object: {name: bar, shape: {box: [1.139, 0.153, 0.100]}, start: [-1.926, 0.233], mass: 0.3}
goal: {center: [0.000, -1.662], size: [0.638, 0.300]}
obstacles:
  - {shape: {box: [2.413, 0.100, 0.300]}, pose: [-1.999, 0.379]}
  - {shape: {box: [2.413, 0.100, 0.300]}, pose: [-1.999, -0.379]}
  - {shape: {box: [0.100, 0.658, 0.300]}, pose: [-3.155, -0.000]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [-0.842, 0.611]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [-0.842, -0.611]}
  - {shape: {box: [1.784, 0.100, 0.300]}, pose: [0.000, 0.842]}
  - {shape: {box: [0.100, 1.784, 0.300]}, pose: [0.842, -0.000]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [-0.611, -0.842]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [0.611, -0.842]}
  - {shape: {box: [0.100, 2.111, 0.300]}, pose: [-0.379, -1.848]}
  - {shape: {box: [0.100, 2.111, 0.300]}, pose: [0.379, -1.848]}
  - {shape: {box: [0.858, 0.100, 0.300]}, pose: [0.000, -2.953]}
