# piano_test2_063: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000071: agent_radius=0.240 kind=room bar=0.765x0.082 aspect=9.329 corridor=0.654 room=1.214
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.533 m past it), where a bar at its start yaw (along x, 0.765 m long) overlaps the walls of the 0.654 m leg: no placement unturned is in the goal
name: piano_test2_063_2dof
bounds: [-2.823, -2.268, 0.757, 0.757]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.353, -0.000]
object: {name: bar, shape: {box: [0.765, 0.082, 0.100]}, start: [-1.561, 0.266], mass: 0.3}
goal: {center: [0.000, -1.290], size: [0.634, 0.300]}
obstacles:
  - {shape: {box: [2.166, 0.100, 0.300]}, pose: [-1.690, 0.377]}
  - {shape: {box: [2.166, 0.100, 0.300]}, pose: [-1.690, -0.377]}
  - {shape: {box: [0.100, 0.654, 0.300]}, pose: [-2.723, -0.000]}
  - {shape: {box: [0.100, 0.380, 0.300]}, pose: [-0.657, 0.517]}
  - {shape: {box: [0.100, 0.380, 0.300]}, pose: [-0.657, -0.517]}
  - {shape: {box: [1.414, 0.100, 0.300]}, pose: [0.000, 0.657]}
  - {shape: {box: [0.100, 1.414, 0.300]}, pose: [0.657, -0.000]}
  - {shape: {box: [0.380, 0.100, 0.300]}, pose: [-0.517, -0.657]}
  - {shape: {box: [0.380, 0.100, 0.300]}, pose: [0.517, -0.657]}
  - {shape: {box: [0.100, 1.511, 0.300]}, pose: [-0.377, -1.362]}
  - {shape: {box: [0.100, 1.511, 0.300]}, pose: [0.377, -1.362]}
  - {shape: {box: [0.854, 0.100, 0.300]}, pose: [0.000, -2.168]}
