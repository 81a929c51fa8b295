# piano_test2_059: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000066: agent_radius=0.160 kind=room bar=0.946x0.197 aspect=4.802 corridor=0.660 room=1.326
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.623 m past it), where a bar at its start yaw (along x, 0.946 m long) overlaps the walls of the 0.660 m leg: no placement unturned is in the goal
name: piano_test2_059_2dof
bounds: [-0.813, -2.475, 2.616, 0.813]
robot: robots/disc_agent_r160.urdf
agent_start: [2.226, -0.000]
object: {name: bar, shape: {box: [0.946, 0.197, 0.100]}, start: [1.423, 0.212], mass: 0.3}
goal: {center: [-0.000, -1.436], size: [0.640, 0.300]}
obstacles:
  - {shape: {box: [1.903, 0.100, 0.300]}, pose: [1.615, 0.380]}
  - {shape: {box: [1.903, 0.100, 0.300]}, pose: [1.615, -0.380]}
  - {shape: {box: [0.100, 0.660, 0.300]}, pose: [2.516, -0.000]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [0.713, 0.547]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [0.713, -0.547]}
  - {shape: {box: [1.526, 0.100, 0.300]}, pose: [-0.000, 0.713]}
  - {shape: {box: [0.100, 1.526, 0.300]}, pose: [-0.713, -0.000]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [0.547, -0.713]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [-0.547, -0.713]}
  - {shape: {box: [0.100, 1.662, 0.300]}, pose: [0.380, -1.494]}
  - {shape: {box: [0.100, 1.662, 0.300]}, pose: [-0.380, -1.494]}
  - {shape: {box: [0.860, 0.100, 0.300]}, pose: [-0.000, -2.375]}
