# sofa_test2_034: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000035: agent_radius=0.200 box=0.540x0.205 doorway=0.440 wall=0.184 yaw=1.536 rooms=1.474+1.440x1.474
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1596118 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.654 m) puts it wholly past the wall
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1596118 nodes expanded)
name: sofa_test2_034
bounds: [-1.624, -0.887, 1.774, 0.887]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.151, -0.355]
object: {name: bar, shape: {box: [0.540, 0.205, 0.100]}, start: [-0.737, 0.075, -1.536], mass: 0.3}
goal: {center: [0.804, 0.368], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.298, 0.100, 0.300]}, pose: [0.075, 0.787]}
  - {shape: {box: [3.298, 0.100, 0.300]}, pose: [0.075, -0.787]}
  - {shape: {box: [0.100, 1.474, 0.300]}, pose: [-1.524, -0.000]}
  - {shape: {box: [0.100, 1.474, 0.300]}, pose: [1.674, -0.000]}
  - {shape: {box: [0.184, 0.149, 0.300]}, pose: [0.092, 0.663]}
  - {shape: {box: [0.184, 0.885, 0.300]}, pose: [0.092, -0.295]}
