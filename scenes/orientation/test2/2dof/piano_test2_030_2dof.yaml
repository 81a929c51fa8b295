# piano_test2_030: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000034: agent_radius=0.250 kind=room bar=1.089x0.171 aspect=6.368 corridor=0.808 room=1.504
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.695 m past it), where a bar at its start yaw (along x, 1.089 m long) overlaps the walls of the 0.808 m leg: no placement unturned is in the goal
name: piano_test2_030_2dof
bounds: [-3.407, -2.674, 0.902, 0.902]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.927, -0.000]
object: {name: bar, shape: {box: [1.089, 0.171, 0.100]}, start: [-1.962, 0.299], mass: 0.3}
goal: {center: [0.000, -1.597], size: [0.788, 0.300]}
obstacles:
  - {shape: {box: [2.605, 0.100, 0.300]}, pose: [-2.055, 0.454]}
  - {shape: {box: [2.605, 0.100, 0.300]}, pose: [-2.055, -0.454]}
  - {shape: {box: [0.100, 0.808, 0.300]}, pose: [-3.307, -0.000]}
  - {shape: {box: [0.100, 0.448, 0.300]}, pose: [-0.802, 0.628]}
  - {shape: {box: [0.100, 0.448, 0.300]}, pose: [-0.802, -0.628]}
  - {shape: {box: [1.704, 0.100, 0.300]}, pose: [0.000, 0.802]}
  - {shape: {box: [0.100, 1.704, 0.300]}, pose: [0.802, -0.000]}
  - {shape: {box: [0.448, 0.100, 0.300]}, pose: [-0.628, -0.802]}
  - {shape: {box: [0.448, 0.100, 0.300]}, pose: [0.628, -0.802]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [-0.454, -1.638]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [0.454, -1.638]}
  - {shape: {box: [1.008, 0.100, 0.300]}, pose: [0.000, -2.574]}
