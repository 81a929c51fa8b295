# piano_test_038: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000044: agent_radius=0.240 kind=bend bar=1.072x0.166 aspect=6.458 corridor=0.798 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.686 m past it), where a bar at its start yaw (along x, 1.072 m long) overlaps the walls of the 0.798 m leg: no placement unturned is in the goal
name: piano_test_038_2dof
bounds: [-0.549, -0.549, 2.722, 2.527]
robot: robots/disc_agent_r240.urdf
agent_start: [2.252, 0.000]
object: {name: bar, shape: {box: [1.072, 0.166, 0.100]}, start: [1.306, -0.296], mass: 0.3}
goal: {center: [-0.000, 1.235], size: [0.778, 0.300]}
obstacles:
  - {shape: {box: [2.273, 0.100, 0.300]}, pose: [1.536, -0.449]}
  - {shape: {box: [2.273, 0.100, 0.300]}, pose: [1.536, 0.449]}
  - {shape: {box: [0.100, 0.798, 0.300]}, pose: [2.622, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.449, -0.449]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.449, 0.449]}
  - {shape: {box: [0.998, 0.100, 0.300]}, pose: [-0.000, -0.449]}
  - {shape: {box: [0.100, 0.998, 0.300]}, pose: [-0.449, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.449, 0.449]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.449, 0.449]}
  - {shape: {box: [0.100, 1.978, 0.300]}, pose: [0.449, 1.388]}
  - {shape: {box: [0.100, 1.978, 0.300]}, pose: [-0.449, 1.388]}
  - {shape: {box: [0.998, 0.100, 0.300]}, pose: [-0.000, 2.427]}
