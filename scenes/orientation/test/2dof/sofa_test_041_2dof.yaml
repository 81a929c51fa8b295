# sofa_test_041: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000042: agent_radius=0.130 box=0.400x0.178 doorway=0.300 wall=0.293 yaw=1.830 rooms=1.234+1.300x1.234
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.382 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.693 m) puts it wholly past the wall
name: sofa_test_041_2dof
bounds: [-1.384, -0.767, 1.743, 0.767]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.819, -0.217]
object: {name: bar, shape: {box: [0.400, 0.178, 0.100]}, start: [-0.617, 0.312, 1.830], mass: 0.3}
goal: {center: [0.843, 0.330], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.027, 0.100, 0.300]}, pose: [0.180, -0.667]}
  - {shape: {box: [3.027, 0.100, 0.300]}, pose: [0.180, 0.667]}
  - {shape: {box: [0.100, 1.234, 0.300]}, pose: [-1.284, 0.000]}
  - {shape: {box: [0.100, 1.234, 0.300]}, pose: [1.643, 0.000]}
  - {shape: {box: [0.293, 0.797, 0.300]}, pose: [0.147, -0.218]}
  - {shape: {box: [0.293, 0.137, 0.300]}, pose: [0.147, 0.549]}
