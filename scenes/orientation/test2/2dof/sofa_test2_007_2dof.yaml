# sofa_test2_007: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000007: agent_radius=0.210 box=0.560x0.206 doorway=0.460 wall=0.208 yaw=1.632 rooms=1.502+1.460x1.502
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.688 m) puts it wholly past the wall
name: sofa_test2_007_2dof
bounds: [-1.652, -0.901, 1.818, 0.901]
robot: robots/disc_agent_r210.urdf
agent_start: [-0.692, 0.218]
object: {name: bar, shape: {box: [0.560, 0.206, 0.100]}, start: [-0.751, -0.379, 1.632], mass: 0.3}
goal: {center: [0.838, 0.248], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.370, 0.100, 0.300]}, pose: [0.083, -0.801]}
  - {shape: {box: [3.370, 0.100, 0.300]}, pose: [0.083, 0.801]}
  - {shape: {box: [0.100, 1.502, 0.300]}, pose: [-1.552, 0.000]}
  - {shape: {box: [0.100, 1.502, 0.300]}, pose: [1.718, 0.000]}
  - {shape: {box: [0.208, 0.769, 0.300]}, pose: [0.104, -0.367]}
  - {shape: {box: [0.208, 0.273, 0.300]}, pose: [0.104, 0.615]}
