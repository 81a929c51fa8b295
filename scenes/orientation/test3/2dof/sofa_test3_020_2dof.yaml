# sofa_test3_020: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000021: agent_radius=0.210 box=0.560x0.167 doorway=0.460 wall=0.139 yaw=1.748 rooms=1.440+1.460x1.440
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.619 m) puts it wholly past the wall
name: sofa_test3_020_2dof
bounds: [-1.749, -0.870, 1.590, 0.870]
robot: robots/disc_agent_r210.urdf
agent_start: [1.016, -0.376]
object: {name: bar, shape: {box: [0.560, 0.167, 0.100]}, start: [0.720, 0.093, 1.748], mass: 0.3}
goal: {center: [-0.769, -0.273], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.239, 0.100, 0.300]}, pose: [-0.080, 0.770]}
  - {shape: {box: [3.239, 0.100, 0.300]}, pose: [-0.080, -0.770]}
  - {shape: {box: [0.100, 1.440, 0.300]}, pose: [1.490, -0.000]}
  - {shape: {box: [0.100, 1.440, 0.300]}, pose: [-1.649, -0.000]}
  - {shape: {box: [0.139, 0.763, 0.300]}, pose: [-0.070, 0.338]}
  - {shape: {box: [0.139, 0.217, 0.300]}, pose: [-0.070, -0.611]}
