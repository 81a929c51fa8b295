# piano_test2_067: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000075: agent_radius=0.200 kind=room bar=0.906x0.100 aspect=9.060 corridor=0.612 room=1.276
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.603 m past it), where a bar at its start yaw (along x, 0.906 m long) overlaps the walls of the 0.612 m leg: no placement unturned is in the goal
name: piano_test2_067_2dof
bounds: [-2.778, -0.788, 0.788, 2.467]
robot: robots/disc_agent_r200.urdf
agent_start: [-2.348, 0.000]
object: {name: bar, shape: {box: [0.906, 0.100, 0.100]}, start: [-1.525, 0.236], mass: 0.3}
goal: {center: [0.000, 1.391], size: [0.592, 0.300]}
obstacles:
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [-1.683, -0.356]}
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [-1.683, 0.356]}
  - {shape: {box: [0.100, 0.612, 0.300]}, pose: [-2.678, 0.000]}
  - {shape: {box: [0.100, 0.432, 0.300]}, pose: [-0.688, -0.522]}
  - {shape: {box: [0.100, 0.432, 0.300]}, pose: [-0.688, 0.522]}
  - {shape: {box: [1.476, 0.100, 0.300]}, pose: [0.000, -0.688]}
  - {shape: {box: [0.100, 1.476, 0.300]}, pose: [0.688, 0.000]}
  - {shape: {box: [0.432, 0.100, 0.300]}, pose: [-0.522, 0.688]}
  - {shape: {box: [0.432, 0.100, 0.300]}, pose: [0.522, 0.688]}
  - {shape: {box: [0.100, 1.679, 0.300]}, pose: [-0.356, 1.478]}
  - {shape: {box: [0.100, 1.679, 0.300]}, pose: [0.356, 1.478]}
  - {shape: {box: [0.812, 0.100, 0.300]}, pose: [0.000, 2.367]}
