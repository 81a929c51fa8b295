# piano_test2_069: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000077: agent_radius=0.140 kind=room bar=0.627x0.066 aspect=9.500 corridor=0.479 room=0.930
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.464 m past it), where a bar at its start yaw (along x, 0.627 m long) overlaps the walls of the 0.479 m leg: no placement unturned is in the goal
name: piano_test2_069_2dof
bounds: [-2.200, -0.615, 0.615, 1.881]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.830, 0.000]
object: {name: bar, shape: {box: [0.627, 0.066, 0.100]}, start: [-1.206, 0.187], mass: 0.3}
goal: {center: [0.000, 1.079], size: [0.459, 0.300]}
obstacles:
  - {shape: {box: [1.685, 0.100, 0.300]}, pose: [-1.307, -0.290]}
  - {shape: {box: [1.685, 0.100, 0.300]}, pose: [-1.307, 0.290]}
  - {shape: {box: [0.100, 0.479, 0.300]}, pose: [-2.100, 0.000]}
  - {shape: {box: [0.100, 0.326, 0.300]}, pose: [-0.515, -0.402]}
  - {shape: {box: [0.100, 0.326, 0.300]}, pose: [-0.515, 0.402]}
  - {shape: {box: [1.130, 0.100, 0.300]}, pose: [0.000, -0.515]}
  - {shape: {box: [0.100, 1.130, 0.300]}, pose: [0.515, 0.000]}
  - {shape: {box: [0.326, 0.100, 0.300]}, pose: [-0.402, 0.515]}
  - {shape: {box: [0.326, 0.100, 0.300]}, pose: [0.402, 0.515]}
  - {shape: {box: [0.100, 1.266, 0.300]}, pose: [-0.290, 1.098]}
  - {shape: {box: [0.100, 1.266, 0.300]}, pose: [0.290, 1.098]}
  - {shape: {box: [0.679, 0.100, 0.300]}, pose: [0.000, 1.781]}
