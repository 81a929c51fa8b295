# piano_test_022: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000025: agent_radius=0.210 kind=room bar=0.946x0.102 aspect=9.275 corridor=0.673 room=1.338
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.623 m past it), where a bar at its start yaw (along x, 0.946 m long) overlaps the walls of the 0.673 m leg: no placement unturned is in the goal
name: piano_test_022_2dof
bounds: [-0.819, -2.580, 3.164, 0.819]
robot: robots/disc_agent_r210.urdf
agent_start: [2.724, -0.000]
object: {name: bar, shape: {box: [0.946, 0.102, 0.100]}, start: [1.871, 0.266], mass: 0.3}
goal: {center: [-0.000, -1.442], size: [0.653, 0.300]}
obstacles:
  - {shape: {box: [2.445, 0.100, 0.300]}, pose: [1.892, 0.387]}
  - {shape: {box: [2.445, 0.100, 0.300]}, pose: [1.892, -0.387]}
  - {shape: {box: [0.100, 0.673, 0.300]}, pose: [3.064, -0.000]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [0.719, 0.553]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [0.719, -0.553]}
  - {shape: {box: [1.538, 0.100, 0.300]}, pose: [-0.000, 0.719]}
  - {shape: {box: [0.100, 1.538, 0.300]}, pose: [-0.719, -0.000]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [0.553, -0.719]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [-0.553, -0.719]}
  - {shape: {box: [0.100, 1.761, 0.300]}, pose: [0.387, -1.549]}
  - {shape: {box: [0.100, 1.761, 0.300]}, pose: [-0.387, -1.549]}
  - {shape: {box: [0.873, 0.100, 0.300]}, pose: [-0.000, -2.480]}
