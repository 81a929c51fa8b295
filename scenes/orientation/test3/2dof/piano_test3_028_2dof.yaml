# piano_test3_028: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000031: agent_radius=0.120 kind=bend bar=0.751x0.131 aspect=5.733 corridor=0.463 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.525 m past it), where a bar at its start yaw (along x, 0.751 m long) overlaps the walls of the 0.463 m leg: no placement unturned is in the goal
name: piano_test3_028_2dof
bounds: [-0.382, -0.382, 2.076, 2.073]
robot: robots/disc_agent_r120.urdf
agent_start: [1.725, 0.000]
object: {name: bar, shape: {box: [0.751, 0.131, 0.100]}, start: [1.060, -0.146], mass: 0.3}
goal: {center: [-0.000, 0.907], size: [0.443, 0.300]}
obstacles:
  - {shape: {box: [1.794, 0.100, 0.300]}, pose: [1.129, -0.282]}
  - {shape: {box: [1.794, 0.100, 0.300]}, pose: [1.129, 0.282]}
  - {shape: {box: [0.100, 0.463, 0.300]}, pose: [1.976, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.282, -0.282]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.282, 0.282]}
  - {shape: {box: [0.663, 0.100, 0.300]}, pose: [-0.000, -0.282]}
  - {shape: {box: [0.100, 0.663, 0.300]}, pose: [-0.282, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.282, 0.282]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.282, 0.282]}
  - {shape: {box: [0.100, 1.692, 0.300]}, pose: [0.282, 1.078]}
  - {shape: {box: [0.100, 1.692, 0.300]}, pose: [-0.282, 1.078]}
  - {shape: {box: [0.663, 0.100, 0.300]}, pose: [-0.000, 1.974]}
