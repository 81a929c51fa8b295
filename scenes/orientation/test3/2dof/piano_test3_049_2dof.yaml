# piano_test3_049: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000054: agent_radius=0.140 kind=bend bar=0.730x0.088 aspect=8.295 corridor=0.506 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.515 m past it), where a bar at its start yaw (along x, 0.730 m long) overlaps the walls of the 0.506 m leg: no placement unturned is in the goal
name: piano_test3_049_2dof
bounds: [-0.403, -1.827, 2.274, 0.403]
robot: robots/disc_agent_r140.urdf
agent_start: [1.904, -0.000]
object: {name: bar, shape: {box: [0.730, 0.088, 0.100]}, start: [1.229, -0.189], mass: 0.3}
goal: {center: [-0.000, -0.918], size: [0.486, 0.300]}
obstacles:
  - {shape: {box: [1.971, 0.100, 0.300]}, pose: [1.239, 0.303]}
  - {shape: {box: [1.971, 0.100, 0.300]}, pose: [1.239, -0.303]}
  - {shape: {box: [0.100, 0.506, 0.300]}, pose: [2.174, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.303, 0.303]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.303, -0.303]}
  - {shape: {box: [0.706, 0.100, 0.300]}, pose: [-0.000, 0.303]}
  - {shape: {box: [0.100, 0.706, 0.300]}, pose: [-0.303, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.303, -0.303]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.303, -0.303]}
  - {shape: {box: [0.100, 1.424, 0.300]}, pose: [0.303, -0.965]}
  - {shape: {box: [0.100, 1.424, 0.300]}, pose: [-0.303, -0.965]}
  - {shape: {box: [0.706, 0.100, 0.300]}, pose: [-0.000, -1.727]}
