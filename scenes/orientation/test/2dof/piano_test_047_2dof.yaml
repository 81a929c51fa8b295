# piano_test_047: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000053: agent_radius=0.250 kind=room bar=1.139x0.126 aspect=9.040 corridor=0.708 room=1.496
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.720 m past it), where a bar at its start yaw (along x, 1.139 m long) overlaps the walls of the 0.708 m leg: no placement unturned is in the goal
name: piano_test_047_2dof
bounds: [-3.471, -0.898, 0.898, 2.853]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.991, 0.000]
object: {name: bar, shape: {box: [1.139, 0.126, 0.100]}, start: [-2.001, 0.271], mass: 0.3}
goal: {center: [0.000, 1.618], size: [0.688, 0.300]}
obstacles:
  - {shape: {box: [2.673, 0.100, 0.300]}, pose: [-2.085, -0.404]}
  - {shape: {box: [2.673, 0.100, 0.300]}, pose: [-2.085, 0.404]}
  - {shape: {box: [0.100, 0.708, 0.300]}, pose: [-3.371, 0.000]}
  - {shape: {box: [0.100, 0.494, 0.300]}, pose: [-0.798, -0.601]}
  - {shape: {box: [0.100, 0.494, 0.300]}, pose: [-0.798, 0.601]}
  - {shape: {box: [1.696, 0.100, 0.300]}, pose: [0.000, -0.798]}
  - {shape: {box: [0.100, 1.696, 0.300]}, pose: [0.798, 0.000]}
  - {shape: {box: [0.494, 0.100, 0.300]}, pose: [-0.601, 0.798]}
  - {shape: {box: [0.494, 0.100, 0.300]}, pose: [0.601, 0.798]}
  - {shape: {box: [0.100, 1.955, 0.300]}, pose: [-0.404, 1.726]}
  - {shape: {box: [0.100, 1.955, 0.300]}, pose: [0.404, 1.726]}
  - {shape: {box: [0.908, 0.100, 0.300]}, pose: [0.000, 2.753]}
