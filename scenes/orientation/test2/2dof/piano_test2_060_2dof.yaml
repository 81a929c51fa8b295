# piano_test2_060: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000067: agent_radius=0.120 kind=bend bar=0.623x0.091 aspect=6.846 corridor=0.450 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.462 m past it), where a bar at its start yaw (along x, 0.623 m long) overlaps the walls of the 0.450 m leg: no placement unturned is in the goal
name: piano_test2_060_2dof
bounds: [-0.375, -1.987, 1.780, 0.375]
robot: robots/disc_agent_r120.urdf
agent_start: [1.430, -0.000]
object: {name: bar, shape: {box: [0.623, 0.091, 0.100]}, start: [0.829, 0.160], mass: 0.3}
goal: {center: [-0.000, -0.837], size: [0.430, 0.300]}
obstacles:
  - {shape: {box: [1.505, 0.100, 0.300]}, pose: [0.978, 0.275]}
  - {shape: {box: [1.505, 0.100, 0.300]}, pose: [0.978, -0.275]}
  - {shape: {box: [0.100, 0.450, 0.300]}, pose: [1.680, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.275, 0.275]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.275, -0.275]}
  - {shape: {box: [0.650, 0.100, 0.300]}, pose: [-0.000, 0.275]}
  - {shape: {box: [0.100, 0.650, 0.300]}, pose: [-0.275, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.275, -0.275]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.275, -0.275]}
  - {shape: {box: [0.100, 1.612, 0.300]}, pose: [0.275, -1.031]}
  - {shape: {box: [0.100, 1.612, 0.300]}, pose: [-0.275, -1.031]}
  - {shape: {box: [0.650, 0.100, 0.300]}, pose: [-0.000, -1.887]}
