# sofa_test3_018: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000019: agent_radius=0.240 box=0.620x0.173 doorway=0.520 wall=0.107 yaw=1.430 rooms=1.532+1.520x1.532
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.617 m) puts it wholly past the wall
name: sofa_test3_018_2dof
bounds: [-1.682, -0.916, 1.777, 0.916]
robot: robots/disc_agent_r240.urdf
agent_start: [-0.325, 0.404]
object: {name: bar, shape: {box: [0.620, 0.173, 0.100]}, start: [-0.766, -0.035, 1.430], mass: 0.3}
goal: {center: [0.767, 0.176], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.359, 0.100, 0.300]}, pose: [0.047, -0.816]}
  - {shape: {box: [3.359, 0.100, 0.300]}, pose: [0.047, 0.816]}
  - {shape: {box: [0.100, 1.532, 0.300]}, pose: [-1.582, 0.000]}
  - {shape: {box: [0.100, 1.532, 0.300]}, pose: [1.677, 0.000]}
  - {shape: {box: [0.107, 0.682, 0.300]}, pose: [0.054, -0.425]}
  - {shape: {box: [0.107, 0.330, 0.300]}, pose: [0.054, 0.601]}
