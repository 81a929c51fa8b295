# piano_test3_060: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000066: agent_radius=0.150 kind=bend bar=0.936x0.174 aspect=5.379 corridor=0.629 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.618 m past it), where a bar at its start yaw (along x, 0.936 m long) overlaps the walls of the 0.629 m leg: no placement unturned is in the goal
name: piano_test3_060_2dof
bounds: [-2.508, -2.173, 0.464, 0.464]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.128, -0.000]
object: {name: bar, shape: {box: [0.936, 0.174, 0.100]}, start: [-1.340, -0.208], mass: 0.3}
goal: {center: [0.000, -1.083], size: [0.609, 0.300]}
obstacles:
  - {shape: {box: [2.143, 0.100, 0.300]}, pose: [-1.386, 0.365]}
  - {shape: {box: [2.143, 0.100, 0.300]}, pose: [-1.386, -0.365]}
  - {shape: {box: [0.100, 0.629, 0.300]}, pose: [-2.407, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.365, 0.365]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.365, -0.365]}
  - {shape: {box: [0.829, 0.100, 0.300]}, pose: [0.000, 0.365]}
  - {shape: {box: [0.100, 0.829, 0.300]}, pose: [0.365, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.365, -0.365]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.365, -0.365]}
  - {shape: {box: [0.100, 1.708, 0.300]}, pose: [-0.365, -1.168]}
  - {shape: {box: [0.100, 1.708, 0.300]}, pose: [0.365, -1.168]}
  - {shape: {box: [0.829, 0.100, 0.300]}, pose: [0.000, -2.073]}
