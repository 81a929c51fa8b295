# piano_test_050: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000056: agent_radius=0.140 kind=room bar=0.884x0.112 aspect=7.893 corridor=0.541 room=1.268
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.592 m past it), where a bar at its start yaw (along x, 0.884 m long) overlaps the walls of the 0.541 m leg: no placement unturned is in the goal
name: piano_test_050_2dof
bounds: [-2.650, -2.375, 0.784, 0.784]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.280, -0.000]
object: {name: bar, shape: {box: [0.884, 0.112, 0.100]}, start: [-1.528, -0.195], mass: 0.3}
goal: {center: [0.000, -1.376], size: [0.521, 0.300]}
obstacles:
  - {shape: {box: [1.966, 0.100, 0.300]}, pose: [-1.617, 0.321]}
  - {shape: {box: [1.966, 0.100, 0.300]}, pose: [-1.617, -0.321]}
  - {shape: {box: [0.100, 0.541, 0.300]}, pose: [-2.550, -0.000]}
  - {shape: {box: [0.100, 0.463, 0.300]}, pose: [-0.684, 0.502]}
  - {shape: {box: [0.100, 0.463, 0.300]}, pose: [-0.684, -0.502]}
  - {shape: {box: [1.468, 0.100, 0.300]}, pose: [0.000, 0.684]}
  - {shape: {box: [0.100, 1.468, 0.300]}, pose: [0.684, -0.000]}
  - {shape: {box: [0.463, 0.100, 0.300]}, pose: [-0.502, -0.684]}
  - {shape: {box: [0.463, 0.100, 0.300]}, pose: [0.502, -0.684]}
  - {shape: {box: [0.100, 1.591, 0.300]}, pose: [-0.321, -1.430]}
  - {shape: {box: [0.100, 1.591, 0.300]}, pose: [0.321, -1.430]}
  - {shape: {box: [0.741, 0.100, 0.300]}, pose: [0.000, -2.275]}
