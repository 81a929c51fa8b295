# piano_test3_048: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000053: agent_radius=0.150 kind=bend bar=0.797x0.141 aspect=5.652 corridor=0.581 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.548 m past it), where a bar at its start yaw (along x, 0.797 m long) overlaps the walls of the 0.581 m leg: no placement unturned is in the goal
name: piano_test3_048_2dof
bounds: [-2.086, -0.440, 0.440, 2.086]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.707, 0.000]
object: {name: bar, shape: {box: [0.797, 0.141, 0.100]}, start: [-0.988, 0.200], mass: 0.3}
goal: {center: [0.000, 0.989], size: [0.561, 0.300]}
obstacles:
  - {shape: {box: [1.746, 0.100, 0.300]}, pose: [-1.164, -0.340]}
  - {shape: {box: [1.746, 0.100, 0.300]}, pose: [-1.164, 0.340]}
  - {shape: {box: [0.100, 0.581, 0.300]}, pose: [-1.987, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.340, -0.340]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.340, 0.340]}
  - {shape: {box: [0.781, 0.100, 0.300]}, pose: [0.000, -0.340]}
  - {shape: {box: [0.100, 0.781, 0.300]}, pose: [0.340, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.340, 0.340]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.340, 0.340]}
  - {shape: {box: [0.100, 1.646, 0.300]}, pose: [-0.340, 1.114]}
  - {shape: {box: [0.100, 1.646, 0.300]}, pose: [0.340, 1.114]}
  - {shape: {box: [0.781, 0.100, 0.300]}, pose: [0.000, 1.987]}
