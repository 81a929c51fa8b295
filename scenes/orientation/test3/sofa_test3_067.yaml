# sofa_test3_067: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000068: agent_radius=0.210 box=0.736x0.325 doorway=0.460 wall=0.261 yaw=1.828 rooms=1.798+1.636x1.798
# feasible by reference: reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 2192555 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.703 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.829 m) puts it wholly past the wall
# reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 2192555 nodes expanded)
name: sofa_test3_067
bounds: [-2.047, -1.049, 1.948, 1.049]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [1.512, 0.502]
object: {name: bar, shape: {box: [0.736, 0.325, 0.100]}, start: [0.899, -0.065, 1.828], mass: 0.3}
goal: {center: [-0.979, 0.277], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.895, 0.100, 0.300]}, pose: [-0.049, 0.949]}
  - {shape: {box: [3.895, 0.100, 0.300]}, pose: [-0.049, -0.949]}
  - {shape: {box: [0.100, 1.798, 0.300]}, pose: [1.848, -0.000]}
  - {shape: {box: [0.100, 1.798, 0.300]}, pose: [-1.947, -0.000]}
  - {shape: {box: [0.261, 0.392, 0.300]}, pose: [-0.131, 0.703]}
  - {shape: {box: [0.261, 0.946, 0.300]}, pose: [-0.131, -0.426]}
