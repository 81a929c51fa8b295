# sofa_test3_044: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000045: agent_radius=0.130 box=0.540x0.245 doorway=0.309 wall=0.189 yaw=1.659 rooms=1.424+1.440x1.424
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.309 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.659 m) puts it wholly past the wall
name: sofa_test3_044_2dof
bounds: [-1.574, -0.862, 1.779, 0.862]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.456, 0.425]
object: {name: bar, shape: {box: [0.540, 0.245, 0.100]}, start: [-0.712, -0.114, -1.659], mass: 0.3}
goal: {center: [0.809, 0.436], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.253, 0.100, 0.300]}, pose: [0.103, 0.762]}
  - {shape: {box: [3.253, 0.100, 0.300]}, pose: [0.103, -0.762]}
  - {shape: {box: [0.100, 1.424, 0.300]}, pose: [-1.474, -0.000]}
  - {shape: {box: [0.100, 1.424, 0.300]}, pose: [1.679, -0.000]}
  - {shape: {box: [0.189, 0.121, 0.300]}, pose: [0.095, 0.651]}
  - {shape: {box: [0.189, 0.993, 0.300]}, pose: [0.095, -0.215]}
