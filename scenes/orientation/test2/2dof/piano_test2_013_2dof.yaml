# piano_test2_013: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000017: agent_radius=0.170 kind=bend bar=0.978x0.210 aspect=4.657 corridor=0.695 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.639 m past it), where a bar at its start yaw (along x, 0.978 m long) overlaps the walls of the 0.695 m leg: no placement unturned is in the goal
name: piano_test2_013_2dof
bounds: [-2.630, -2.345, 0.498, 0.498]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.230, -0.000]
object: {name: bar, shape: {box: [0.978, 0.210, 0.100]}, start: [-1.401, 0.223], mass: 0.3}
goal: {center: [0.000, -1.137], size: [0.675, 0.300]}
obstacles:
  - {shape: {box: [2.232, 0.100, 0.300]}, pose: [-1.464, 0.397]}
  - {shape: {box: [2.232, 0.100, 0.300]}, pose: [-1.464, -0.397]}
  - {shape: {box: [0.100, 0.695, 0.300]}, pose: [-2.530, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.397, 0.397]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.397, -0.397]}
  - {shape: {box: [0.895, 0.100, 0.300]}, pose: [0.000, 0.397]}
  - {shape: {box: [0.100, 0.895, 0.300]}, pose: [0.397, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.397, -0.397]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.397, -0.397]}
  - {shape: {box: [0.100, 1.847, 0.300]}, pose: [-0.397, -1.271]}
  - {shape: {box: [0.100, 1.847, 0.300]}, pose: [0.397, -1.271]}
  - {shape: {box: [0.895, 0.100, 0.300]}, pose: [0.000, -2.245]}
