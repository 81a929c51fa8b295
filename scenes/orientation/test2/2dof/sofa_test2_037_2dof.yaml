# sofa_test2_037: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000038: agent_radius=0.130 box=0.400x0.159 doorway=0.300 wall=0.146 yaw=1.391 rooms=1.202+1.300x1.202
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.382 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.546 m) puts it wholly past the wall
name: sofa_test2_037_2dof
bounds: [-1.596, -0.751, 1.352, 0.751]
robot: robots/disc_agent_r130.urdf
agent_start: [0.297, -0.148]
object: {name: bar, shape: {box: [0.400, 0.159, 0.100]}, start: [0.601, 0.206, -1.391], mass: 0.3}
goal: {center: [-0.696, -0.086], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.848, 0.100, 0.300]}, pose: [-0.122, -0.651]}
  - {shape: {box: [2.848, 0.100, 0.300]}, pose: [-0.122, 0.651]}
  - {shape: {box: [0.100, 1.202, 0.300]}, pose: [1.252, 0.000]}
  - {shape: {box: [0.100, 1.202, 0.300]}, pose: [-1.496, 0.000]}
  - {shape: {box: [0.146, 0.365, 0.300]}, pose: [-0.073, -0.419]}
  - {shape: {box: [0.146, 0.537, 0.300]}, pose: [-0.073, 0.333]}
