# sofa_test2_001: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000001: agent_radius=0.230 box=0.815x0.343 doorway=0.500 wall=0.164 yaw=1.437 rooms=1.906+1.715x1.906
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.778 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.772 m) puts it wholly past the wall
name: sofa_test2_001_2dof
bounds: [-2.029, -1.103, 2.056, 1.103]
robot: robots/disc_agent_r230.urdf
agent_start: [1.464, -0.602]
object: {name: bar, shape: {box: [0.815, 0.343, 0.100]}, start: [0.953, 0.249, -1.437], mass: 0.3}
goal: {center: [-0.922, 0.277], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.985, 0.100, 0.300]}, pose: [0.013, -1.003]}
  - {shape: {box: [3.985, 0.100, 0.300]}, pose: [0.013, 1.003]}
  - {shape: {box: [0.100, 1.906, 0.300]}, pose: [1.956, 0.000]}
  - {shape: {box: [0.100, 1.906, 0.300]}, pose: [-1.929, 0.000]}
  - {shape: {box: [0.164, 0.980, 0.300]}, pose: [-0.082, -0.463]}
  - {shape: {box: [0.164, 0.426, 0.300]}, pose: [-0.082, 0.740]}
