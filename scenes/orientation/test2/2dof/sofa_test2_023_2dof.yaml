# sofa_test2_023: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000024: agent_radius=0.170 box=0.617x0.265 doorway=0.380 wall=0.279 yaw=1.278 rooms=1.566+1.517x1.566
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.589 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.788 m) puts it wholly past the wall
name: sofa_test2_023_2dof
bounds: [-1.716, -0.933, 1.946, 0.933]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.226, -0.252]
object: {name: bar, shape: {box: [0.617, 0.265, 0.100]}, start: [-0.783, 0.388, 1.278], mass: 0.3}
goal: {center: [0.938, 0.250], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.562, 0.100, 0.300]}, pose: [0.115, -0.833]}
  - {shape: {box: [3.562, 0.100, 0.300]}, pose: [0.115, 0.833]}
  - {shape: {box: [0.100, 1.566, 0.300]}, pose: [-1.616, 0.000]}
  - {shape: {box: [0.100, 1.566, 0.300]}, pose: [1.846, 0.000]}
  - {shape: {box: [0.279, 0.843, 0.300]}, pose: [0.140, -0.362]}
  - {shape: {box: [0.279, 0.343, 0.300]}, pose: [0.140, 0.612]}
