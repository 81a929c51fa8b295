# sofa_test3_038: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000039: agent_radius=0.250 box=0.640x0.282 doorway=0.540 wall=0.199 yaw=1.440 rooms=1.742+1.540x1.742
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.719 m) puts it wholly past the wall
name: sofa_test3_038_2dof
bounds: [-1.892, -1.021, 1.889, 1.021]
robot: robots/disc_agent_r250.urdf
agent_start: [-0.885, -0.301]
object: {name: bar, shape: {box: [0.640, 0.282, 0.100]}, start: [-0.871, 0.362, -1.440], mass: 0.3}
goal: {center: [0.869, 0.487], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.681, 0.100, 0.300]}, pose: [-0.001, 0.921]}
  - {shape: {box: [3.681, 0.100, 0.300]}, pose: [-0.001, -0.921]}
  - {shape: {box: [0.100, 1.742, 0.300]}, pose: [-1.792, -0.000]}
  - {shape: {box: [0.100, 1.742, 0.300]}, pose: [1.789, -0.000]}
  - {shape: {box: [0.199, 0.114, 0.300]}, pose: [0.100, 0.814]}
  - {shape: {box: [0.199, 1.088, 0.300]}, pose: [0.100, -0.327]}
