# sofa_test_001: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000001: agent_radius=0.100 box=0.658x0.271 doorway=0.352 wall=0.193 yaw=1.804 rooms=1.492+1.558x1.492
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.628 m along y, more than the 0.352 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.722 m) puts it wholly past the wall
name: sofa_test_001_2dof
bounds: [-1.642, -0.896, 1.901, 0.896]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.270, 0.090]
object: {name: bar, shape: {box: [0.658, 0.271, 0.100]}, start: [-0.746, -0.284, 1.804], mass: 0.3}
goal: {center: [0.872, 0.097], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.443, 0.100, 0.300]}, pose: [0.130, -0.796]}
  - {shape: {box: [3.443, 0.100, 0.300]}, pose: [0.130, 0.796]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [-1.542, 0.000]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [1.801, 0.000]}
  - {shape: {box: [0.193, 0.667, 0.300]}, pose: [0.097, -0.413]}
  - {shape: {box: [0.193, 0.473, 0.300]}, pose: [0.097, 0.510]}
