# piano_test3_034: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000037: agent_radius=0.190 kind=room bar=1.080x0.198 aspect=5.455 corridor=0.670 room=1.472
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.690 m past it), where a bar at its start yaw (along x, 1.080 m long) overlaps the walls of the 0.670 m leg: no placement unturned is in the goal
name: piano_test3_034_2dof
bounds: [-0.886, -2.742, 3.322, 0.886]
robot: robots/disc_agent_r190.urdf
agent_start: [2.902, -0.000]
object: {name: bar, shape: {box: [1.080, 0.198, 0.100]}, start: [2.002, -0.216], mass: 0.3}
goal: {center: [-0.000, -1.576], size: [0.650, 0.300]}
obstacles:
  - {shape: {box: [2.536, 0.100, 0.300]}, pose: [2.004, 0.385]}
  - {shape: {box: [2.536, 0.100, 0.300]}, pose: [2.004, -0.385]}
  - {shape: {box: [0.100, 0.670, 0.300]}, pose: [3.222, -0.000]}
  - {shape: {box: [0.100, 0.501, 0.300]}, pose: [0.786, 0.586]}
  - {shape: {box: [0.100, 0.501, 0.300]}, pose: [0.786, -0.586]}
  - {shape: {box: [1.672, 0.100, 0.300]}, pose: [-0.000, 0.786]}
  - {shape: {box: [0.100, 1.672, 0.300]}, pose: [-0.786, -0.000]}
  - {shape: {box: [0.501, 0.100, 0.300]}, pose: [0.586, -0.786]}
  - {shape: {box: [0.501, 0.100, 0.300]}, pose: [-0.586, -0.786]}
  - {shape: {box: [0.100, 1.856, 0.300]}, pose: [0.385, -1.664]}
  - {shape: {box: [0.100, 1.856, 0.300]}, pose: [-0.385, -1.664]}
  - {shape: {box: [0.870, 0.100, 0.300]}, pose: [-0.000, -2.642]}
