# sofa_test_018: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000018: agent_radius=0.130 box=0.752x0.295 doorway=0.335 wall=0.199 yaw=1.357 rooms=1.634+1.652x1.634
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.718 m along y, more than the 0.335 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.775 m) puts it wholly past the wall
name: sofa_test_018_2dof
bounds: [-2.001, -0.967, 1.784, 0.967]
robot: robots/disc_agent_r130.urdf
agent_start: [0.231, -0.481]
object: {name: bar, shape: {box: [0.752, 0.295, 0.100]}, start: [0.817, -0.010, 1.357], mass: 0.3}
goal: {center: [-0.925, 0.066], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.685, 0.100, 0.300]}, pose: [-0.109, 0.867]}
  - {shape: {box: [3.685, 0.100, 0.300]}, pose: [-0.109, -0.867]}
  - {shape: {box: [0.100, 1.634, 0.300]}, pose: [1.684, -0.000]}
  - {shape: {box: [0.100, 1.634, 0.300]}, pose: [-1.901, -0.000]}
  - {shape: {box: [0.199, 0.583, 0.300]}, pose: [-0.100, 0.525]}
  - {shape: {box: [0.199, 0.715, 0.300]}, pose: [-0.100, -0.459]}
