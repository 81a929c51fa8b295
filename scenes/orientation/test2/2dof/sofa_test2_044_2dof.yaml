# sofa_test2_044: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000045: agent_radius=0.150 box=0.547x0.313 doorway=0.375 wall=0.256 yaw=1.531 rooms=1.576+1.447x1.576
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.522 m along y, more than the 0.375 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.730 m) puts it wholly past the wall
name: sofa_test2_044_2dof
bounds: [-1.853, -0.938, 1.726, 0.938]
robot: robots/disc_agent_r150.urdf
agent_start: [0.685, -0.241]
object: {name: bar, shape: {box: [0.547, 0.313, 0.100]}, start: [0.788, 0.326, -1.531], mass: 0.3}
goal: {center: [-0.880, -0.206], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.479, 0.100, 0.300]}, pose: [-0.064, -0.838]}
  - {shape: {box: [3.479, 0.100, 0.300]}, pose: [-0.064, 0.838]}
  - {shape: {box: [0.100, 1.576, 0.300]}, pose: [1.626, 0.000]}
  - {shape: {box: [0.100, 1.576, 0.300]}, pose: [-1.753, 0.000]}
  - {shape: {box: [0.256, 0.395, 0.300]}, pose: [-0.128, -0.591]}
  - {shape: {box: [0.256, 0.807, 0.300]}, pose: [-0.128, 0.385]}
