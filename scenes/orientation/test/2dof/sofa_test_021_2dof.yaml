# sofa_test_021: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000021: agent_radius=0.120 box=0.399x0.238 doorway=0.299 wall=0.294 yaw=1.293 rooms=1.320+1.299x1.320
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.381 m along y, more than the 0.299 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.694 m) puts it wholly past the wall
name: sofa_test_021_2dof
bounds: [-1.743, -0.810, 1.470, 0.810]
robot: robots/disc_agent_r120.urdf
agent_start: [0.452, -0.479]
object: {name: bar, shape: {box: [0.399, 0.238, 0.100]}, start: [0.660, 0.034, 1.293], mass: 0.3}
goal: {center: [-0.843, -0.307], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.113, 0.100, 0.300]}, pose: [-0.136, 0.710]}
  - {shape: {box: [3.113, 0.100, 0.300]}, pose: [-0.136, -0.710]}
  - {shape: {box: [0.100, 1.320, 0.300]}, pose: [1.370, -0.000]}
  - {shape: {box: [0.100, 1.320, 0.300]}, pose: [-1.643, -0.000]}
  - {shape: {box: [0.294, 0.818, 0.300]}, pose: [-0.147, 0.251]}
  - {shape: {box: [0.294, 0.204, 0.300]}, pose: [-0.147, -0.558]}
