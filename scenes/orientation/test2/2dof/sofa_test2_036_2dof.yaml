# sofa_test2_036: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000037: agent_radius=0.240 box=0.620x0.217 doorway=0.520 wall=0.297 yaw=1.620 rooms=1.604+1.520x1.604
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.807 m) puts it wholly past the wall
name: sofa_test2_036_2dof
bounds: [-1.754, -0.952, 1.967, 0.952]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.242, -0.354]
object: {name: bar, shape: {box: [0.620, 0.217, 0.100]}, start: [-0.802, 0.267, 1.620], mass: 0.3}
goal: {center: [0.957, 0.297], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.621, 0.100, 0.300]}, pose: [0.106, -0.852]}
  - {shape: {box: [3.621, 0.100, 0.300]}, pose: [0.106, 0.852]}
  - {shape: {box: [0.100, 1.604, 0.300]}, pose: [-1.654, 0.000]}
  - {shape: {box: [0.100, 1.604, 0.300]}, pose: [1.867, 0.000]}
  - {shape: {box: [0.297, 0.839, 0.300]}, pose: [0.149, -0.383]}
  - {shape: {box: [0.297, 0.245, 0.300]}, pose: [0.149, 0.680]}
