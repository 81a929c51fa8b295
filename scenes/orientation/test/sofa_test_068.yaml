# sofa_test_068: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000069: agent_radius=0.200 box=0.540x0.198 doorway=0.440 wall=0.209 yaw=1.316 rooms=1.462+1.440x1.462
# feasible by reference: reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1551085 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.679 m) puts it wholly past the wall
# reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1551085 nodes expanded)
name: sofa_test_068
bounds: [-1.799, -0.881, 1.612, 0.881]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.410, 0.387]
object: {name: bar, shape: {box: [0.540, 0.198, 0.100]}, start: [0.731, -0.079, -1.316], mass: 0.3}
goal: {center: [-0.829, 0.151], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.311, 0.100, 0.300]}, pose: [-0.094, -0.781]}
  - {shape: {box: [3.311, 0.100, 0.300]}, pose: [-0.094, 0.781]}
  - {shape: {box: [0.100, 1.462, 0.300]}, pose: [1.512, 0.000]}
  - {shape: {box: [0.100, 1.462, 0.300]}, pose: [-1.699, 0.000]}
  - {shape: {box: [0.209, 0.662, 0.300]}, pose: [-0.105, -0.400]}
  - {shape: {box: [0.209, 0.360, 0.300]}, pose: [-0.105, 0.551]}
