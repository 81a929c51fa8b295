# sofa_test3_008: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000008: agent_radius=0.200 box=0.669x0.323 doorway=0.440 wall=0.265 yaw=1.436 rooms=1.742+1.569x1.742
# feasible by reference: reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 2187172 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.639 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.800 m) puts it wholly past the wall
# reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 2187172 nodes expanded)
name: sofa_test3_008
bounds: [-1.984, -1.021, 1.892, 1.021]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.661, -0.461]
object: {name: bar, shape: {box: [0.669, 0.323, 0.100]}, start: [0.871, 0.438, 1.436], mass: 0.3}
goal: {center: [-0.950, 0.434], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.776, 0.100, 0.300]}, pose: [-0.046, 0.921]}
  - {shape: {box: [3.776, 0.100, 0.300]}, pose: [-0.046, -0.921]}
  - {shape: {box: [0.100, 1.742, 0.300]}, pose: [1.792, -0.000]}
  - {shape: {box: [0.100, 1.742, 0.300]}, pose: [-1.884, -0.000]}
  - {shape: {box: [0.265, 0.217, 0.300]}, pose: [-0.133, 0.763]}
  - {shape: {box: [0.265, 1.085, 0.300]}, pose: [-0.133, -0.329]}
