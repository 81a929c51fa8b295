# sofa_test3_048: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000049: agent_radius=0.110 box=0.507x0.281 doorway=0.366 wall=0.289 yaw=1.538 rooms=1.432+1.407x1.432
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.484 m along y, more than the 0.366 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.742 m) puts it wholly past the wall
name: sofa_test3_048_2dof
bounds: [-1.582, -0.866, 1.846, 0.866]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.942, 0.464]
object: {name: bar, shape: {box: [0.507, 0.281, 0.100]}, start: [-0.716, -0.317, 1.538], mass: 0.3}
goal: {center: [0.893, -0.353], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.328, 0.100, 0.300]}, pose: [0.132, -0.766]}
  - {shape: {box: [3.328, 0.100, 0.300]}, pose: [0.132, 0.766]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [-1.482, 0.000]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [1.746, 0.000]}
  - {shape: {box: [0.289, 0.180, 0.300]}, pose: [0.145, -0.626]}
  - {shape: {box: [0.289, 0.886, 0.300]}, pose: [0.145, 0.273]}
