# sofa_test3_060: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000061: agent_radius=0.150 box=0.547x0.313 doorway=0.376 wall=0.273 yaw=1.540 rooms=1.576+1.447x1.576
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.522 m along y, more than the 0.376 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.746 m) puts it wholly past the wall
name: sofa_test3_060_2dof
bounds: [-1.870, -0.938, 1.726, 0.938]
robot: robots/disc_agent_r150.urdf
agent_start: [0.675, -0.365]
object: {name: bar, shape: {box: [0.547, 0.313, 0.100]}, start: [0.788, 0.296, 1.540], mass: 0.3}
goal: {center: [-0.897, -0.287], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.496, 0.100, 0.300]}, pose: [-0.072, 0.838]}
  - {shape: {box: [3.496, 0.100, 0.300]}, pose: [-0.072, -0.838]}
  - {shape: {box: [0.100, 1.576, 0.300]}, pose: [1.626, -0.000]}
  - {shape: {box: [0.100, 1.576, 0.300]}, pose: [-1.770, -0.000]}
  - {shape: {box: [0.273, 0.887, 0.300]}, pose: [-0.137, 0.345]}
  - {shape: {box: [0.273, 0.313, 0.300]}, pose: [-0.137, -0.632]}
