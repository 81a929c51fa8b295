# piano_test2_003: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000003: agent_radius=0.230 kind=room bar=1.079x0.108 aspect=9.991 corridor=0.681 room=1.414
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.690 m past it), where a bar at its start yaw (along x, 1.079 m long) overlaps the walls of the 0.681 m leg: no placement unturned is in the goal
name: piano_test2_003_2dof
bounds: [-0.857, -2.628, 3.339, 0.857]
robot: robots/disc_agent_r230.urdf
agent_start: [2.879, -0.000]
object: {name: bar, shape: {box: [1.079, 0.108, 0.100]}, start: [1.940, 0.267], mass: 0.3}
goal: {center: [-0.000, -1.547], size: [0.661, 0.300]}
obstacles:
  - {shape: {box: [2.582, 0.100, 0.300]}, pose: [1.998, 0.391]}
  - {shape: {box: [2.582, 0.100, 0.300]}, pose: [1.998, -0.391]}
  - {shape: {box: [0.100, 0.681, 0.300]}, pose: [3.239, -0.000]}
  - {shape: {box: [0.100, 0.466, 0.300]}, pose: [0.757, 0.574]}
  - {shape: {box: [0.100, 0.466, 0.300]}, pose: [0.757, -0.574]}
  - {shape: {box: [1.614, 0.100, 0.300]}, pose: [-0.000, 0.757]}
  - {shape: {box: [0.100, 1.614, 0.300]}, pose: [-0.757, -0.000]}
  - {shape: {box: [0.466, 0.100, 0.300]}, pose: [0.574, -0.757]}
  - {shape: {box: [0.466, 0.100, 0.300]}, pose: [-0.574, -0.757]}
  - {shape: {box: [0.100, 1.771, 0.300]}, pose: [0.391, -1.592]}
  - {shape: {box: [0.100, 1.771, 0.300]}, pose: [-0.391, -1.592]}
  - {shape: {box: [0.881, 0.100, 0.300]}, pose: [-0.000, -2.528]}
