# piano_test2_015: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000019: agent_radius=0.120 kind=bend bar=0.632x0.106 aspect=5.962 corridor=0.487 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.465 m past it), where a bar at its start yaw (along x, 0.632 m long) overlaps the walls of the 0.487 m leg: no placement unturned is in the goal
name: piano_test2_015_2dof
bounds: [-0.394, -1.730, 2.150, 0.394]
robot: robots/disc_agent_r120.urdf
agent_start: [1.800, -0.000]
object: {name: bar, shape: {box: [0.632, 0.106, 0.100]}, start: [1.194, 0.171], mass: 0.3}
goal: {center: [-0.000, -0.859], size: [0.467, 0.300]}
obstacles:
  - {shape: {box: [1.857, 0.100, 0.300]}, pose: [1.172, 0.294]}
  - {shape: {box: [1.857, 0.100, 0.300]}, pose: [1.172, -0.294]}
  - {shape: {box: [0.100, 0.487, 0.300]}, pose: [2.050, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.294, 0.294]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.294, -0.294]}
  - {shape: {box: [0.687, 0.100, 0.300]}, pose: [-0.000, 0.294]}
  - {shape: {box: [0.100, 0.687, 0.300]}, pose: [-0.294, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.294, -0.294]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.294, -0.294]}
  - {shape: {box: [0.100, 1.336, 0.300]}, pose: [0.294, -0.912]}
  - {shape: {box: [0.100, 1.336, 0.300]}, pose: [-0.294, -0.912]}
  - {shape: {box: [0.687, 0.100, 0.300]}, pose: [-0.000, -1.630]}
