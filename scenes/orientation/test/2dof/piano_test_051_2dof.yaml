# piano_test_051: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000057: agent_radius=0.150 kind=room bar=1.118x0.151 aspect=7.404 corridor=0.556 room=1.534
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.709 m past it), where a bar at its start yaw (along x, 1.118 m long) overlaps the walls of the 0.556 m leg: no placement unturned is in the goal
name: piano_test_051_2dof
bounds: [-0.917, -2.878, 3.316, 0.917]
robot: robots/disc_agent_r150.urdf
agent_start: [2.936, -0.000]
object: {name: bar, shape: {box: [1.118, 0.151, 0.100]}, start: [2.057, -0.183], mass: 0.3}
goal: {center: [-0.000, -1.626], size: [0.536, 0.300]}
obstacles:
  - {shape: {box: [2.499, 0.100, 0.300]}, pose: [2.017, 0.328]}
  - {shape: {box: [2.499, 0.100, 0.300]}, pose: [2.017, -0.328]}
  - {shape: {box: [0.100, 0.556, 0.300]}, pose: [3.216, -0.000]}
  - {shape: {box: [0.100, 0.589, 0.300]}, pose: [0.817, 0.573]}
  - {shape: {box: [0.100, 0.589, 0.300]}, pose: [0.817, -0.573]}
  - {shape: {box: [1.734, 0.100, 0.300]}, pose: [-0.000, 0.817]}
  - {shape: {box: [0.100, 1.734, 0.300]}, pose: [-0.817, -0.000]}
  - {shape: {box: [0.589, 0.100, 0.300]}, pose: [0.573, -0.817]}
  - {shape: {box: [0.589, 0.100, 0.300]}, pose: [-0.573, -0.817]}
  - {shape: {box: [0.100, 1.961, 0.300]}, pose: [0.328, -1.748]}
  - {shape: {box: [0.100, 1.961, 0.300]}, pose: [-0.328, -1.748]}
  - {shape: {box: [0.756, 0.100, 0.300]}, pose: [-0.000, -2.778]}
