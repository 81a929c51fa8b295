# piano_test3_019: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000021: agent_radius=0.130 kind=bend bar=0.695x0.149 aspect=4.664 corridor=0.490 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.498 m past it), where a bar at its start yaw (along x, 0.695 m long) overlaps the walls of the 0.490 m leg: no placement unturned is in the goal
name: piano_test3_019_2dof
bounds: [-0.395, -2.045, 1.886, 0.395]
robot: robots/disc_agent_r130.urdf
agent_start: [1.526, -0.000]
object: {name: bar, shape: {box: [0.695, 0.149, 0.100]}, start: [0.879, -0.151], mass: 0.3}
goal: {center: [-0.000, -0.893], size: [0.470, 0.300]}
obstacles:
  - {shape: {box: [1.591, 0.100, 0.300]}, pose: [1.041, 0.295]}
  - {shape: {box: [1.591, 0.100, 0.300]}, pose: [1.041, -0.295]}
  - {shape: {box: [0.100, 0.490, 0.300]}, pose: [1.786, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.295, 0.295]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.295, -0.295]}
  - {shape: {box: [0.690, 0.100, 0.300]}, pose: [-0.000, 0.295]}
  - {shape: {box: [0.100, 0.690, 0.300]}, pose: [-0.295, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.295, -0.295]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.295, -0.295]}
  - {shape: {box: [0.100, 1.650, 0.300]}, pose: [0.295, -1.070]}
  - {shape: {box: [0.100, 1.650, 0.300]}, pose: [-0.295, -1.070]}
  - {shape: {box: [0.690, 0.100, 0.300]}, pose: [-0.000, -1.945]}
