# piano_test2_012: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000016: agent_radius=0.150 kind=bend bar=0.822x0.171 aspect=4.807 corridor=0.560 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.561 m past it), where a bar at its start yaw (along x, 0.822 m long) overlaps the walls of the 0.560 m leg: no placement unturned is in the goal
name: piano_test2_012_2dof
bounds: [-2.474, -2.240, 0.430, 0.430]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.094, -0.000]
object: {name: bar, shape: {box: [0.822, 0.171, 0.100]}, start: [-1.363, -0.175], mass: 0.3}
goal: {center: [0.000, -0.991], size: [0.540, 0.300]}
obstacles:
  - {shape: {box: [2.144, 0.100, 0.300]}, pose: [-1.352, 0.330]}
  - {shape: {box: [2.144, 0.100, 0.300]}, pose: [-1.352, -0.330]}
  - {shape: {box: [0.100, 0.560, 0.300]}, pose: [-2.374, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.330, 0.330]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.330, -0.330]}
  - {shape: {box: [0.760, 0.100, 0.300]}, pose: [0.000, 0.330]}
  - {shape: {box: [0.100, 0.760, 0.300]}, pose: [0.330, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.330, -0.330]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.330, -0.330]}
  - {shape: {box: [0.100, 1.810, 0.300]}, pose: [-0.330, -1.185]}
  - {shape: {box: [0.100, 1.810, 0.300]}, pose: [0.330, -1.185]}
  - {shape: {box: [0.760, 0.100, 0.300]}, pose: [0.000, -2.140]}
