# piano_test2_065: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000073: agent_radius=0.110 kind=room bar=0.840x0.099 aspect=8.485 corridor=0.440 room=1.068
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.570 m past it), where a bar at its start yaw (along x, 0.840 m long) overlaps the walls of the 0.440 m leg: no placement unturned is in the goal
name: piano_test2_065_2dof
bounds: [-0.684, -0.684, 2.272, 2.212]
robot: robots/disc_agent_r110.urdf
agent_start: [1.932, 0.000]
object: {name: bar, shape: {box: [0.840, 0.099, 0.100]}, start: [1.232, 0.151], mass: 0.3}
goal: {center: [-0.000, 1.254], size: [0.420, 0.300]}
obstacles:
  - {shape: {box: [1.688, 0.100, 0.300]}, pose: [1.378, -0.270]}
  - {shape: {box: [1.688, 0.100, 0.300]}, pose: [1.378, 0.270]}
  - {shape: {box: [0.100, 0.440, 0.300]}, pose: [2.172, 0.000]}
  - {shape: {box: [0.100, 0.414, 0.300]}, pose: [0.584, -0.427]}
  - {shape: {box: [0.100, 0.414, 0.300]}, pose: [0.584, 0.427]}
  - {shape: {box: [1.268, 0.100, 0.300]}, pose: [-0.000, -0.584]}
  - {shape: {box: [0.100, 1.268, 0.300]}, pose: [-0.584, 0.000]}
  - {shape: {box: [0.414, 0.100, 0.300]}, pose: [0.427, 0.584]}
  - {shape: {box: [0.414, 0.100, 0.300]}, pose: [-0.427, 0.584]}
  - {shape: {box: [0.100, 1.528, 0.300]}, pose: [0.270, 1.298]}
  - {shape: {box: [0.100, 1.528, 0.300]}, pose: [-0.270, 1.298]}
  - {shape: {box: [0.640, 0.100, 0.300]}, pose: [-0.000, 2.112]}
