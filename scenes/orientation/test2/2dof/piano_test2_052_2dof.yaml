# piano_test2_052: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000058: agent_radius=0.190 kind=room bar=0.714x0.098 aspect=7.286 corridor=0.590 room=1.184
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.507 m past it), where a bar at its start yaw (along x, 0.714 m long) overlaps the walls of the 0.590 m leg: no placement unturned is in the goal
name: piano_test2_052_2dof
bounds: [-0.742, -0.742, 2.781, 2.409]
robot: robots/disc_agent_r190.urdf
agent_start: [2.361, 0.000]
object: {name: bar, shape: {box: [0.714, 0.098, 0.100]}, start: [1.644, 0.226], mass: 0.3}
goal: {center: [-0.000, 1.249], size: [0.570, 0.300]}
obstacles:
  - {shape: {box: [2.139, 0.100, 0.300]}, pose: [1.662, -0.345]}
  - {shape: {box: [2.139, 0.100, 0.300]}, pose: [1.662, 0.345]}
  - {shape: {box: [0.100, 0.590, 0.300]}, pose: [2.681, 0.000]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [0.642, -0.493]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [0.642, 0.493]}
  - {shape: {box: [1.384, 0.100, 0.300]}, pose: [-0.000, -0.642]}
  - {shape: {box: [0.100, 1.384, 0.300]}, pose: [-0.642, 0.000]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [0.493, 0.642]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [-0.493, 0.642]}
  - {shape: {box: [0.100, 1.667, 0.300]}, pose: [0.345, 1.426]}
  - {shape: {box: [0.100, 1.667, 0.300]}, pose: [-0.345, 1.426]}
  - {shape: {box: [0.790, 0.100, 0.300]}, pose: [-0.000, 2.309]}
