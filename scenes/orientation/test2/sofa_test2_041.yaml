# sofa_test2_041: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000042: agent_radius=0.120 box=0.611x0.272 doorway=0.312 wall=0.257 yaw=1.697 rooms=1.494+1.511x1.494
# feasible by reference: reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 1789071 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.584 m along y, more than the 0.312 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.762 m) puts it wholly past the wall
# reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 1789071 nodes expanded)
name: sofa_test2_041
bounds: [-1.918, -0.897, 1.644, 0.897]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [1.122, -0.390]
object: {name: bar, shape: {box: [0.611, 0.272, 0.100]}, start: [0.747, -0.014, 1.697], mass: 0.3}
goal: {center: [-0.913, -0.235], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.462, 0.100, 0.300]}, pose: [-0.137, 0.797]}
  - {shape: {box: [3.462, 0.100, 0.300]}, pose: [-0.137, -0.797]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [1.544, -0.000]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [-1.818, -0.000]}
  - {shape: {box: [0.257, 0.826, 0.300]}, pose: [-0.129, 0.334]}
  - {shape: {box: [0.257, 0.356, 0.300]}, pose: [-0.129, -0.569]}
