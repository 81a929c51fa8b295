# sofa_test2_026: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000027: agent_radius=0.220 box=0.580x0.178 doorway=0.480 wall=0.157 yaw=1.698 rooms=1.484+1.480x1.484
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.647 m) puts it wholly past the wall
name: sofa_test2_026_2dof
bounds: [-1.787, -0.892, 1.634, 0.892]
robot: robots/disc_agent_r220.urdf
agent_start: [1.163, -0.368]
object: {name: bar, shape: {box: [0.580, 0.178, 0.100]}, start: [0.742, 0.036, -1.698], mass: 0.3}
goal: {center: [-0.797, 0.031], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.321, 0.100, 0.300]}, pose: [-0.077, -0.792]}
  - {shape: {box: [3.321, 0.100, 0.300]}, pose: [-0.077, 0.792]}
  - {shape: {box: [0.100, 1.484, 0.300]}, pose: [1.534, 0.000]}
  - {shape: {box: [0.100, 1.484, 0.300]}, pose: [-1.687, 0.000]}
  - {shape: {box: [0.157, 0.533, 0.300]}, pose: [-0.079, -0.476]}
  - {shape: {box: [0.157, 0.471, 0.300]}, pose: [-0.079, 0.506]}
