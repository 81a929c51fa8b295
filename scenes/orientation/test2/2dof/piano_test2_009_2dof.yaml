# piano_test2_009: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000012: agent_radius=0.180 kind=room bar=0.864x0.135 aspect=6.400 corridor=0.599 room=1.200
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.582 m past it), where a bar at its start yaw (along x, 0.864 m long) overlaps the walls of the 0.599 m leg: no placement unturned is in the goal
name: piano_test2_009_2dof
bounds: [-0.750, -0.750, 2.924, 2.358]
robot: robots/disc_agent_r180.urdf
agent_start: [2.514, 0.000]
object: {name: bar, shape: {box: [0.864, 0.135, 0.100]}, start: [1.732, -0.212], mass: 0.3}
goal: {center: [-0.000, 1.332], size: [0.579, 0.300]}
obstacles:
  - {shape: {box: [2.274, 0.100, 0.300]}, pose: [1.737, -0.350]}
  - {shape: {box: [2.274, 0.100, 0.300]}, pose: [1.737, 0.350]}
  - {shape: {box: [0.100, 0.599, 0.300]}, pose: [2.824, 0.000]}
  - {shape: {box: [0.100, 0.400, 0.300]}, pose: [0.650, -0.500]}
  - {shape: {box: [0.100, 0.400, 0.300]}, pose: [0.650, 0.500]}
  - {shape: {box: [1.400, 0.100, 0.300]}, pose: [-0.000, -0.650]}
  - {shape: {box: [0.100, 1.400, 0.300]}, pose: [-0.650, 0.000]}
  - {shape: {box: [0.400, 0.100, 0.300]}, pose: [0.500, 0.650]}
  - {shape: {box: [0.400, 0.100, 0.300]}, pose: [-0.500, 0.650]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [0.350, 1.404]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [-0.350, 1.404]}
  - {shape: {box: [0.799, 0.100, 0.300]}, pose: [-0.000, 2.258]}
