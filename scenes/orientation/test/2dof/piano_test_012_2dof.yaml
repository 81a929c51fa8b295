# piano_test_012: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000014: agent_radius=0.150 kind=room bar=1.162x0.125 aspect=9.296 corridor=0.583 room=1.456
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.731 m past it), where a bar at its start yaw (along x, 1.162 m long) overlaps the walls of the 0.583 m leg: no placement unturned is in the goal
name: piano_test_012_2dof
bounds: [-0.878, -2.969, 2.947, 0.878]
robot: robots/disc_agent_r150.urdf
agent_start: [2.567, -0.000]
object: {name: bar, shape: {box: [1.162, 0.125, 0.100]}, start: [1.666, 0.209], mass: 0.3}
goal: {center: [-0.000, -1.609], size: [0.563, 0.300]}
obstacles:
  - {shape: {box: [2.169, 0.100, 0.300]}, pose: [1.813, 0.341]}
  - {shape: {box: [2.169, 0.100, 0.300]}, pose: [1.813, -0.341]}
  - {shape: {box: [0.100, 0.583, 0.300]}, pose: [2.847, -0.000]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [0.778, 0.560]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [0.778, -0.560]}
  - {shape: {box: [1.656, 0.100, 0.300]}, pose: [-0.000, 0.778]}
  - {shape: {box: [0.100, 1.656, 0.300]}, pose: [-0.778, -0.000]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [0.560, -0.778]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [-0.560, -0.778]}
  - {shape: {box: [0.100, 2.091, 0.300]}, pose: [0.341, -1.773]}
  - {shape: {box: [0.100, 2.091, 0.300]}, pose: [-0.341, -1.773]}
  - {shape: {box: [0.783, 0.100, 0.300]}, pose: [-0.000, -2.869]}
