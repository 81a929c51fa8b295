# piano_test3_061: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000068: agent_radius=0.240 kind=bend bar=0.952x0.166 aspect=5.735 corridor=0.793 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.627 m past it), where a bar at its start yaw (along x, 0.952 m long) overlaps the walls of the 0.793 m leg: no placement unturned is in the goal
name: piano_test3_061_2dof
bounds: [-0.547, -0.547, 2.631, 2.104]
robot: robots/disc_agent_r240.urdf
agent_start: [2.161, 0.000]
object: {name: bar, shape: {box: [0.952, 0.166, 0.100]}, start: [1.275, 0.294], mass: 0.3}
goal: {center: [-0.000, 1.173], size: [0.773, 0.300]}
obstacles:
  - {shape: {box: [2.184, 0.100, 0.300]}, pose: [1.489, -0.447]}
  - {shape: {box: [2.184, 0.100, 0.300]}, pose: [1.489, 0.447]}
  - {shape: {box: [0.100, 0.793, 0.300]}, pose: [2.531, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.447, -0.447]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.447, 0.447]}
  - {shape: {box: [0.993, 0.100, 0.300]}, pose: [-0.000, -0.447]}
  - {shape: {box: [0.100, 0.993, 0.300]}, pose: [-0.447, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.447, 0.447]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.447, 0.447]}
  - {shape: {box: [0.100, 1.557, 0.300]}, pose: [0.447, 1.175]}
  - {shape: {box: [0.100, 1.557, 0.300]}, pose: [-0.447, 1.175]}
  - {shape: {box: [0.993, 0.100, 0.300]}, pose: [-0.000, 2.003]}
