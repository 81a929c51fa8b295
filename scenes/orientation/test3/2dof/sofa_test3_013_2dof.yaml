# sofa_test3_013: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000013: agent_radius=0.170 box=0.480x0.235 doorway=0.380 wall=0.297 yaw=1.712 rooms=1.442+1.380x1.442
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.458 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.737 m) puts it wholly past the wall
name: sofa_test3_013_2dof
bounds: [-1.827, -0.871, 1.592, 0.871]
robot: robots/disc_agent_r170.urdf
agent_start: [1.073, -0.406]
object: {name: bar, shape: {box: [0.480, 0.235, 0.100]}, start: [0.721, 0.122, -1.712], mass: 0.3}
goal: {center: [-0.887, -0.354], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.319, 0.100, 0.300]}, pose: [-0.117, -0.771]}
  - {shape: {box: [3.319, 0.100, 0.300]}, pose: [-0.117, 0.771]}
  - {shape: {box: [0.100, 1.442, 0.300]}, pose: [1.492, 0.000]}
  - {shape: {box: [0.100, 1.442, 0.300]}, pose: [-1.727, 0.000]}
  - {shape: {box: [0.297, 0.177, 0.300]}, pose: [-0.149, -0.633]}
  - {shape: {box: [0.297, 0.885, 0.300]}, pose: [-0.149, 0.278]}
