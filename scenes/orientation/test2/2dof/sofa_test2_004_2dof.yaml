# sofa_test2_004: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000004: agent_radius=0.180 box=0.676x0.244 doorway=0.400 wall=0.252 yaw=1.706 rooms=1.584+1.576x1.584
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.646 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.790 m) puts it wholly past the wall
name: sofa_test2_004_2dof
bounds: [-1.734, -0.942, 1.978, 0.942]
robot: robots/disc_agent_r180.urdf
agent_start: [-0.481, 0.328]
object: {name: bar, shape: {box: [0.676, 0.244, 0.100]}, start: [-0.792, -0.376, 1.706], mass: 0.3}
goal: {center: [0.940, 0.409], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.612, 0.100, 0.300]}, pose: [0.122, -0.842]}
  - {shape: {box: [3.612, 0.100, 0.300]}, pose: [0.122, 0.842]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [-1.634, 0.000]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [1.878, 0.000]}
  - {shape: {box: [0.252, 1.001, 0.300]}, pose: [0.126, -0.292]}
  - {shape: {box: [0.252, 0.183, 0.300]}, pose: [0.126, 0.701]}
