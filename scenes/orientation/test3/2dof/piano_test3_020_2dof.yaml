# piano_test3_020: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000023: agent_radius=0.250 kind=room bar=1.193x0.143 aspect=8.343 corridor=0.771 room=1.680
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.747 m past it), where a bar at its start yaw (along x, 1.193 m long) overlaps the walls of the 0.771 m leg: no placement unturned is in the goal
name: piano_test3_020_2dof
bounds: [-3.532, -3.127, 0.990, 0.990]
robot: robots/disc_agent_r250.urdf
agent_start: [-3.052, -0.000]
object: {name: bar, shape: {box: [1.193, 0.143, 0.100]}, start: [-2.035, 0.294], mass: 0.3}
goal: {center: [0.000, -1.737], size: [0.751, 0.300]}
obstacles:
  - {shape: {box: [2.642, 0.100, 0.300]}, pose: [-2.161, 0.436]}
  - {shape: {box: [2.642, 0.100, 0.300]}, pose: [-2.161, -0.436]}
  - {shape: {box: [0.100, 0.771, 0.300]}, pose: [-3.432, -0.000]}
  - {shape: {box: [0.100, 0.555, 0.300]}, pose: [-0.890, 0.663]}
  - {shape: {box: [0.100, 0.555, 0.300]}, pose: [-0.890, -0.663]}
  - {shape: {box: [1.880, 0.100, 0.300]}, pose: [0.000, 0.890]}
  - {shape: {box: [0.100, 1.880, 0.300]}, pose: [0.890, -0.000]}
  - {shape: {box: [0.555, 0.100, 0.300]}, pose: [-0.663, -0.890]}
  - {shape: {box: [0.555, 0.100, 0.300]}, pose: [0.663, -0.890]}
  - {shape: {box: [0.100, 2.137, 0.300]}, pose: [-0.436, -1.908]}
  - {shape: {box: [0.100, 2.137, 0.300]}, pose: [0.436, -1.908]}
  - {shape: {box: [0.971, 0.100, 0.300]}, pose: [0.000, -3.027]}
