# sofa_test_049: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000050: agent_radius=0.240 box=0.620x0.179 doorway=0.520 wall=0.217 yaw=1.829 rooms=1.542+1.520x1.542
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.727 m) puts it wholly past the wall
name: sofa_test_049_2dof
bounds: [-1.692, -0.921, 1.887, 0.921]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.134, 0.416]
object: {name: bar, shape: {box: [0.620, 0.179, 0.100]}, start: [-0.771, -0.306, -1.829], mass: 0.3}
goal: {center: [0.877, -0.091], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.479, 0.100, 0.300]}, pose: [0.098, 0.821]}
  - {shape: {box: [3.479, 0.100, 0.300]}, pose: [0.098, -0.821]}
  - {shape: {box: [0.100, 1.542, 0.300]}, pose: [-1.592, -0.000]}
  - {shape: {box: [0.100, 1.542, 0.300]}, pose: [1.787, -0.000]}
  - {shape: {box: [0.217, 0.602, 0.300]}, pose: [0.109, 0.470]}
  - {shape: {box: [0.217, 0.420, 0.300]}, pose: [0.109, -0.561]}
