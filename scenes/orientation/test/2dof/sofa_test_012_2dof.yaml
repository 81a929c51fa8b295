# sofa_test_012: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000012: agent_radius=0.210 box=0.560x0.316 doorway=0.460 wall=0.236 yaw=1.683 rooms=1.692+1.460x1.692
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.716 m) puts it wholly past the wall
name: sofa_test_012_2dof
bounds: [-1.846, -0.996, 1.842, 0.996]
robot: robots/disc_agent_r210.urdf
agent_start: [0.283, 0.375]
object: {name: bar, shape: {box: [0.560, 0.316, 0.100]}, start: [0.846, -0.088, 1.683], mass: 0.3}
goal: {center: [-0.866, 0.133], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.588, 0.100, 0.300]}, pose: [-0.002, 0.896]}
  - {shape: {box: [3.588, 0.100, 0.300]}, pose: [-0.002, -0.896]}
  - {shape: {box: [0.100, 1.692, 0.300]}, pose: [1.742, -0.000]}
  - {shape: {box: [0.100, 1.692, 0.300]}, pose: [-1.746, -0.000]}
  - {shape: {box: [0.236, 0.483, 0.300]}, pose: [-0.118, 0.605]}
  - {shape: {box: [0.236, 0.749, 0.300]}, pose: [-0.118, -0.472]}
