# sofa_test2_051: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000052: agent_radius=0.160 box=0.460x0.172 doorway=0.360 wall=0.215 yaw=1.720 rooms=1.308+1.360x1.308
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.439 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.645 m) puts it wholly past the wall
name: sofa_test2_051_2dof
bounds: [-1.458, -0.804, 1.725, 0.804]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.092, -0.405]
object: {name: bar, shape: {box: [0.460, 0.172, 0.100]}, start: [-0.654, 0.080, -1.720], mass: 0.3}
goal: {center: [0.795, -0.034], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.083, 0.100, 0.300]}, pose: [0.134, 0.704]}
  - {shape: {box: [3.083, 0.100, 0.300]}, pose: [0.134, -0.704]}
  - {shape: {box: [0.100, 1.308, 0.300]}, pose: [-1.358, -0.000]}
  - {shape: {box: [0.100, 1.308, 0.300]}, pose: [1.625, -0.000]}
  - {shape: {box: [0.215, 0.508, 0.300]}, pose: [0.108, 0.400]}
  - {shape: {box: [0.215, 0.440, 0.300]}, pose: [0.108, -0.434]}
