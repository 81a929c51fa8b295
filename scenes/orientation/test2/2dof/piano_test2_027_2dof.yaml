# piano_test2_027: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000031: agent_radius=0.240 kind=room bar=0.937x0.109 aspect=8.596 corridor=0.709 room=1.376
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.619 m past it), where a bar at its start yaw (along x, 0.937 m long) overlaps the walls of the 0.709 m leg: no placement unturned is in the goal
name: piano_test2_027_2dof
bounds: [-2.815, -2.498, 0.838, 0.838]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.345, -0.000]
object: {name: bar, shape: {box: [0.937, 0.109, 0.100]}, start: [-1.467, 0.280], mass: 0.3}
goal: {center: [0.000, -1.457], size: [0.689, 0.300]}
obstacles:
  - {shape: {box: [2.077, 0.100, 0.300]}, pose: [-1.727, 0.404]}
  - {shape: {box: [2.077, 0.100, 0.300]}, pose: [-1.727, -0.404]}
  - {shape: {box: [0.100, 0.709, 0.300]}, pose: [-2.715, -0.000]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [-0.738, 0.571]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [-0.738, -0.571]}
  - {shape: {box: [1.576, 0.100, 0.300]}, pose: [0.000, 0.738]}
  - {shape: {box: [0.100, 1.576, 0.300]}, pose: [0.738, -0.000]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [-0.571, -0.738]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [0.571, -0.738]}
  - {shape: {box: [0.100, 1.660, 0.300]}, pose: [-0.404, -1.518]}
  - {shape: {box: [0.100, 1.660, 0.300]}, pose: [0.404, -1.518]}
  - {shape: {box: [0.909, 0.100, 0.300]}, pose: [0.000, -2.398]}
