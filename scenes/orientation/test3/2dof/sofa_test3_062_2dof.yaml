# sofa_test3_062: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000063: agent_radius=0.140 box=0.542x0.222 doorway=0.320 wall=0.272 yaw=1.842 rooms=1.404+1.442x1.404
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.518 m along y, more than the 0.320 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.743 m) puts it wholly past the wall
name: sofa_test3_062_2dof
bounds: [-1.864, -0.852, 1.554, 0.852]
robot: robots/disc_agent_r140.urdf
agent_start: [0.957, -0.418]
object: {name: bar, shape: {box: [0.542, 0.222, 0.100]}, start: [0.702, 0.312, 1.842], mass: 0.3}
goal: {center: [-0.893, -0.382], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.318, 0.100, 0.300]}, pose: [-0.155, 0.752]}
  - {shape: {box: [3.318, 0.100, 0.300]}, pose: [-0.155, -0.752]}
  - {shape: {box: [0.100, 1.404, 0.300]}, pose: [1.454, -0.000]}
  - {shape: {box: [0.100, 1.404, 0.300]}, pose: [-1.764, -0.000]}
  - {shape: {box: [0.272, 0.924, 0.300]}, pose: [-0.136, 0.240]}
  - {shape: {box: [0.272, 0.160, 0.300]}, pose: [-0.136, -0.622]}
