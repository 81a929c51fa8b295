# piano_test3_018: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000020: agent_radius=0.250 kind=room bar=0.933x0.095 aspect=9.821 corridor=0.743 room=1.276
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.617 m past it), where a bar at its start yaw (along x, 0.933 m long) overlaps the walls of the 0.743 m leg: no placement unturned is in the goal
name: piano_test3_018_2dof
bounds: [-0.788, -2.409, 2.793, 0.788]
robot: robots/disc_agent_r250.urdf
agent_start: [2.313, -0.000]
object: {name: bar, shape: {box: [0.933, 0.095, 0.100]}, start: [1.426, -0.304], mass: 0.3}
goal: {center: [-0.000, -1.405], size: [0.723, 0.300]}
obstacles:
  - {shape: {box: [2.105, 0.100, 0.300]}, pose: [1.691, 0.422]}
  - {shape: {box: [2.105, 0.100, 0.300]}, pose: [1.691, -0.422]}
  - {shape: {box: [0.100, 0.743, 0.300]}, pose: [2.693, -0.000]}
  - {shape: {box: [0.100, 0.367, 0.300]}, pose: [0.688, 0.555]}
  - {shape: {box: [0.100, 0.367, 0.300]}, pose: [0.688, -0.555]}
  - {shape: {box: [1.476, 0.100, 0.300]}, pose: [-0.000, 0.688]}
  - {shape: {box: [0.100, 1.476, 0.300]}, pose: [-0.688, -0.000]}
  - {shape: {box: [0.367, 0.100, 0.300]}, pose: [0.555, -0.688]}
  - {shape: {box: [0.367, 0.100, 0.300]}, pose: [-0.555, -0.688]}
  - {shape: {box: [0.100, 1.621, 0.300]}, pose: [0.422, -1.449]}
  - {shape: {box: [0.100, 1.621, 0.300]}, pose: [-0.422, -1.449]}
  - {shape: {box: [0.943, 0.100, 0.300]}, pose: [-0.000, -2.309]}
