# piano_test2_042: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000047: agent_radius=0.170 kind=bend bar=1.100x0.136 aspect=8.088 corridor=0.615 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.701 m past it), where a bar at its start yaw (along x, 1.100 m long) overlaps the walls of the 0.615 m leg: no placement unturned is in the goal
name: piano_test2_042_2dof
bounds: [-2.643, -0.457, 0.457, 2.496]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.243, 0.000]
object: {name: bar, shape: {box: [1.100, 0.136, 0.100]}, start: [-1.353, 0.220], mass: 0.3}
goal: {center: [0.000, 1.158], size: [0.595, 0.300]}
obstacles:
  - {shape: {box: [2.285, 0.100, 0.300]}, pose: [-1.450, -0.358]}
  - {shape: {box: [2.285, 0.100, 0.300]}, pose: [-1.450, 0.358]}
  - {shape: {box: [0.100, 0.615, 0.300]}, pose: [-2.543, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.358, -0.358]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.358, 0.358]}
  - {shape: {box: [0.815, 0.100, 0.300]}, pose: [0.000, -0.358]}
  - {shape: {box: [0.100, 0.815, 0.300]}, pose: [0.358, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.358, 0.358]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.358, 0.358]}
  - {shape: {box: [0.100, 2.038, 0.300]}, pose: [-0.358, 1.327]}
  - {shape: {box: [0.100, 2.038, 0.300]}, pose: [0.358, 1.327]}
  - {shape: {box: [0.815, 0.100, 0.300]}, pose: [0.000, 2.396]}
