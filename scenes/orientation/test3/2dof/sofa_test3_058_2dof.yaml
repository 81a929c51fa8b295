# sofa_test3_058: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000059: agent_radius=0.120 box=0.382x0.216 doorway=0.280 wall=0.249 yaw=1.481 rooms=1.272+1.282x1.272
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.365 m along y, more than the 0.280 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.640 m) puts it wholly past the wall
name: sofa_test3_058_2dof
bounds: [-1.681, -0.786, 1.422, 0.786]
robot: robots/disc_agent_r120.urdf
agent_start: [0.487, 0.346]
object: {name: bar, shape: {box: [0.382, 0.216, 0.100]}, start: [0.636, -0.082, -1.481], mass: 0.3}
goal: {center: [-0.790, 0.001], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.003, 0.100, 0.300]}, pose: [-0.130, -0.686]}
  - {shape: {box: [3.003, 0.100, 0.300]}, pose: [-0.130, 0.686]}
  - {shape: {box: [0.100, 1.272, 0.300]}, pose: [1.322, 0.000]}
  - {shape: {box: [0.100, 1.272, 0.300]}, pose: [-1.581, 0.000]}
  - {shape: {box: [0.249, 0.497, 0.300]}, pose: [-0.125, -0.388]}
  - {shape: {box: [0.249, 0.495, 0.300]}, pose: [-0.125, 0.389]}
