# sofa_test2_058: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000060: agent_radius=0.160 box=0.488x0.192 doorway=0.360 wall=0.240 yaw=1.724 rooms=1.356+1.388x1.356
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1480124 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.466 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.684 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1480124 nodes expanded)
name: sofa_test2_058
bounds: [-1.778, -0.828, 1.506, 0.828]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [0.297, -0.444]
object: {name: bar, shape: {box: [0.488, 0.192, 0.100]}, start: [0.678, -0.021, 1.724], mass: 0.3}
goal: {center: [-0.834, -0.368], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.184, 0.100, 0.300]}, pose: [-0.136, 0.728]}
  - {shape: {box: [3.184, 0.100, 0.300]}, pose: [-0.136, -0.728]}
  - {shape: {box: [0.100, 1.356, 0.300]}, pose: [1.406, -0.000]}
  - {shape: {box: [0.100, 1.356, 0.300]}, pose: [-1.678, -0.000]}
  - {shape: {box: [0.240, 0.866, 0.300]}, pose: [-0.120, 0.245]}
  - {shape: {box: [0.240, 0.130, 0.300]}, pose: [-0.120, -0.613]}
