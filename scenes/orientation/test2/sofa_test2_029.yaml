# sofa_test2_029: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000030: agent_radius=0.140 box=0.618x0.228 doorway=0.320 wall=0.170 yaw=1.550 rooms=1.462+1.518x1.462
# feasible by reference: reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1613150 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.590 m along y, more than the 0.320 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.679 m) puts it wholly past the wall
# reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1613150 nodes expanded)
name: sofa_test2_029
bounds: [-1.838, -0.881, 1.612, 0.881]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [0.564, -0.370]
object: {name: bar, shape: {box: [0.618, 0.228, 0.100]}, start: [0.731, 0.161, 1.550], mass: 0.3}
goal: {center: [-0.829, -0.037], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.350, 0.100, 0.300]}, pose: [-0.113, 0.781]}
  - {shape: {box: [3.350, 0.100, 0.300]}, pose: [-0.113, -0.781]}
  - {shape: {box: [0.100, 1.462, 0.300]}, pose: [1.512, -0.000]}
  - {shape: {box: [0.100, 1.462, 0.300]}, pose: [-1.738, -0.000]}
  - {shape: {box: [0.170, 0.608, 0.300]}, pose: [-0.085, 0.427]}
  - {shape: {box: [0.170, 0.534, 0.300]}, pose: [-0.085, -0.464]}
