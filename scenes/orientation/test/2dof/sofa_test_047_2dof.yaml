# sofa_test_047: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000048: agent_radius=0.220 box=0.617x0.267 doorway=0.480 wall=0.139 yaw=1.613 rooms=1.652+1.517x1.652
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.589 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.647 m) puts it wholly past the wall
name: sofa_test_047_2dof
bounds: [-1.802, -0.976, 1.806, 0.976]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.347, -0.529]
object: {name: bar, shape: {box: [0.617, 0.267, 0.100]}, start: [-0.826, 0.097, -1.613], mass: 0.3}
goal: {center: [0.798, 0.132], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.508, 0.100, 0.300]}, pose: [0.002, 0.876]}
  - {shape: {box: [3.508, 0.100, 0.300]}, pose: [0.002, -0.876]}
  - {shape: {box: [0.100, 1.652, 0.300]}, pose: [-1.702, -0.000]}
  - {shape: {box: [0.100, 1.652, 0.300]}, pose: [1.706, -0.000]}
  - {shape: {box: [0.139, 0.454, 0.300]}, pose: [0.070, 0.599]}
  - {shape: {box: [0.139, 0.718, 0.300]}, pose: [0.070, -0.467]}
