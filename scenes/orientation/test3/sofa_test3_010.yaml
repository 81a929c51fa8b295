# sofa_test3_010: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000010: agent_radius=0.130 box=0.400x0.229 doorway=0.300 wall=0.138 yaw=1.426 rooms=1.322+1.300x1.322
# feasible by reference: reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1555187 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.382 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.538 m) puts it wholly past the wall
# reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1555187 nodes expanded)
name: sofa_test3_010
bounds: [-1.588, -0.811, 1.472, 0.811]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [1.035, -0.399]
object: {name: bar, shape: {box: [0.400, 0.229, 0.100]}, start: [0.661, 0.224, -1.426], mass: 0.3}
goal: {center: [-0.688, -0.155], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.960, 0.100, 0.300]}, pose: [-0.058, -0.711]}
  - {shape: {box: [2.960, 0.100, 0.300]}, pose: [-0.058, 0.711]}
  - {shape: {box: [0.100, 1.322, 0.300]}, pose: [1.372, 0.000]}
  - {shape: {box: [0.100, 1.322, 0.300]}, pose: [-1.488, 0.000]}
  - {shape: {box: [0.138, 0.356, 0.300]}, pose: [-0.069, -0.483]}
  - {shape: {box: [0.138, 0.666, 0.300]}, pose: [-0.069, 0.328]}
