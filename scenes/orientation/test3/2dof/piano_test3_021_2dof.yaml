# piano_test3_021: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000024: agent_radius=0.200 kind=room bar=1.016x0.129 aspect=7.876 corridor=0.648 room=1.324
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.658 m past it), where a bar at its start yaw (along x, 1.016 m long) overlaps the walls of the 0.648 m leg: no placement unturned is in the goal
name: piano_test3_021_2dof
bounds: [-0.812, -0.812, 2.779, 2.704]
robot: robots/disc_agent_r200.urdf
agent_start: [2.349, 0.000]
object: {name: bar, shape: {box: [1.016, 0.129, 0.100]}, start: [1.471, 0.240], mass: 0.3}
goal: {center: [-0.000, 1.470], size: [0.628, 0.300]}
obstacles:
  - {shape: {box: [2.067, 0.100, 0.300]}, pose: [1.696, -0.374]}
  - {shape: {box: [2.067, 0.100, 0.300]}, pose: [1.696, 0.374]}
  - {shape: {box: [0.100, 0.648, 0.300]}, pose: [2.679, 0.000]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.712, -0.543]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.712, 0.543]}
  - {shape: {box: [1.524, 0.100, 0.300]}, pose: [-0.000, -0.712]}
  - {shape: {box: [0.100, 1.524, 0.300]}, pose: [-0.712, 0.000]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [0.543, 0.712]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [-0.543, 0.712]}
  - {shape: {box: [0.100, 1.892, 0.300]}, pose: [0.374, 1.608]}
  - {shape: {box: [0.100, 1.892, 0.300]}, pose: [-0.374, 1.608]}
  - {shape: {box: [0.848, 0.100, 0.300]}, pose: [-0.000, 2.604]}
