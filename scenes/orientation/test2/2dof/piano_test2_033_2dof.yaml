# piano_test2_033: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000037: agent_radius=0.130 kind=bend bar=0.899x0.095 aspect=9.463 corridor=0.491 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.599 m past it), where a bar at its start yaw (along x, 0.899 m long) overlaps the walls of the 0.491 m leg: no placement unturned is in the goal
name: piano_test2_033_2dof
bounds: [-2.436, -0.396, 0.396, 1.980]
robot: robots/disc_agent_r130.urdf
agent_start: [-2.077, 0.000]
object: {name: bar, shape: {box: [0.899, 0.095, 0.100]}, start: [-1.327, -0.178], mass: 0.3}
goal: {center: [0.000, 0.995], size: [0.471, 0.300]}
obstacles:
  - {shape: {box: [2.141, 0.100, 0.300]}, pose: [-1.316, -0.296]}
  - {shape: {box: [2.141, 0.100, 0.300]}, pose: [-1.316, 0.296]}
  - {shape: {box: [0.100, 0.491, 0.300]}, pose: [-2.337, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.296, -0.296]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.296, 0.296]}
  - {shape: {box: [0.691, 0.100, 0.300]}, pose: [0.000, -0.296]}
  - {shape: {box: [0.100, 0.691, 0.300]}, pose: [0.296, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.296, 0.296]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.296, 0.296]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [-0.296, 1.038]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [0.296, 1.038]}
  - {shape: {box: [0.691, 0.100, 0.300]}, pose: [0.000, 1.880]}
