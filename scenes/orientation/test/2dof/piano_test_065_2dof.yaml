# piano_test_065: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000072: agent_radius=0.240 kind=room bar=0.993x0.153 aspect=6.490 corridor=0.783 room=1.372
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.647 m past it), where a bar at its start yaw (along x, 0.993 m long) overlaps the walls of the 0.783 m leg: no placement unturned is in the goal
name: piano_test_065_2dof
bounds: [-2.902, -2.486, 0.836, 0.836]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.432, -0.000]
object: {name: bar, shape: {box: [0.993, 0.153, 0.100]}, start: [-1.525, -0.295], mass: 0.3}
goal: {center: [0.000, -1.483], size: [0.763, 0.300]}
obstacles:
  - {shape: {box: [2.166, 0.100, 0.300]}, pose: [-1.769, 0.442]}
  - {shape: {box: [2.166, 0.100, 0.300]}, pose: [-1.769, -0.442]}
  - {shape: {box: [0.100, 0.783, 0.300]}, pose: [-2.802, -0.000]}
  - {shape: {box: [0.100, 0.395, 0.300]}, pose: [-0.736, 0.589]}
  - {shape: {box: [0.100, 0.395, 0.300]}, pose: [-0.736, -0.589]}
  - {shape: {box: [1.572, 0.100, 0.300]}, pose: [0.000, 0.736]}
  - {shape: {box: [0.100, 1.572, 0.300]}, pose: [0.736, -0.000]}
  - {shape: {box: [0.395, 0.100, 0.300]}, pose: [-0.589, -0.736]}
  - {shape: {box: [0.395, 0.100, 0.300]}, pose: [0.589, -0.736]}
  - {shape: {box: [0.100, 1.650, 0.300]}, pose: [-0.442, -1.511]}
  - {shape: {box: [0.100, 1.650, 0.300]}, pose: [0.442, -1.511]}
  - {shape: {box: [0.983, 0.100, 0.300]}, pose: [0.000, -2.386]}
