# piano_test3_054: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000059: agent_radius=0.180 kind=room bar=1.121x0.114 aspect=9.833 corridor=0.628 room=1.412
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.711 m past it), where a bar at its start yaw (along x, 1.121 m long) overlaps the walls of the 0.628 m leg: no placement unturned is in the goal
name: piano_test3_054_2dof
bounds: [-0.856, -0.856, 2.882, 2.971]
robot: robots/disc_agent_r180.urdf
agent_start: [2.472, 0.000]
object: {name: bar, shape: {box: [1.121, 0.114, 0.100]}, start: [1.562, -0.237], mass: 0.3}
goal: {center: [-0.000, 1.567], size: [0.608, 0.300]}
obstacles:
  - {shape: {box: [2.126, 0.100, 0.300]}, pose: [1.769, -0.364]}
  - {shape: {box: [2.126, 0.100, 0.300]}, pose: [1.769, 0.364]}
  - {shape: {box: [0.100, 0.628, 0.300]}, pose: [2.782, 0.000]}
  - {shape: {box: [0.100, 0.492, 0.300]}, pose: [0.756, -0.560]}
  - {shape: {box: [0.100, 0.492, 0.300]}, pose: [0.756, 0.560]}
  - {shape: {box: [1.612, 0.100, 0.300]}, pose: [-0.000, -0.756]}
  - {shape: {box: [0.100, 1.612, 0.300]}, pose: [-0.756, 0.000]}
  - {shape: {box: [0.492, 0.100, 0.300]}, pose: [0.560, 0.756]}
  - {shape: {box: [0.492, 0.100, 0.300]}, pose: [-0.560, 0.756]}
  - {shape: {box: [0.100, 2.115, 0.300]}, pose: [0.364, 1.764]}
  - {shape: {box: [0.100, 2.115, 0.300]}, pose: [-0.364, 1.764]}
  - {shape: {box: [0.828, 0.100, 0.300]}, pose: [-0.000, 2.871]}
