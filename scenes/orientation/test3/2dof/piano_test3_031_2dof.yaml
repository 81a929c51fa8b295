# piano_test3_031: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000034: agent_radius=0.170 kind=room bar=0.878x0.091 aspect=9.648 corridor=0.554 room=1.290
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.589 m past it), where a bar at its start yaw (along x, 0.878 m long) overlaps the walls of the 0.554 m leg: no placement unturned is in the goal
name: piano_test3_031_2dof
bounds: [-0.795, -0.795, 2.906, 2.352]
robot: robots/disc_agent_r170.urdf
agent_start: [2.506, 0.000]
object: {name: bar, shape: {box: [0.878, 0.091, 0.100]}, start: [1.727, -0.212], mass: 0.3}
goal: {center: [-0.000, 1.384], size: [0.534, 0.300]}
obstacles:
  - {shape: {box: [2.211, 0.100, 0.300]}, pose: [1.751, -0.327]}
  - {shape: {box: [2.211, 0.100, 0.300]}, pose: [1.751, 0.327]}
  - {shape: {box: [0.100, 0.554, 0.300]}, pose: [2.806, 0.000]}
  - {shape: {box: [0.100, 0.468, 0.300]}, pose: [0.695, -0.511]}
  - {shape: {box: [0.100, 0.468, 0.300]}, pose: [0.695, 0.511]}
  - {shape: {box: [1.490, 0.100, 0.300]}, pose: [-0.000, -0.695]}
  - {shape: {box: [0.100, 1.490, 0.300]}, pose: [-0.695, 0.000]}
  - {shape: {box: [0.468, 0.100, 0.300]}, pose: [0.511, 0.695]}
  - {shape: {box: [0.468, 0.100, 0.300]}, pose: [-0.511, 0.695]}
  - {shape: {box: [0.100, 1.557, 0.300]}, pose: [0.327, 1.424]}
  - {shape: {box: [0.100, 1.557, 0.300]}, pose: [-0.327, 1.424]}
  - {shape: {box: [0.754, 0.100, 0.300]}, pose: [-0.000, 2.252]}
