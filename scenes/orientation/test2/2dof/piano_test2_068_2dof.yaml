# piano_test2_068: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000076: agent_radius=0.130 kind=room bar=1.031x0.117 aspect=8.812 corridor=0.484 room=1.414
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.666 m past it), where a bar at its start yaw (along x, 1.031 m long) overlaps the walls of the 0.484 m leg: no placement unturned is in the goal
name: piano_test2_068_2dof
bounds: [-0.857, -2.597, 2.671, 0.857]
robot: robots/disc_agent_r130.urdf
agent_start: [2.311, -0.000]
object: {name: bar, shape: {box: [1.031, 0.117, 0.100]}, start: [1.496, 0.164], mass: 0.3}
goal: {center: [-0.000, -1.523], size: [0.464, 0.300]}
obstacles:
  - {shape: {box: [1.914, 0.100, 0.300]}, pose: [1.664, 0.292]}
  - {shape: {box: [1.914, 0.100, 0.300]}, pose: [1.664, -0.292]}
  - {shape: {box: [0.100, 0.484, 0.300]}, pose: [2.571, -0.000]}
  - {shape: {box: [0.100, 0.565, 0.300]}, pose: [0.757, 0.525]}
  - {shape: {box: [0.100, 0.565, 0.300]}, pose: [0.757, -0.525]}
  - {shape: {box: [1.614, 0.100, 0.300]}, pose: [-0.000, 0.757]}
  - {shape: {box: [0.100, 1.614, 0.300]}, pose: [-0.757, -0.000]}
  - {shape: {box: [0.565, 0.100, 0.300]}, pose: [0.525, -0.757]}
  - {shape: {box: [0.565, 0.100, 0.300]}, pose: [-0.525, -0.757]}
  - {shape: {box: [0.100, 1.740, 0.300]}, pose: [0.292, -1.577]}
  - {shape: {box: [0.100, 1.740, 0.300]}, pose: [-0.292, -1.577]}
  - {shape: {box: [0.684, 0.100, 0.300]}, pose: [-0.000, -2.497]}
