# sofa_test_013: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000013: agent_radius=0.100 box=0.413x0.193 doorway=0.285 wall=0.130 yaw=1.626 rooms=1.216+1.313x1.216
# feasible by reference: reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1358650 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.394 m along y, more than the 0.285 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.536 m) puts it wholly past the wall
# reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1358650 nodes expanded)
name: sofa_test_013
bounds: [-1.366, -0.758, 1.593, 0.758]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.433, 0.117]
object: {name: bar, shape: {box: [0.413, 0.193, 0.100]}, start: [-0.608, -0.332, 1.626], mass: 0.3}
goal: {center: [0.687, -0.037], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.859, 0.100, 0.300]}, pose: [0.114, -0.658]}
  - {shape: {box: [2.859, 0.100, 0.300]}, pose: [0.114, 0.658]}
  - {shape: {box: [0.100, 1.216, 0.300]}, pose: [-1.266, 0.000]}
  - {shape: {box: [0.100, 1.216, 0.300]}, pose: [1.493, 0.000]}
  - {shape: {box: [0.130, 0.429, 0.300]}, pose: [0.065, -0.394]}
  - {shape: {box: [0.130, 0.502, 0.300]}, pose: [0.065, 0.357]}
