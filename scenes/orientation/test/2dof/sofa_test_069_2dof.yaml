# sofa_test_069: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000070: agent_radius=0.210 box=0.871x0.341 doorway=0.460 wall=0.100 yaw=1.652 rooms=1.904+1.771x1.904
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.832 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.736 m) puts it wholly past the wall
name: sofa_test_069_2dof
bounds: [-2.021, -1.102, 2.054, 1.102]
robot: robots/disc_agent_r210.urdf
agent_start: [0.593, -0.603]
object: {name: bar, shape: {box: [0.871, 0.341, 0.100]}, start: [0.952, 0.357, 1.652], mass: 0.3}
goal: {center: [-0.886, -0.116], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.975, 0.100, 0.300]}, pose: [0.016, 1.002]}
  - {shape: {box: [3.975, 0.100, 0.300]}, pose: [0.016, -1.002]}
  - {shape: {box: [0.100, 1.904, 0.300]}, pose: [1.954, -0.000]}
  - {shape: {box: [0.100, 1.904, 0.300]}, pose: [-1.921, -0.000]}
  - {shape: {box: [0.100, 0.838, 0.300]}, pose: [-0.050, 0.533]}
  - {shape: {box: [0.100, 0.606, 0.300]}, pose: [-0.050, -0.649]}
