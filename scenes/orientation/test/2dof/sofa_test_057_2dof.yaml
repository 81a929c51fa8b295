# sofa_test_057: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000058: agent_radius=0.160 box=0.483x0.172 doorway=0.360 wall=0.225 yaw=1.664 rooms=1.322+1.383x1.322
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.461 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.667 m) puts it wholly past the wall
name: sofa_test_057_2dof
bounds: [-1.472, -0.811, 1.758, 0.811]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.074, 0.174]
object: {name: bar, shape: {box: [0.483, 0.172, 0.100]}, start: [-0.661, -0.166, -1.664], mass: 0.3}
goal: {center: [0.817, -0.048], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.130, 0.100, 0.300]}, pose: [0.143, 0.711]}
  - {shape: {box: [3.130, 0.100, 0.300]}, pose: [0.143, -0.711]}
  - {shape: {box: [0.100, 1.322, 0.300]}, pose: [-1.372, -0.000]}
  - {shape: {box: [0.100, 1.322, 0.300]}, pose: [1.658, -0.000]}
  - {shape: {box: [0.225, 0.529, 0.300]}, pose: [0.113, 0.397]}
  - {shape: {box: [0.225, 0.433, 0.300]}, pose: [0.113, -0.445]}
