# sofa_test_045: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000046: agent_radius=0.160 box=0.460x0.222 doorway=0.360 wall=0.194 yaw=1.289 rooms=1.392+1.360x1.392
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.439 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.624 m) puts it wholly past the wall
name: sofa_test_045_2dof
bounds: [-1.704, -0.846, 1.542, 0.846]
robot: robots/disc_agent_r160.urdf
agent_start: [1.139, -0.072]
object: {name: bar, shape: {box: [0.460, 0.222, 0.100]}, start: [0.696, 0.274, -1.289], mass: 0.3}
goal: {center: [-0.774, -0.328], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.146, 0.100, 0.300]}, pose: [-0.081, -0.746]}
  - {shape: {box: [3.146, 0.100, 0.300]}, pose: [-0.081, 0.746]}
  - {shape: {box: [0.100, 1.392, 0.300]}, pose: [1.442, 0.000]}
  - {shape: {box: [0.100, 1.392, 0.300]}, pose: [-1.604, 0.000]}
  - {shape: {box: [0.194, 0.188, 0.300]}, pose: [-0.097, -0.602]}
  - {shape: {box: [0.194, 0.844, 0.300]}, pose: [-0.097, 0.274]}
