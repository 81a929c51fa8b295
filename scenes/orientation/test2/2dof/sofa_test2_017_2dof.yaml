# sofa_test2_017: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000018: agent_radius=0.210 box=0.709x0.246 doorway=0.460 wall=0.160 yaw=1.751 rooms=1.656+1.609x1.656
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.677 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.714 m) puts it wholly past the wall
name: sofa_test2_017_2dof
bounds: [-1.919, -0.978, 1.806, 0.978]
robot: robots/disc_agent_r210.urdf
agent_start: [1.396, 0.560]
object: {name: bar, shape: {box: [0.709, 0.246, 0.100]}, start: [0.828, -0.020, -1.751], mass: 0.3}
goal: {center: [-0.864, -0.244], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.625, 0.100, 0.300]}, pose: [-0.056, -0.878]}
  - {shape: {box: [3.625, 0.100, 0.300]}, pose: [-0.056, 0.878]}
  - {shape: {box: [0.100, 1.656, 0.300]}, pose: [1.706, 0.000]}
  - {shape: {box: [0.100, 1.656, 0.300]}, pose: [-1.819, 0.000]}
  - {shape: {box: [0.160, 0.354, 0.300]}, pose: [-0.080, -0.651]}
  - {shape: {box: [0.160, 0.842, 0.300]}, pose: [-0.080, 0.407]}
