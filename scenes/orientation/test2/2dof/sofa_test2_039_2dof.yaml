# sofa_test2_039: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000040: agent_radius=0.140 box=0.510x0.329 doorway=0.407 wall=0.133 yaw=1.696 rooms=1.568+1.410x1.568
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.487 m along y, more than the 0.407 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.588 m) puts it wholly past the wall
name: sofa_test2_039_2dof
bounds: [-1.693, -0.934, 1.718, 0.934]
robot: robots/disc_agent_r140.urdf
agent_start: [1.351, 0.100]
object: {name: bar, shape: {box: [0.510, 0.329, 0.100]}, start: [0.784, -0.289, 1.696], mass: 0.3}
goal: {center: [-0.738, -0.002], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.311, 0.100, 0.300]}, pose: [0.013, 0.834]}
  - {shape: {box: [3.311, 0.100, 0.300]}, pose: [0.013, -0.834]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [1.618, -0.000]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [-1.593, -0.000]}
  - {shape: {box: [0.133, 0.583, 0.300]}, pose: [-0.067, 0.493]}
  - {shape: {box: [0.133, 0.579, 0.300]}, pose: [-0.067, -0.495]}
