# sofa_test2_021: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000022: agent_radius=0.140 box=0.558x0.310 doorway=0.380 wall=0.126 yaw=1.648 rooms=1.558+1.458x1.558
# feasible by reference: reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1976940 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.533 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.605 m) puts it wholly past the wall
# reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1976940 nodes expanded)
name: sofa_test2_021
bounds: [-1.708, -0.929, 1.734, 0.929]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.288, -0.573]
object: {name: bar, shape: {box: [0.558, 0.310, 0.100]}, start: [-0.779, -0.371, -1.648], mass: 0.3}
goal: {center: [0.755, 0.158], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.342, 0.100, 0.300]}, pose: [0.013, 0.829]}
  - {shape: {box: [3.342, 0.100, 0.300]}, pose: [0.013, -0.829]}
  - {shape: {box: [0.100, 1.558, 0.300]}, pose: [-1.608, -0.000]}
  - {shape: {box: [0.100, 1.558, 0.300]}, pose: [1.634, -0.000]}
  - {shape: {box: [0.126, 0.431, 0.300]}, pose: [0.063, 0.564]}
  - {shape: {box: [0.126, 0.747, 0.300]}, pose: [0.063, -0.406]}
