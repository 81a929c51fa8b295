# piano_test_010: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000011: agent_radius=0.100 kind=bend bar=0.738x0.180 aspect=4.100 corridor=0.503 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.520 m past it), where a bar at its start yaw (along x, 0.738 m long) overlaps the walls of the 0.503 m leg: no placement unturned is in the goal
name: piano_test_010_2dof
bounds: [-0.402, -0.402, 2.076, 1.936]
robot: robots/disc_agent_r100.urdf
agent_start: [1.745, 0.000]
object: {name: bar, shape: {box: [0.738, 0.180, 0.100]}, start: [1.107, 0.142], mass: 0.3}
goal: {center: [-0.000, 0.921], size: [0.483, 0.300]}
obstacles:
  - {shape: {box: [1.774, 0.100, 0.300]}, pose: [1.139, -0.302]}
  - {shape: {box: [1.774, 0.100, 0.300]}, pose: [1.139, 0.302]}
  - {shape: {box: [0.100, 0.503, 0.300]}, pose: [1.976, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.302, -0.302]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.302, 0.302]}
  - {shape: {box: [0.703, 0.100, 0.300]}, pose: [-0.000, -0.302]}
  - {shape: {box: [0.100, 0.703, 0.300]}, pose: [-0.302, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.302, 0.302]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.302, 0.302]}
  - {shape: {box: [0.100, 1.534, 0.300]}, pose: [0.302, 1.019]}
  - {shape: {box: [0.100, 1.534, 0.300]}, pose: [-0.302, 1.019]}
  - {shape: {box: [0.703, 0.100, 0.300]}, pose: [-0.000, 1.836]}
