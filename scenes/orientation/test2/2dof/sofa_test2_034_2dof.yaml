# sofa_test2_034: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000035: agent_radius=0.200 box=0.540x0.205 doorway=0.440 wall=0.184 yaw=1.536 rooms=1.474+1.440x1.474
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.654 m) puts it wholly past the wall
name: sofa_test2_034_2dof
bounds: [-1.624, -0.887, 1.774, 0.887]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.151, -0.355]
object: {name: bar, shape: {box: [0.540, 0.205, 0.100]}, start: [-0.737, 0.075, -1.536], mass: 0.3}
goal: {center: [0.804, 0.368], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.298, 0.100, 0.300]}, pose: [0.075, 0.787]}
  - {shape: {box: [3.298, 0.100, 0.300]}, pose: [0.075, -0.787]}
  - {shape: {box: [0.100, 1.474, 0.300]}, pose: [-1.524, -0.000]}
  - {shape: {box: [0.100, 1.474, 0.300]}, pose: [1.674, -0.000]}
  - {shape: {box: [0.184, 0.149, 0.300]}, pose: [0.092, 0.663]}
  - {shape: {box: [0.184, 0.885, 0.300]}, pose: [0.092, -0.295]}
