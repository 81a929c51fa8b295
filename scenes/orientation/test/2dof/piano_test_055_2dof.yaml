# piano_test_055: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000062: agent_radius=0.250 kind=room bar=1.154x0.189 aspect=6.106 corridor=0.805 room=1.622
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.727 m past it), where a bar at its start yaw (along x, 1.154 m long) overlaps the walls of the 0.805 m leg: no placement unturned is in the goal
name: piano_test_055_2dof
bounds: [-0.961, -0.961, 3.598, 3.024]
robot: robots/disc_agent_r250.urdf
agent_start: [3.118, 0.000]
object: {name: bar, shape: {box: [1.154, 0.189, 0.100]}, start: [2.121, 0.288], mass: 0.3}
goal: {center: [-0.000, 1.688], size: [0.785, 0.300]}
obstacles:
  - {shape: {box: [2.737, 0.100, 0.300]}, pose: [2.180, -0.453]}
  - {shape: {box: [2.737, 0.100, 0.300]}, pose: [2.180, 0.453]}
  - {shape: {box: [0.100, 0.805, 0.300]}, pose: [3.498, 0.000]}
  - {shape: {box: [0.100, 0.508, 0.300]}, pose: [0.861, -0.657]}
  - {shape: {box: [0.100, 0.508, 0.300]}, pose: [0.861, 0.657]}
  - {shape: {box: [1.822, 0.100, 0.300]}, pose: [-0.000, -0.861]}
  - {shape: {box: [0.100, 1.822, 0.300]}, pose: [-0.861, 0.000]}
  - {shape: {box: [0.508, 0.100, 0.300]}, pose: [0.657, 0.861]}
  - {shape: {box: [0.508, 0.100, 0.300]}, pose: [-0.657, 0.861]}
  - {shape: {box: [0.100, 2.063, 0.300]}, pose: [0.453, 1.843]}
  - {shape: {box: [0.100, 2.063, 0.300]}, pose: [-0.453, 1.843]}
  - {shape: {box: [1.005, 0.100, 0.300]}, pose: [-0.000, 2.924]}
