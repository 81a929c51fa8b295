# piano_test2_061: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000068: agent_radius=0.180 kind=room bar=0.957x0.157 aspect=6.096 corridor=0.612 room=1.354
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.629 m past it), where a bar at its start yaw (along x, 0.957 m long) overlaps the walls of the 0.612 m leg: no placement unturned is in the goal
name: piano_test2_061_2dof
bounds: [-3.121, -2.607, 0.827, 0.827]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.711, -0.000]
object: {name: bar, shape: {box: [0.957, 0.157, 0.100]}, start: [-1.883, 0.208], mass: 0.3}
goal: {center: [0.000, -1.456], size: [0.592, 0.300]}
obstacles:
  - {shape: {box: [2.394, 0.100, 0.300]}, pose: [-1.874, 0.356]}
  - {shape: {box: [2.394, 0.100, 0.300]}, pose: [-1.874, -0.356]}
  - {shape: {box: [0.100, 0.612, 0.300]}, pose: [-3.021, -0.000]}
  - {shape: {box: [0.100, 0.471, 0.300]}, pose: [-0.727, 0.542]}
  - {shape: {box: [0.100, 0.471, 0.300]}, pose: [-0.727, -0.542]}
  - {shape: {box: [1.554, 0.100, 0.300]}, pose: [0.000, 0.727]}
  - {shape: {box: [0.100, 1.554, 0.300]}, pose: [0.727, -0.000]}
  - {shape: {box: [0.471, 0.100, 0.300]}, pose: [-0.542, -0.727]}
  - {shape: {box: [0.471, 0.100, 0.300]}, pose: [0.542, -0.727]}
  - {shape: {box: [0.100, 1.780, 0.300]}, pose: [-0.356, -1.567]}
  - {shape: {box: [0.100, 1.780, 0.300]}, pose: [0.356, -1.567]}
  - {shape: {box: [0.812, 0.100, 0.300]}, pose: [0.000, -2.507]}
