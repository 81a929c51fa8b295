# sofa_test2_031: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000032: agent_radius=0.120 box=0.545x0.227 doorway=0.290 wall=0.145 yaw=1.456 rooms=1.382+1.445x1.382
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.520 m along y, more than the 0.290 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.617 m) puts it wholly past the wall
name: sofa_test2_031_2dof
bounds: [-1.532, -0.841, 1.740, 0.841]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.425, -0.499]
object: {name: bar, shape: {box: [0.545, 0.227, 0.100]}, start: [-0.691, -0.093, 1.456], mass: 0.3}
goal: {center: [0.768, 0.164], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.172, 0.100, 0.300]}, pose: [0.104, -0.741]}
  - {shape: {box: [3.172, 0.100, 0.300]}, pose: [0.104, 0.741]}
  - {shape: {box: [0.100, 1.382, 0.300]}, pose: [-1.432, 0.000]}
  - {shape: {box: [0.100, 1.382, 0.300]}, pose: [1.640, 0.000]}
  - {shape: {box: [0.145, 0.710, 0.300]}, pose: [0.073, -0.336]}
  - {shape: {box: [0.145, 0.382, 0.300]}, pose: [0.073, 0.500]}
