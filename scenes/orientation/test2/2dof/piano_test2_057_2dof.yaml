# piano_test2_057: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000063: agent_radius=0.190 kind=room bar=0.797x0.105 aspect=7.590 corridor=0.596 room=1.274
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.549 m past it), where a bar at its start yaw (along x, 0.797 m long) overlaps the walls of the 0.596 m leg: no placement unturned is in the goal
name: piano_test2_057_2dof
bounds: [-0.787, -0.787, 2.613, 2.392]
robot: robots/disc_agent_r190.urdf
agent_start: [2.193, 0.000]
object: {name: bar, shape: {box: [0.797, 0.105, 0.100]}, start: [1.435, 0.226], mass: 0.3}
goal: {center: [-0.000, 1.336], size: [0.576, 0.300]}
obstacles:
  - {shape: {box: [1.926, 0.100, 0.300]}, pose: [1.600, -0.348]}
  - {shape: {box: [1.926, 0.100, 0.300]}, pose: [1.600, 0.348]}
  - {shape: {box: [0.100, 0.596, 0.300]}, pose: [2.513, 0.000]}
  - {shape: {box: [0.100, 0.439, 0.300]}, pose: [0.687, -0.518]}
  - {shape: {box: [0.100, 0.439, 0.300]}, pose: [0.687, 0.518]}
  - {shape: {box: [1.474, 0.100, 0.300]}, pose: [-0.000, -0.687]}
  - {shape: {box: [0.100, 1.474, 0.300]}, pose: [-0.687, 0.000]}
  - {shape: {box: [0.439, 0.100, 0.300]}, pose: [0.518, 0.687]}
  - {shape: {box: [0.439, 0.100, 0.300]}, pose: [-0.518, 0.687]}
  - {shape: {box: [0.100, 1.605, 0.300]}, pose: [0.348, 1.440]}
  - {shape: {box: [0.100, 1.605, 0.300]}, pose: [-0.348, 1.440]}
  - {shape: {box: [0.796, 0.100, 0.300]}, pose: [-0.000, 2.292]}
