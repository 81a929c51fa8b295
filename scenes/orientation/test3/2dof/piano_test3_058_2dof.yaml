# piano_test3_058: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000064: agent_radius=0.150 kind=room bar=0.986x0.167 aspect=5.904 corridor=0.593 room=1.468
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.643 m past it), where a bar at its start yaw (along x, 0.986 m long) overlaps the walls of the 0.593 m leg: no placement unturned is in the goal
name: piano_test3_058_2dof
bounds: [-2.694, -2.838, 0.884, 0.884]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.314, -0.000]
object: {name: bar, shape: {box: [0.986, 0.167, 0.100]}, start: [-1.501, -0.193], mass: 0.3}
goal: {center: [0.000, -1.527], size: [0.573, 0.300]}
obstacles:
  - {shape: {box: [1.910, 0.100, 0.300]}, pose: [-1.689, 0.347]}
  - {shape: {box: [1.910, 0.100, 0.300]}, pose: [-1.689, -0.347]}
  - {shape: {box: [0.100, 0.593, 0.300]}, pose: [-2.594, -0.000]}
  - {shape: {box: [0.100, 0.538, 0.300]}, pose: [-0.784, 0.565]}
  - {shape: {box: [0.100, 0.538, 0.300]}, pose: [-0.784, -0.565]}
  - {shape: {box: [1.668, 0.100, 0.300]}, pose: [0.000, 0.784]}
  - {shape: {box: [0.100, 1.668, 0.300]}, pose: [0.784, -0.000]}
  - {shape: {box: [0.538, 0.100, 0.300]}, pose: [-0.565, -0.784]}
  - {shape: {box: [0.538, 0.100, 0.300]}, pose: [0.565, -0.784]}
  - {shape: {box: [0.100, 1.954, 0.300]}, pose: [-0.347, -1.711]}
  - {shape: {box: [0.100, 1.954, 0.300]}, pose: [0.347, -1.711]}
  - {shape: {box: [0.793, 0.100, 0.300]}, pose: [0.000, -2.738]}
